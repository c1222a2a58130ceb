#include "tests/core/team/scenario.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/geometry/angle.h"

namespace vsss::testing {

Motion motion_of(const WheelCommand& c, double heading_rad, const DriveSettings& s) {
  Motion m;
  m.forward_mps = (c.left_radps + c.right_radps) / 2.0 * s.wheel_radius_m;
  m.turn_radps = (c.right_radps - c.left_radps) * s.wheel_radius_m / (2.0 * s.half_track_m);
  m.velocity_mps = Vec2::from_polar(m.forward_mps, heading_rad);
  return m;
}

TeamConfig load_config(const std::vector<std::string>& overrides,
                       const std::map<std::string, std::string>& replace) {
  ConfigFiles files = load_team_config("config").files;
  // A scenario's frames show the world as it is, and a command acts at once (drive_allies): no
  // latency to compensate, whatever the shipped configuration expects of a camera and a radio,
  // and none to measure (its robots have no drive to read a delay off).
  apply_override(files, "world.vision_latency_frames=0");
  apply_override(files, "world.command_delay_frames=0");
  apply_override(files, "world.estimate_delay=false");
  for (const std::string& o : overrides) apply_override(files, o);
  for (const auto& [name, text] : replace) files[name] = text;
  return team_config_from_files(files, "config");
}

Scenario::Scenario(ScenarioOptions options)
    : options_(std::move(options)),
      clock_(1),
      config_(std::make_shared<TeamConfig>(load_config(options_.overrides, options_.replace))) {
  TeamSetup setup{options_.color, options_.defends_positive_x, options_.match_seed, false};
  setup.swap_sides_at_half = options_.swap_sides_at_half;
  team_ = std::make_unique<Team>(config_, setup, clock_);
  referee_.foul = Foul::GameOn;
  referee_.half = Half::First;
}

TeamFrame Scenario::side() const {
  const TeamSides sides{options_.defends_positive_x, options_.swap_sides_at_half};
  return TeamFrame::defending_positive_x(sides.defends_positive_x(referee_.half));
}

double Scenario::heading_to_field(double h) const {
  return side().mirrored ? wrap_angle_rad(h + std::numbers::pi) : h;
}

Quadrant Scenario::quadrant_to_field(Quadrant q) const {
  // Worked out here rather than by TeamFrame, so that the tests check the team's mapping.
  if (!side().mirrored || q == Quadrant::None) return q;
  return static_cast<Quadrant>((static_cast<int>(q) + 1) % 4 + 1);
}

Scenario& Scenario::half(Half h) {
  referee_.half = h;
  return *this;
}

Scenario& Scenario::ball(Vec2 position, Vec2 velocity, bool send_velocity) {
  ball_position_ = position;
  ball_velocity_ = velocity;
  send_velocity_ = send_velocity;
  ball_hidden_ = false;
  return *this;
}

Scenario& Scenario::hide_ball(bool hidden) {
  ball_hidden_ = hidden;
  return *this;
}

Scenario& Scenario::ally(int id, Vec2 position, double heading_rad) {
  allies_[id] = {{position, heading_rad}, false};
  return *this;
}

Scenario& Scenario::hide_ally(int id, bool hidden) {
  allies_.at(id).hidden = hidden;
  return *this;
}

Scenario& Scenario::opponent(int id, Vec2 position, double heading_rad) {
  opponents_[id] = {{position, heading_rad}, false};
  return *this;
}

Scenario& Scenario::referee(Foul foul, bool ours, Quadrant quadrant_team) {
  referee_.foul = foul;
  referee_.team = foul == Foul::GameOn || foul == Foul::Stop || foul == Foul::Halt
                      ? TeamColor::None
                      : (ours ? options_.color : opponent_of(options_.color));
  referee_.quadrant = quadrant_to_field(quadrant_team);
  referee_.timestamp_s = time_s();
  return *this;
}

Frame Scenario::frame() const {
  Frame f;
  f.number = frame_number_;
  f.time_s = time_s();
  if (!ball_hidden_) {
    f.ball.seen = true;
    f.ball.position_m = to_field(ball_position_);
    f.ball.has_velocity = send_velocity_;
    if (send_velocity_) f.ball.velocity_mps = to_field(ball_velocity_);
  }
  auto add = [&](const std::map<int, Body>& bodies, std::vector<RobotObservation>& out) {
    for (const auto& [id, b] : bodies) {
      if (b.hidden) continue;
      RobotObservation o;
      o.id = id;
      o.seen = true;
      o.pose = {to_field(b.pose.position_m), heading_to_field(b.pose.heading_rad)};
      out.push_back(o);
    }
  };
  add(allies_, f.team(options_.color));
  add(opponents_, f.team(opponent_of(options_.color)));
  return f;
}

const TickTrace& Scenario::tick() {
  last_ = &team_->tick(frame(), referee_);
  ++frame_number_;
  ball_position_ += ball_velocity_ * kFrameDt;
  if (options_.drive_allies) {
    for (const RobotTrace& r : last_->robots) {
      auto it = allies_.find(r.robot_id);
      if (it == allies_.end() || it->second.hidden) continue;
      Pose& p = it->second.pose;
      const Motion m = motion_of(r.command, p.heading_rad, config_->control);
      // Midpoint heading: exact enough for a 1/60 s step.
      const double mid = p.heading_rad + m.turn_radps * kFrameDt / 2.0;
      p.position_m += Vec2::from_polar(m.forward_mps * kFrameDt, mid);
      p.heading_rad = wrap_angle_rad(p.heading_rad + m.turn_radps * kFrameDt);
    }
  }
  return *last_;
}

const TickTrace& Scenario::run(int frames) {
  for (int i = 0; i < frames; ++i) tick();
  return *last_;
}

const RobotTrace& Scenario::robot(int id) const {
  if (!last_) throw std::logic_error("no tick yet");
  for (const RobotTrace& r : last_->robots)
    if (r.robot_id == id) return r;
  throw std::logic_error("robot " + std::to_string(id) + " is not in the trace");
}

Pose Scenario::ally_pose(int id) const {
  return allies_.at(id).pose;
}

Motion Scenario::motion(int id) const {
  // The command was computed for the pose before this tick's drive step; with drive_allies the
  // pose has moved on by one step, which does not change a direction.
  return motion_of(robot(id).command, ally_pose(id).heading_rad, config_->control);
}

Vec2 Scenario::target(int id) const {
  return to_team(robot(id).target_m);
}

std::optional<Vec2> Scenario::path_end(int id) const {
  const RobotTrace& r = robot(id);
  if (r.rrt_calls.empty() || r.rrt_calls.back().path_m.empty()) return std::nullopt;
  return to_team(r.rrt_calls.back().path_m.back());
}

std::vector<Vec2> Scenario::path(int id) const {
  std::vector<Vec2> out;
  const RobotTrace& r = robot(id);
  if (r.rrt_calls.empty()) return out;
  for (Vec2 p : r.rrt_calls.back().path_m) out.push_back(to_team(p));
  return out;
}

std::vector<bt::Status> leaf_statuses(const Team& team, const RobotTrace& robot,
                                      std::string_view leaf) {
  std::vector<bt::Status> out;
  const bt::TreeDefinition& def = team.tree(robot.role);
  for (const NodeTick& t : robot.nodes)
    if (t.node_id < def.size() && def.nodes[t.node_id].type == leaf) out.push_back(t.status);
  return out;
}

bool ticked_with(const Team& team, const RobotTrace& robot, std::string_view leaf,
                 bt::Status status) {
  for (bt::Status s : leaf_statuses(team, robot, leaf))
    if (s == status) return true;
  return false;
}

std::string running_action(const Team& team, const RobotTrace& robot) {
  const bt::TreeDefinition& def = team.tree(robot.role);
  for (const NodeTick& t : robot.nodes)
    if (t.node_id < def.size() && def.nodes[t.node_id].kind == bt::NodeKind::Action &&
        t.status == bt::Status::Running)
      return def.nodes[t.node_id].type;
  return "";
}

double leaf_param(const Team& team, Role role, std::string_view leaf, const std::string& name) {
  for (const bt::NodeDefinition& n : team.tree(role).nodes)
    if (n.type == leaf) return n.params.get_double(name);
  throw std::logic_error(std::string(leaf) + " is not in the tree");
}

std::string one_leaf_tree(const std::string& id, const std::string& leaf_xml) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"" + id + "\"><BehaviorTree ID=\"" + id +
         "\">" + leaf_xml + "</BehaviorTree></root>";
}

}  // namespace vsss::testing

#include "core/team/team.h"

#include <algorithm>
#include <cmath>

#include "core/behaviours/behaviours.h"
#include "core/control/differential_drive.h"

namespace vsss {

namespace {

// A second defender inside the own goal area with the ball there is a penalty (docs/vsss-rules.md):
// whatever its tree asked, a robot that is not the goalkeeper never aims into the area (grown
// by `keep_out_m`, half the robot diagonal and a margin), and one that finds itself inside
// leaves by the nearest side, to a point `exit_margin_m` beyond the grown area.
void keep_out_of_own_goal_area(const FieldGeometry& f, const Pose& pose, const BehaviourSettings& b,
                               MotionRequest& m) {
  const double keep_out_m = b.own_goal_area_keep_out_m;
  auto inside = [&](Vec2 p) { return f.in_own_goal_area(p, keep_out_m); };
  // The referee counts a robot whose centre is in the area.
  auto counted_inside = [&](Vec2 p) { return f.in_own_goal_area(p, 0.0); };
  auto outside_point = [&](Vec2 p) {
    const double front_x =
        -f.half_length_m() + f.goal_area_depth_m + keep_out_m + b.own_goal_area_exit_margin_m;
    const double side_y = f.goal_area_width_m / 2 + keep_out_m + b.own_goal_area_exit_margin_m;
    const Vec2 front{front_x, p.y}, side{p.x, p.y >= 0 ? side_y : -side_y};
    return distance(p, front) <= distance(p, side) ? front : side;
  };
  if (counted_inside(pose.position_m)) {
    MotionRequest out = MotionRequest::go_to(outside_point(pose.position_m));
    m = out;
    return;
  }
  if (m.kind == MotionRequest::Kind::GoTo && inside(m.target_m))
    m.target_m = outside_point(m.target_m);
  if (m.kind == MotionRequest::Kind::FollowPath && !m.path_m.empty() && inside(m.path_m.back())) {
    m = MotionRequest::go_to(outside_point(m.path_m.back()), m.speed_mps);
  }
}

}  // namespace

struct Team::Robot {
  int id = 0;
  RobotContext ctx;
  ProgressMonitor progress;
  WheelCommand last_command;  // sent at the previous tick
  std::array<std::optional<bt::Tree>, kRoleCount> trees;
  std::optional<Role> role;
};

Team::Team(std::shared_ptr<const TeamConfig> config, TeamSetup setup, const Clock& clock)
    : config_(std::move(config)),
      setup_(setup),
      clock_(clock),
      factory_(make_strategy_factory()),
      world_(config_->field, setup.color, setup.defends_positive_x, config_->world),
      coach_(config_->coach),
      planner_(config_->field, config_->planning),
      behaviour_(config_->behaviour) {
  behaviour_.keep_rrt_trees = setup.keep_rrt_trees;
}

Team::~Team() = default;

Team::Robot& Team::robot_slot(int id) {
  const auto it = std::lower_bound(robots_.begin(), robots_.end(), id,
                                   [](const auto& r, int i) { return r->id < i; });
  if (it != robots_.end() && (*it)->id == id) return **it;
  auto r = std::make_unique<Robot>();
  r->id = id;
  Robot& ref = *r;
  robots_.insert(it, std::move(r));
  // Each robot has its own instance of every role's tree: RUNNING state is per robot, and a
  // role change halts the old tree.
  for (int role = 0; role < kRoleCount; ++role)
    ref.trees[role].emplace(factory_.instantiate(config_->trees[role], ref.ctx));
  return ref;
}

void Team::to_field_frame(RobotTrace& t) const {
  t.target_m = world_.to_field(t.target_m);
  for (RrtCall& c : t.rrt_calls) {
    c.start_m = world_.to_field(c.start_m);
    c.goal_m = world_.to_field(c.goal_m);
    c.start_used_m = world_.to_field(c.start_used_m);
    c.goal_used_m = world_.to_field(c.goal_used_m);
    for (Vec2& p : c.path_m) p = world_.to_field(p);
    for (Vec2& p : c.tree_vertex_m) p = world_.to_field(p);
  }
}

bool Team::follow_half(Half half) {
  const bool side = setup_.defends_positive_x_in(half);
  if (side == world_.defends_positive_x()) return false;
  // The world model's filters are in field coordinates: only its frame turns round.
  world_.set_defends_positive_x(side);
  // What the robots remember lives in their slots: a team that has none yet (replay's warm
  // start joining a second half) has nothing to forget, and plays at once.
  return !robots_.empty();
}

const TickTrace& Team::tick(const Frame& frame, const RefereeCommand& referee) {
  const std::int64_t t_start = clock_.now_ns();
  TickTrace& tr = trace_;
  tr.frame_number = frame.number;
  tr.time_s = frame.time_s;
  tr.switches.clear();

  const bool side_changed = follow_half(referee.half);
  const WorldState& w = world_.update(frame, referee);
  const std::int64_t t_world = clock_.now_ns();
  tr.world_ns = t_world - t_start;

  const std::vector<Role> roles = coach_.assign(w, tr.switches);
  const std::int64_t t_coach = clock_.now_ns();
  tr.coach_ns = t_coach - t_world;

  // What the robots remember is in the team frame: the progress monitors' positions and
  // headings, the conditions' and leaves' hysteresis (one frame long). The tick on which the
  // frame turns round counts as not playing, so that all of it is forgotten: the monitors are
  // cleared, the trees halted and not ticked. The referee changes ends with the half-time
  // KICKOFF, when the trees are halted anyway; a half changed during play costs one frame.
  const bool playing = w.game.foul == Foul::GameOn && !side_changed;
  tr.robots.resize(w.allies.size());
  for (std::size_t i = 0; i < w.allies.size(); ++i) {
    const RobotState& me = w.allies[i];
    RobotTrace& rt = tr.robots[i];
    rt = RobotTrace{};
    rt.robot_id = me.id;
    rt.role = roles[i];
    rt.present = me.present;
    Robot& slot = robot_slot(me.id);
    RobotContext& ctx = slot.ctx;
    ctx.world = &w;
    ctx.robot_index = static_cast<int>(i);
    ctx.match_seed = setup_.match_seed;
    ctx.planner = &planner_;
    ctx.assistant_positions = config_->assistant_positions.get();
    ctx.main_wait_positions = config_->main_wait_positions.get();
    ctx.clock = &clock_;
    ctx.settings = &behaviour_;
    ctx.progress = &slot.progress;
    slot.progress.record(w.time_s, me.pose, slot.last_command, playing && me.present,
                         behaviour_.progress);
    ctx.motion = MotionRequest::stop();
    ctx.trace = &rt;
    ctx.rrt_calls = 0;

    const std::int64_t t_tree = clock_.now_ns();
    bt::TickRecorder rec(clock_);
    rec.begin(&rt.nodes, &rt.halted);
    // A robot that changed role, is lost, or must stop releases whatever its trees were doing.
    for (int r = 0; r < kRoleCount; ++r)
      if (!playing || !me.present || r != static_cast<int>(roles[i])) slot.trees[r]->halt(&rec);
    if (playing && me.present && w.ball.present)
      rt.root_status = slot.trees[static_cast<int>(roles[i])]->tick(&rec);
    slot.role = roles[i];
    const std::int64_t t_control = clock_.now_ns();
    rt.tree_ns = t_control - t_tree;
    if (me.present && roles[i] != Role::Goalkeeper)
      keep_out_of_own_goal_area(w.field, me.pose, behaviour_, ctx.motion);
    // The goalkeeper and the assistant keep the way they are moving (the controller's
    // drive-direction hysteresis, which approaches always have): the places they hold follow the
    // ball, and a place near the robot's side would flip it forward and backward. The main plays
    // the ball, and reversing at once when the ball has passed it wins it back sooner: with the
    // hysteresis for every role the team lost more to univector (docs/control.md).
    if (roles[i] != Role::Main) ctx.motion.velocity_mps = me.velocity_mps;
    rt.command =
        me.present ? follow(me.pose, ctx.motion, config_->control, &rt.target_m) : WheelCommand{};
    rt.control_ns = clock_.now_ns() - t_control;
    slot.last_command = rt.command;
    ctx.trace = nullptr;
    to_field_frame(rt);
  }
  // What was sent moves the own robots in the world model's prediction of the next frames.
  sent_.clear();
  for (const RobotTrace& rt : tr.robots) sent_.push_back({rt.robot_id, rt.command});
  world_.commands_sent(frame.number, sent_);
  tr.total_ns = clock_.now_ns() - t_start;
  return tr;
}

void Team::observe(const Frame& frame, const RefereeCommand& referee,
                   std::span<const SentCommand> sent) {
  follow_half(referee.half);
  world_.update(frame, referee);
  world_.commands_sent(frame.number, sent);
}

std::vector<PlacedRobot> Team::placement(const RefereeCommand& command, const Frame& frame) const {
  const FieldGeometry& f = config_->field;
  const TeamFrame side =
      TeamFrame::defending_positive_x(setup_.defends_positive_x_in(command.half));
  // Team frame, in priority order: goalkeeper, main, assistant, others.
  const std::vector<Pose> spots =
      placement_spots(config_->placement, f, command.foul, command.team == setup_.color,
                      side.to_team(command.quadrant));
  // Goalkeeper first: the robot nearest the own goal; then the others by id.
  std::vector<int> ids;
  for (const RobotObservation& r : frame.team(setup_.color)) ids.push_back(r.id);
  std::sort(ids.begin(), ids.end());
  if (ids.empty()) return {};
  auto team_pos = [&](int id) {
    for (const RobotObservation& r : frame.team(setup_.color))
      if (r.id == id) return side.to_team(r.pose.position_m);
    return Vec2{};
  };
  const auto keeper = std::min_element(ids.begin(), ids.end(), [&](int a, int b) {
    return distance(team_pos(a), f.own_goal_centre()) < distance(team_pos(b), f.own_goal_centre());
  });
  std::rotate(ids.begin(), keeper, keeper + 1);
  std::vector<PlacedRobot> out;
  for (std::size_t i = 0; i < ids.size() && i < spots.size(); ++i)
    out.push_back({ids[i], side.to_field(spots[i])});
  return out;
}

}  // namespace vsss

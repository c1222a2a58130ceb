#include "replay/match_log_synthetic.h"

#include "replay/log_codec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace vsss::replay {

namespace {

constexpr const char* kPurposes[] = {"RRTToBallAimingEnemyGoal", "PredictiveRRTToBall",
                                     "RRTToBallAimingFarFromAllyGoal", "FreeBallFoulFollowLine"};
constexpr double kMaxWheelRadps = 40.0;

// A config file of a realistic size: a tree of a few hundred lines.
std::string sample_tree(const char* root_name, int nodes) {
  std::string xml = "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"" + std::string(root_name) +
                    "\">\n    <Sequence>\n";
  for (int i = 0; i < nodes; ++i)
    xml += "      <Condition ID=\"BallFar\" name=\"check_" + std::to_string(i) +
           "\" distance_m=\"0.35\"/>\n";
  return xml + "    </Sequence>\n  </BehaviorTree>\n</root>\n";
}

}  // namespace

SyntheticMatch::SyntheticMatch(SyntheticMatchOptions options)
    : options_(options), rng_(options.seed) {
  const int n = std::clamp(options_.robots_per_team, 0, 8);
  options_.robots_per_team = n;
  for (int t = 0; t < 2; ++t)
    for (int i = 0; i < n; ++i)
      roles_[t][i] = i == 0 ? Role::Goalkeeper : i == 1 ? Role::Main : Role::Assistant;
  frame_.ball.seen = true;
  frame_.ball.has_velocity = true;
  for (auto color : {TeamColor::Blue, TeamColor::Yellow}) {
    auto& team = frame_.team(color);
    for (int i = 0; i < n; ++i) {
      RobotObservation r;
      r.id = i;
      r.seen = true;
      r.has_velocity = true;
      r.pose.position_m = field_point();
      r.pose.heading_rad = uniform(-std::numbers::pi, std::numbers::pi);
      team.push_back(r);
    }
  }
}

double SyntheticMatch::uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng_);
}

int SyntheticMatch::uniform_int(int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng_);
}

bool SyntheticMatch::chance(double p) {
  return uniform(0.0, 1.0) < p;
}

Vec2 SyntheticMatch::field_point() {
  return {uniform(-0.7, 0.7), uniform(-0.6, 0.6)};
}

MatchMetadata SyntheticMatch::metadata() const {
  MatchMetadata m;
  m.match_seed = options_.seed;
  m.source = "simulate";
  m.extra["frame_rate_hz"] = std::to_string(options_.frame_rate_hz);
  for (auto color : {TeamColor::Blue, TeamColor::Yellow}) {
    TeamInfo t;
    t.color = color;
    t.name = color == TeamColor::Blue ? "Blue Robots" : "Yellow Robots";
    t.kind = TeamKind::strategy();
    t.defends_positive_x = color == TeamColor::Yellow;  // FIRASim's default sides
    t.config_files["trees/goalkeeper.xml"] = sample_tree("Goalkeeper", 40);
    t.config_files["trees/main.xml"] = sample_tree("Main", 80);
    t.config_files["trees/assistant.xml"] = sample_tree("Assistant", 5);
    std::string samples;
    for (int i = 0; i < 60; ++i)
      samples += std::to_string(i * 0.025) + " " + std::to_string(0.6 - i * 0.02) + " 0.1 -0.2 " +
                 std::to_string(i * 0.05) + "\n";
    t.config_files["positioning/assistant.txt"] = samples;
    t.config_files["parameters.json"] =
        "{\n  \"rrt_max_iterations\": 500,\n  \"max_wheel_radps\": 40\n}\n";
    m.teams.push_back(std::move(t));
  }
  return m;
}

Frame SyntheticMatch::next_frame() {
  const double dt = 1.0 / options_.frame_rate_hz;
  frame_.number = next_number_++;
  frame_.time_s = static_cast<double>(frame_.number) / options_.frame_rate_hz;
  // The ball rolls and bounces off the walls; robots wander smoothly.
  auto& ball = frame_.ball;
  ball.velocity_mps += Vec2{uniform(-0.02, 0.02), uniform(-0.02, 0.02)};
  ball.position_m += ball.velocity_mps * dt;
  if (std::abs(ball.position_m.x) > 0.72) ball.velocity_mps.x = -ball.velocity_mps.x;
  if (std::abs(ball.position_m.y) > 0.62) ball.velocity_mps.y = -ball.velocity_mps.y;
  ball.position_m.x = std::clamp(ball.position_m.x, -0.72, 0.72);
  ball.position_m.y = std::clamp(ball.position_m.y, -0.62, 0.62);
  ball.seen = !chance(0.03);
  for (auto color : {TeamColor::Blue, TeamColor::Yellow}) {
    for (auto& r : frame_.team(color)) {
      r.velocity_mps += Vec2{uniform(-0.03, 0.03), uniform(-0.03, 0.03)};
      r.velocity_mps = r.velocity_mps * 0.98;
      r.pose.position_m += r.velocity_mps * dt;
      r.pose.position_m.x = std::clamp(r.pose.position_m.x, -0.7, 0.7);
      r.pose.position_m.y = std::clamp(r.pose.position_m.y, -0.6, 0.6);
      r.angular_velocity_radps =
          std::clamp(r.angular_velocity_radps + uniform(-0.3, 0.3), -8.0, 8.0);
      r.pose.heading_rad =
          std::remainder(r.pose.heading_rad + r.angular_velocity_radps * dt, 2 * std::numbers::pi);
      r.seen = !chance(0.01);
    }
  }
  Frame out = frame_;
  if (options_.edge_cases) {
    if (chance(0.05)) out.ball.velocity_mps.x = -0.0;
    if (chance(0.03)) out.ball.velocity_mps.y = std::numeric_limits<double>::quiet_NaN();
    if (chance(0.02)) out.time_s = std::numeric_limits<double>::infinity();
    for (auto color : {TeamColor::Blue, TeamColor::Yellow}) {
      for (auto& r : out.team(color)) {
        if (chance(0.05)) {
          r.seen = false;  // a robot never seen yet: everything zero
          r.pose = {};
          r.has_velocity = false;
          r.velocity_mps = {};
          r.angular_velocity_radps = 0.0;
        } else if (chance(0.05)) {
          r.has_velocity = false;
          r.velocity_mps = {};
        } else if (chance(0.02)) {
          r.pose.heading_rad = -0.0;
        }
      }
    }
    if (chance(0.05)) {
      RobotObservation extra;  // a robot the team does not have, seen for a moment
      extra.id = 7;
      extra.seen = true;
      out.blue.push_back(extra);
    }
  }
  return out;
}

TickTrace SyntheticMatch::trace(TeamColor team) {
  const int ti = team == TeamColor::Yellow ? 1 : 0;
  const int n = options_.robots_per_team + (options_.edge_cases && chance(0.05) ? 2 : 0);
  TickTrace t;
  t.frame_number = frame_.number;
  t.time_s = frame_.time_s;
  add_role_switches(ti, t);
  for (int i = 0; i < n; ++i) t.robots.push_back(robot_trace(ti, i));
  add_rrt_calls(team, t);
  t.world_ns = uniform_int(2000, 20000);
  t.coach_ns = uniform_int(1000, 10000);
  t.total_ns = t.world_ns + t.coach_ns;
  for (const auto& r : t.robots) t.total_ns += r.tree_ns + r.control_ns;
  return t;
}

void SyntheticMatch::add_role_switches(int ti, TickTrace& t) {
  // Now and then the coach swaps two robots' roles, and says why with the costs it weighed.
  if (options_.robots_per_team < 2 || !chance(1.0 / 120)) return;
  const int a = uniform_int(0, options_.robots_per_team - 1);
  const int b = (a + uniform_int(1, options_.robots_per_team - 1)) % options_.robots_per_team;
  std::vector<RoleCosts> costs;
  for (int i = 0; i < options_.robots_per_team; ++i)
    costs.push_back({i, uniform(0.1, 3.0), uniform(0.05, 1.5)});
  if (options_.edge_cases) costs.back().to_ball_s = std::numeric_limits<double>::infinity();
  for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
    RoleSwitch s;
    s.robot_id = from;
    s.from = roles_[ti][from];
    s.to = roles_[ti][to];
    s.reason = "robot " + std::to_string(from) + " takes over as " + to_string(s.to) +
               ": it reaches the ball sooner";
    s.costs = costs;
    t.switches.push_back(std::move(s));
  }
  std::swap(roles_[ti][a], roles_[ti][b]);
}

RobotTrace SyntheticMatch::robot_trace(int ti, int i) {
  RobotTrace r;
  r.robot_id = i;
  r.role = i < options_.robots_per_team ? roles_[ti][i] : Role::Assistant;
  r.present = !(options_.edge_cases && chance(0.03));
  if (r.present) {
    const int nodes = uniform_int(8, 12);
    std::uint16_t id = 0;
    for (int k = 0; k < nodes; ++k) {
      NodeTick nt;
      nt.node_id = id;
      nt.status = static_cast<bt::Status>(uniform_int(0, 2));
      nt.duration_ns =
          static_cast<std::uint32_t>(k == 0 ? uniform_int(5000, 400000) : uniform_int(80, 4000));
      r.nodes.push_back(nt);
      id = static_cast<std::uint16_t>(id + (chance(0.3) ? uniform_int(2, 6) : 1));
    }
    r.root_status = r.nodes.front().status;
    if (chance(0.1))
      for (int k = uniform_int(1, 2); k > 0; --k)
        r.halted.push_back(static_cast<std::uint16_t>(uniform_int(1, 30)));
    std::sort(r.halted.begin(), r.halted.end());
  }
  r.target_m = field_point();
  r.command.left_radps = chance(0.1) ? kMaxWheelRadps : uniform(-kMaxWheelRadps, kMaxWheelRadps);
  r.command.right_radps = uniform(-kMaxWheelRadps, kMaxWheelRadps);
  if (options_.edge_cases && chance(0.05)) r.command.left_radps = -0.0;
  if (options_.edge_cases && chance(0.03))
    r.command.right_radps = std::numeric_limits<double>::quiet_NaN();
  r.tree_ns = uniform_int(5000, 400000);
  r.control_ns = uniform_int(200, 3000);
  return r;
}

void SyntheticMatch::add_rrt_calls(TeamColor team, TickTrace& t) {
  // 0 to 4 RRT calls a tick, mostly by the main robot, from where the robot is to behind the ball.
  const auto& observed = frame_.team(team);
  const int calls = uniform_int(0, 4);
  for (int k = 0; k < calls && !t.robots.empty(); ++k) {
    int who = 0;
    for (int i = 0; i < static_cast<int>(t.robots.size()); ++i)
      if (t.robots[i].role == Role::Main) who = i;
    if (chance(0.25)) who = uniform_int(0, static_cast<int>(t.robots.size()) - 1);
    RobotTrace& r = t.robots[who];
    RrtCall c;
    c.purpose = kPurposes[uniform_int(0, 3)];
    c.start_m =
        who < static_cast<int>(observed.size()) ? observed[who].pose.position_m : field_point();
    const Vec2 behind = (frame_.ball.position_m - Vec2{0.75, 0.0}).normalized() * 0.08;
    c.goal_m = frame_.ball.position_m + behind;
    c.start_used_m = chance(0.9) ? c.start_m : c.start_m * 0.97;
    c.goal_used_m = chance(0.9) ? c.goal_m : c.goal_m * 0.97;
    // Seeded as the core seeds its calls; now and then otherwise, as a caller may.
    c.seed = options_.edge_cases && chance(0.2)
                 ? rng_()
                 : detail::standard_rrt_seed(options_.seed, frame_.number, r.robot_id,
                                             static_cast<int>(r.rrt_calls.size()));
    c.max_iterations = 500;
    c.iterations = uniform_int(10, 500);
    c.solved = chance(0.92);
    if (c.solved) {
      const int points = uniform_int(2, 10);
      c.path_m.push_back(c.start_used_m);
      for (int p = 2; p < points; ++p) c.path_m.push_back(field_point());
      c.path_m.push_back(c.goal_used_m);
    }
    c.tree_vertices = c.iterations + 2;
    c.tree_edges = c.tree_vertices - 2;
    c.duration_ns = uniform_int(10000, 900000);
    if (c.path_m.size() >= 2) r.target_m = c.path_m[1];
    r.rrt_calls.push_back(std::move(c));
  }
}

}  // namespace vsss::replay

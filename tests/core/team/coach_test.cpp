// The Coach (source design, section I.B): which tree each robot runs, with hysteresis, every
// switch with its reason and costs; any mix of roles (three mains); a lost robot's role goes to
// another.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "tests/core/team/scenario.h"

namespace vsss::testing {
namespace {

struct SwitchAt {
  double time_s;
  RoleSwitch s;
};

// Keeper 0 in goal; 1 and 2 mirror images of each other about y = 0.
Scenario symmetric_team(ScenarioOptions o = {}) {
  Scenario s(std::move(o));
  s.ally(0, {-0.70, 0.0}, std::numbers::pi / 2)
      .ally(1, {-0.25, 0.25}, 0.0)
      .ally(2, {-0.25, -0.25}, 0.0);
  s.opponent(0, {0.70, 0.0}, std::numbers::pi)
      .opponent(1, {0.50, 0.50}, std::numbers::pi)
      .opponent(2, {0.50, -0.50}, std::numbers::pi);
  return s;
}

int count_role(const TickTrace& t, Role role) {
  return static_cast<int>(std::count_if(t.robots.begin(), t.robots.end(),
                                        [&](const RobotTrace& r) { return r.role == role; }));
}

// The ball rolls along y at x = 0, `amplitude` metres either side of the axis, for 10 s.
std::vector<SwitchAt> sweep(double amplitude, double period_s, double jitter_m) {
  Scenario s = symmetric_team();
  std::vector<SwitchAt> out;
  for (int i = 0; i < 600; ++i) {
    const double t = s.time_s();
    const double w = 2 * std::numbers::pi / period_s;
    // A deterministic jitter, like vision noise.
    const double noise = jitter_m * std::sin(i * 12.9898) * std::cos(i * 78.233);
    s.ball({0.0, amplitude * std::sin(w * t) + noise}, {0.0, amplitude * w * std::cos(w * t)});
    const TickTrace& tr = s.tick();
    for (const RoleSwitch& sw : tr.switches) out.push_back({tr.time_s, sw});
    EXPECT_EQ(count_role(tr, Role::Goalkeeper), 1);
    EXPECT_EQ(count_role(tr, Role::Main), 1);
    EXPECT_EQ(count_role(tr, Role::Assistant), 1);
    EXPECT_EQ(s.role(0), Role::Goalkeeper);
  }
  return out;
}

void expect_spaced(const std::vector<SwitchAt>& switches, double min_gap_s) {
  std::map<int, double> last;
  for (const SwitchAt& sw : switches) {
    const auto it = last.find(sw.s.robot_id);
    if (it != last.end()) {
      EXPECT_GE(sw.time_s - it->second, min_gap_s - 1e-9)
          << "robot " << sw.s.robot_id << " switched at " << it->second << " and " << sw.time_s;
    }
    last[sw.s.robot_id] = sw.time_s;
  }
}

TEST(Coach, SlowBallBetweenTwoRobotsSwitchesAtMostOncePerHalfSecond) {
  // 0.35 m either side, 5 s period: the ball passes from one robot's side to the other's four
  // times in 10 s, at 0.44 m/s at most.
  const std::vector<SwitchAt> all = sweep(0.35, 5.0, 0.004);
  ASSERT_GE(all.size(), 3u);
  // The first tick assigns every robot.
  std::vector<SwitchAt> later;
  for (const SwitchAt& sw : all) {
    if (sw.time_s == 0.0) {
      EXPECT_NE(sw.s.reason.find("initial"), std::string::npos) << sw.s.reason;
    } else {
      later.push_back(sw);
    }
  }
  expect_spaced(all, 0.5);
  // The main follows the ball from one side to the other: each crossing hands it over once
  // (two robots switch), never the goalkeeper.
  for (const SwitchAt& sw : later) {
    EXPECT_NE(sw.s.robot_id, 0);
    EXPECT_TRUE(sw.s.from == Role::Main || sw.s.to == Role::Main);
  }
  EXPECT_GE(later.size(), 2u * 3u);
  EXPECT_LE(later.size(), 2u * 4u);
  EXPECT_EQ(later.size() % 2, 0u);
}

TEST(Coach, BallDitheringBetweenTheRobotsDoesNotSwitch) {
  // 3 cm either side of the axis, 0.7 s period, with noise: never worth a switch.
  const std::vector<SwitchAt> all = sweep(0.03, 0.7, 0.004);
  for (const SwitchAt& sw : all) EXPECT_EQ(sw.time_s, 0.0) << sw.s.reason;
  EXPECT_EQ(all.size(), 3u);
}

TEST(Coach, ThreeMainsWhenConfigured) {
  ScenarioOptions o;
  o.overrides = {R"(coach.formation=["main","main","main"])"};
  Scenario s = symmetric_team(o);
  s.ball({0.10, 0.05});
  for (int i = 0; i < 30; ++i) {
    const TickTrace& t = s.tick();
    ASSERT_EQ(t.robots.size(), 3u);
    for (const RobotTrace& r : t.robots) {
      EXPECT_EQ(r.role, Role::Main) << "robot " << r.robot_id;
      // Each ran the main tree from its root.
      ASSERT_FALSE(r.nodes.empty());
      EXPECT_EQ(r.nodes.front().node_id, 0);
      EXPECT_EQ(s.team().tree(Role::Main).nodes[0].name, "Main");
      EXPECT_FALSE(running_action(s.team(), r).empty());
    }
  }
  // The keeper too goes for the ball (behind it), out of its goal.
  EXPECT_EQ(running_action(s.team(), s.robot(0)), "RRTToBallAimingEnemyGoal");
}

TEST(Coach, SwitchRecordsItsReasonAndCosts) {
  Scenario s = symmetric_team();
  s.ally(1, {0.0, 0.30}).ally(2, {0.0, -0.30});
  s.ball({0.15, 0.30});
  s.run(40);
  ASSERT_EQ(s.role(1), Role::Main);
  ASSERT_EQ(s.role(2), Role::Assistant);
  s.ball({0.15, -0.30});
  // The world model takes a jump of the ball once world.confirm_frames detections agree on it
  // (a one-frame glitch must switch nothing): until then no role changes.
  for (int i = 1; i < s.config().world.confirm_frames; ++i) ASSERT_TRUE(s.tick().switches.empty());
  const TickTrace& t = s.tick();
  ASSERT_EQ(t.switches.size(), 2u);
  EXPECT_EQ(s.role(1), Role::Assistant);
  EXPECT_EQ(s.role(2), Role::Main);
  for (const RoleSwitch& sw : t.switches) {
    ASSERT_EQ(sw.costs.size(), 3u);
    for (int id = 0; id < 3; ++id) EXPECT_EQ(sw.costs[id].robot_id, id);
    EXPECT_NE(sw.reason.find("robot " + std::to_string(sw.robot_id)), std::string::npos)
        << sw.reason;
  }
  const auto to_main = std::find_if(t.switches.begin(), t.switches.end(),
                                    [](const RoleSwitch& w) { return w.robot_id == 2; });
  ASSERT_NE(to_main, t.switches.end());
  EXPECT_EQ(to_main->from, Role::Assistant);
  EXPECT_EQ(to_main->to, Role::Main);
  // The reason names the challenger and the robot it beat, and the costs back it.
  EXPECT_NE(to_main->reason.find("robot 2"), std::string::npos) << to_main->reason;
  EXPECT_NE(to_main->reason.find("robot 1"), std::string::npos) << to_main->reason;
  EXPECT_LT(to_main->costs[2].to_ball_s + 0.25, to_main->costs[1].to_ball_s);
  EXPECT_NEAR(to_main->costs[0].to_own_goal_m, 0.05, 1e-9);
}

TEST(Coach, NoSwitchBackSoonerThanTheMinimumRoleTime) {
  Scenario s = symmetric_team();
  s.ally(1, {0.0, 0.30}).ally(2, {0.0, -0.30});
  s.ball({0.15, 0.30});
  s.run(40);
  s.ball({0.15, -0.30});
  s.run(s.config().world.confirm_frames - 1);  // the jump confirmed, as in the test above
  const double switched_at = s.tick().time_s;
  ASSERT_EQ(s.role(2), Role::Main);
  s.ball({0.15, 0.30});  // straight back
  double back_at = -1;
  for (int i = 0; i < 60 && back_at < 0; ++i)
    if (!s.tick().switches.empty()) back_at = s.last().time_s;
  ASSERT_GT(back_at, 0);
  EXPECT_GE(back_at - switched_at, 0.5 - 1e-9);
  EXPECT_LT(back_at - switched_at, 0.5 + 2 * kFrameDt);
  EXPECT_EQ(s.role(1), Role::Main);
}

TEST(Coach, LostGoalkeeperLeavesItsRoleToAnother) {
  Scenario s = symmetric_team();
  s.ally(1, {-0.15, 0.25});  // the assistant is the nearer the own goal
  s.ball({0.20, 0.25});
  s.run(10);
  ASSERT_EQ(s.role(0), Role::Goalkeeper);
  ASSERT_EQ(s.role(1), Role::Main);
  s.hide_ally(0);
  const int max_unseen = s.config().world.max_frames_unseen;
  s.run(max_unseen);
  EXPECT_TRUE(s.robot(0).present);  // predicted for a while
  EXPECT_EQ(s.role(0), Role::Goalkeeper);
  s.tick();
  EXPECT_FALSE(s.robot(0).present);
  EXPECT_EQ(s.robot(0).command, WheelCommand{});
  EXPECT_TRUE(s.robot(0).nodes.empty());
  // The assistant (nearer the own goal than the main) takes the goal; the main stays main.
  EXPECT_EQ(s.role(2), Role::Goalkeeper);
  EXPECT_EQ(s.role(1), Role::Main);
  bool recorded = false;
  for (const RoleSwitch& sw : s.last().switches)
    if (sw.robot_id == 2 && sw.to == Role::Goalkeeper) recorded = true;
  EXPECT_TRUE(recorded);
  EXPECT_NE(running_action(s.team(), s.robot(2)), "");
  // It comes back: one goalkeeper, one main, one assistant again.
  s.hide_ally(0, false);
  s.run(60);
  EXPECT_EQ(count_role(s.last(), Role::Goalkeeper), 1);
  EXPECT_EQ(count_role(s.last(), Role::Main), 1);
  EXPECT_EQ(count_role(s.last(), Role::Assistant), 1);
}

TEST(Coach, LostMainLeavesItsRoleToTheAssistant) {
  Scenario s = symmetric_team();
  s.ball({0.20, 0.25});
  s.run(10);
  ASSERT_EQ(s.role(1), Role::Main);
  s.hide_ally(1);
  s.run(s.config().world.max_frames_unseen + 1);
  EXPECT_FALSE(s.robot(1).present);
  EXPECT_EQ(s.role(0), Role::Goalkeeper);
  EXPECT_EQ(s.role(2), Role::Main);
  EXPECT_FALSE(s.robot(2).rrt_calls.empty());
  EXPECT_EQ(s.robot(2).rrt_calls.front().purpose, "RRTToBallAimingEnemyGoal");
}

}  // namespace
}  // namespace vsss::testing

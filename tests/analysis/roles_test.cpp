// Role swaps on a staged log: a known swap, a swap undone at once (flicker), the role intervals
// and the time in each role, all computed by hand from the script below.
#include <gtest/gtest.h>

#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

RoleSwitch change(int robot, Role from, Role to, std::string reason) {
  RoleSwitch s;
  s.robot_id = robot;
  s.from = from;
  s.to = to;
  s.reason = std::move(reason);
  s.costs = {{0, 0.9, 0.6}, {1, 0.4, 0.7}, {2, 1.5, 0.05}};
  return s;
}

// Frames 0..79 (4/3 s). Frame 0: the initial assignment (robot 0 main, 1 assistant,
// 2 goalkeeper). Frame 10: robots 0 and 1 swap; frame 30 (0.333 s later): they swap back, so
// the swap at 10 flickered; frame 70 (0.667 s after 30, no flicker): they swap again, and the
// log ends before anything undoes it.
void stage_swaps(replay::MatchLogWriter& w) {
  Role roles[3] = {Role::Main, Role::Assistant, Role::Goalkeeper};
  for (std::int64_t n = 0; n < 80; ++n) {
    w.add_frame(staged_frame(n));
    TickTrace t = staged_trace(n);
    if (n == 0)
      for (int id = 0; id < 3; ++id)
        t.switches.push_back(change(id, roles[id], roles[id], "initial"));
    if (n == 10 || n == 30 || n == 70) {
      t.switches.push_back(change(0, roles[0], roles[1], "robot 1 nearer the ball"));
      t.switches.push_back(change(1, roles[1], roles[0], "robot 1 nearer the ball"));
      std::swap(roles[0], roles[1]);
    }
    for (int id = 0; id < 3; ++id) t.robots[id].role = roles[id];
    w.add_trace(TeamColor::Yellow, t);
  }
}

TEST(AnalysisRoles, ListsEverySwitchWithItsReasonAndCosts) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_swaps);
  ASSERT_EQ(a.roles.switches.size(), 9u);  // 3 initial + 3 swaps of 2 robots
  const RoleSwitchRecord& s = a.roles.switches[3];
  EXPECT_EQ(s.frame, 10);
  EXPECT_DOUBLE_EQ(s.time_s, 10.0 / 60.0);
  EXPECT_EQ(s.team, TeamColor::Yellow);
  EXPECT_EQ(s.robot_id, 0);
  EXPECT_EQ(s.from, Role::Main);
  EXPECT_EQ(s.to, Role::Assistant);
  EXPECT_EQ(s.reason, "robot 1 nearer the ball");
  EXPECT_FALSE(s.initial);
  EXPECT_TRUE(s.flicker);
  EXPECT_TRUE(a.roles.switches[0].initial);
  EXPECT_FALSE(a.roles.switches[5].flicker);  // frame 30: undone only 0.667 s later
  EXPECT_FALSE(a.roles.switches[7].flicker);  // frame 70: never undone

  const Table t = table_named(tables(a.roles), "role_switches");
  const auto row = find_row(t, {{"frame", "10"}, {"robot", "1"}});
  ASSERT_TRUE(row);
  EXPECT_EQ(cell_text(t.at(*row, "from")), "assistant");
  EXPECT_EQ(cell_text(t.at(*row, "to")), "main");
  EXPECT_EQ(cell_text(t.at(*row, "flicker")), "1");
  EXPECT_EQ(cell_text(t.at(*row, "robot1_to_ball_s")), "0.4");
  EXPECT_EQ(cell_text(t.at(*row, "robot2_to_own_goal_m")), "0.05");
}

TEST(AnalysisRoles, FindsTheFlickerAndTheRate) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_swaps);
  ASSERT_EQ(a.roles.flickers.size(), 2u);
  const RoleFlicker& f = a.roles.flickers[0];
  EXPECT_EQ(f.robot_id, 0);
  EXPECT_EQ(f.left, Role::Main);
  EXPECT_EQ(f.taken, Role::Assistant);
  EXPECT_EQ(f.switch_frame, 10);
  EXPECT_EQ(f.undo_frame, 30);
  EXPECT_NEAR(f.duration_s, 20.0 / 60.0, 1e-12);

  ASSERT_EQ(a.roles.rates.size(), 1u);
  const TeamSwitchRate& r = a.roles.rates[0];
  EXPECT_EQ(r.switches, 6);
  EXPECT_EQ(r.switch_ticks, 3);
  EXPECT_EQ(r.flickers, 2);                      // robots 0 and 1 at frame 10
  EXPECT_NEAR(r.traced_s, 80.0 / 60.0, 1e-12);   // 79/60 s + one frame
  EXPECT_NEAR(r.switches_per_min, 270.0, 1e-9);  // 6 in 4/3 s
  EXPECT_NEAR(r.switch_ticks_per_min, 135.0, 1e-9);
}

TEST(AnalysisRoles, ASwitchUndoneAfterTheWindowIsNoFlicker) {
  StagedMatch m;
  AnalysisOptions o;
  o.flicker_window_s = 0.3;  // the swap at 10 is undone 0.333 s later
  const MatchAnalysis a = m.analyse_with(stage_swaps, o);
  EXPECT_TRUE(a.roles.flickers.empty());
  EXPECT_EQ(a.roles.rates[0].flickers, 0);
}

TEST(AnalysisRoles, CutsEachRobotsRoleIntoIntervals) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_swaps);
  std::vector<RoleInterval> robot0;
  for (const auto& i : a.roles.intervals)
    if (i.robot_id == 0) robot0.push_back(i);
  ASSERT_EQ(robot0.size(), 4u);
  EXPECT_EQ(robot0[0].role, Role::Main);
  EXPECT_EQ(robot0[0].first_frame, 0);
  EXPECT_EQ(robot0[0].last_frame, 9);
  EXPECT_FALSE(robot0[0].complete);
  EXPECT_EQ(robot0[1].role, Role::Assistant);
  EXPECT_NEAR(robot0[1].start_s, 10.0 / 60.0, 1e-12);
  EXPECT_NEAR(robot0[1].end_s, 30.0 / 60.0, 1e-12);
  EXPECT_TRUE(robot0[1].complete);
  EXPECT_EQ(robot0[3].last_frame, 79);
  EXPECT_NEAR(robot0[3].end_s, 80.0 / 60.0, 1e-12);  // the last tick plus one frame
  EXPECT_FALSE(robot0[3].complete);

  // Robot 0 as main: 10 frames (incomplete) + 40 frames (complete, the only one counted for
  // longest and shortest).
  const auto main0 =
      std::find_if(a.roles.time_in_role.begin(), a.roles.time_in_role.end(),
                   [](const RoleTime& t) { return t.robot_id == 0 && t.role == Role::Main; });
  ASSERT_NE(main0, a.roles.time_in_role.end());
  EXPECT_EQ(main0->intervals, 2);
  EXPECT_EQ(main0->complete_intervals, 1);
  EXPECT_NEAR(main0->total_s, 50.0 / 60.0, 1e-12);
  EXPECT_NEAR(main0->longest_s, 40.0 / 60.0, 1e-12);
  EXPECT_NEAR(main0->shortest_s, 40.0 / 60.0, 1e-12);
  // Robot 2 kept the goal all along: one incomplete interval of the whole log.
  const auto keeper =
      std::find_if(a.roles.time_in_role.begin(), a.roles.time_in_role.end(),
                   [](const RoleTime& t) { return t.robot_id == 2 && t.role == Role::Goalkeeper; });
  ASSERT_NE(keeper, a.roles.time_in_role.end());
  EXPECT_NEAR(keeper->total_s, 80.0 / 60.0, 1e-12);
  EXPECT_NEAR(keeper->longest_s, 80.0 / 60.0, 1e-12);
  EXPECT_NEAR(keeper->shortest_s, 80.0 / 60.0, 1e-12);
}

}  // namespace
}  // namespace vsss::analysis::test

// The recovery behaviours (not in the source design; docs/tree-format.md): a robot of any role
// told to drive that makes no progress for about a second (against a wall, in a jam, pushing the
// ball into an opponent) backs off toward the open field and then plays again; a ball pinned
// against a side wall away from the corners is spun off it, as one in a corner is, unless a heap
// of opponents is at it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "core/behaviours/progress_monitor.h"
#include "tests/core/team/scenario.h"

namespace vsss::testing {
namespace {

using bt::Status;

// Keeper 0, main 1, assistant 2 at the given poses; opponents far from all of them.
Scenario team_scenario(Pose keeper, Pose main, Pose assistant, ScenarioOptions o = {}) {
  Scenario s(std::move(o));
  s.ally(0, keeper.position_m, keeper.heading_rad)
      .ally(1, main.position_m, main.heading_rad)
      .ally(2, assistant.position_m, assistant.heading_rad);
  s.opponent(0, {0.70, 0.30}, std::numbers::pi)
      .opponent(1, {0.50, 0.55}, std::numbers::pi)
      .opponent(2, {0.55, -0.55}, std::numbers::pi);
  return s;
}

// Each role blocked: the robot is commanded to drive but the scenario never moves it (as a wall
// or a jam would hold it).
struct BlockedCase {
  std::string name;
  int id;
  Role role;
  Pose keeper, main, assistant;
  Vec2 ball;
};

std::vector<BlockedCase> blocked_cases() {
  return {
      // The main, 0.5 m from the ball and driving at it.
      {"main",
       1,
       Role::Main,
       {{-0.70, 0.0}, std::numbers::pi / 2},
       {{-0.20, 0.10}, 0.0},
       {{-0.40, -0.45}, 0.0},
       {0.30, 0.10}},
      // The goalkeeper, far out of its goal and driving back to it.
      {"goalkeeper",
       0,
       Role::Goalkeeper,
       {{-0.30, -0.40}, std::numbers::pi},
       {{0.10, 0.20}, 0.0},
       {{0.00, -0.10}, 0.0},
       {0.35, 0.25}},
      // The assistant, far from its place and driving to it.
      {"assistant",
       2,
       Role::Assistant,
       {{-0.70, 0.0}, std::numbers::pi / 2},
       {{0.15, 0.30}, 0.0},
       {{-0.60, 0.55}, 0.0},
       {0.25, 0.30}},
  };
}

TEST(Recovery, ABlockedRobotOfEveryRoleBacksOffThenPlaysAgain) {
  for (const BlockedCase& c : blocked_cases()) {
    SCOPED_TRACE(c.name);
    Scenario s = team_scenario(c.keeper, c.main, c.assistant);
    s.ball(c.ball);
    s.tick();
    ASSERT_EQ(s.role(c.id), c.role);
    const std::string first = running_action(s.team(), s.robot(c.id));
    ASSERT_NE(first, "BackOff");
    ASSERT_GT(s.motion(c.id).velocity_mps.norm(), 0.05) << first << " does not drive the robot";
    const Vec2 blocked = s.motion(c.id).velocity_mps.normalized();

    // Well under the stuck window (1 s): still trying.
    s.run(40);
    EXPECT_NE(running_action(s.team(), s.robot(c.id)), "BackOff");
    // Past it: backing off, away from where it was blocked.
    int frames = 0;
    while (running_action(s.team(), s.robot(c.id)) != "BackOff" && frames < 40) {
      s.tick();
      ++frames;
    }
    ASSERT_EQ(running_action(s.team(), s.robot(c.id)), "BackOff") << "never backed off";
    EXPECT_TRUE(ticked_with(s.team(), s.robot(c.id), "Stuck", Status::Success));
    EXPECT_LT(s.motion(c.id).velocity_mps.dot(blocked), 0.0) << "backs into what blocks it";

    // The back-off frees it (the scenario now moves it by its commands): within the recovery
    // time and a little more it plays its role again, and keeps playing.
    Pose pose = s.ally_pose(c.id);
    const double recovery_s = s.config().behaviour.progress.recovery_s;
    const int recovery_frames = static_cast<int>(std::ceil(recovery_s / kFrameDt)) + 2;
    for (int i = 0; i < recovery_frames; ++i) {
      const Motion m = s.motion(c.id);
      pose.position_m = pose.position_m + m.velocity_mps * kFrameDt;
      pose.heading_rad += m.turn_radps * kFrameDt;
      s.ally(c.id, pose.position_m, pose.heading_rad);
      s.tick();
    }
    EXPECT_EQ(s.role(c.id), c.role);
    EXPECT_EQ(running_action(s.team(), s.robot(c.id)), first);
  }
}

TEST(Recovery, ARobotThatMakesProgressNeverBacksOff) {
  for (const BlockedCase& c : blocked_cases()) {
    SCOPED_TRACE(c.name);
    ScenarioOptions o;
    o.drive_allies = true;
    Scenario s = team_scenario(c.keeper, c.main, c.assistant, o);
    s.ball(c.ball);
    for (int i = 0; i < 150; ++i) {
      s.tick();
      ASSERT_NE(running_action(s.team(), s.robot(c.id)), "BackOff") << "at frame " << i;
    }
  }
}

// A ball against a side wall, away from the corners: the main comes to it and spins it off the
// wall, as it does in a corner, instead of trying to get behind it (which is inside the wall).
TEST(Recovery, ABallPinnedAgainstASideWallIsSpunOffIt) {
  for (const double y : {0.625, -0.625}) {
    SCOPED_TRACE("ball at y " + std::to_string(y));
    const Vec2 ball{0.10, y};
    const Vec2 me{-0.15, y * 0.6};
    ScenarioOptions o;
    o.drive_allies = true;
    Scenario s = team_scenario({{-0.70, 0.0}, std::numbers::pi / 2}, {me, (ball - me).angle_rad()},
                               {{-0.40, -y * 0.6}, 0.0}, o);
    s.ball(ball);
    s.tick();
    ASSERT_EQ(s.role(1), Role::Main);
    EXPECT_TRUE(ticked_with(s.team(), s.robot(1), "BallAgainstSideWall", Status::Success));
    EXPECT_FALSE(ticked_with(s.team(), s.robot(1), "BallInCornerQuadrant", Status::Success));
    ASSERT_EQ(running_action(s.team(), s.robot(1)), "SpinPrincipal");
    bool spun = false;
    for (int i = 0; i < 120 && !spun; ++i) {
      s.tick();
      const WheelCommand& w = s.robot(1).command;
      spun = w.left_radps == -w.right_radps && std::abs(w.left_radps) > 1.0;
    }
    ASSERT_TRUE(spun) << "never spun at the ball";
    EXPECT_LT(distance(s.ally_pose(1).position_m, ball), 0.08 + 0.01);
  }
  // The same ball off the wall is attacked as usual.
  Scenario s = team_scenario({{-0.70, 0.0}, std::numbers::pi / 2}, {{-0.15, 0.30}, 0.0},
                             {{-0.40, -0.30}, 0.0});
  s.ball({0.10, 0.45});
  s.tick();
  EXPECT_TRUE(ticked_with(s.team(), s.robot(1), "BallAgainstSideWall", Status::Failure));
  EXPECT_NE(running_action(s.team(), s.robot(1)), "SpinPrincipal");
}

// The monitor itself: a second of frames at one pose with a given command.
ProgressMonitor held_for_a_second(WheelCommand command, double turn_per_frame_rad = 0.0) {
  const ProgressSettings s;
  ProgressMonitor m;
  for (int i = 0; i <= 61; ++i)
    m.record(i * kFrameDt, {{0.10, 0.20}, 0.3 + i * turn_per_frame_rad}, command, true, s);
  return m;
}

TEST(ProgressMonitor, ADriveHeldStillIsStuckWhateverTheTreeAsks) {
  const ProgressMonitor m = held_for_a_second({20.0, 20.0});
  EXPECT_TRUE(m.stuck({}, false));
  EXPECT_TRUE(m.stuck({}, true));
}

TEST(ProgressMonitor, ASpinHeldStillIsStuckOnlyWhereTheTreeAsks) {
  const ProgressMonitor m = held_for_a_second({25.0, -25.0});
  EXPECT_FALSE(m.stuck({}, false));
  EXPECT_TRUE(m.stuck({}, true));
  EXPECT_EQ(m.blocked_direction(), Vec2{}) << "a spin commands no travel";
}

TEST(ProgressMonitor, ASpinThatTurnsIsProgress) {
  EXPECT_FALSE(held_for_a_second({25.0, -25.0}, 0.05).stuck({}, true));
  // Turning less than stuck_turn_rad over the window is not.
  EXPECT_TRUE(held_for_a_second({25.0, -25.0}, 0.002).stuck({}, true));
  // Nor is a command too slow to count as trying.
  EXPECT_FALSE(held_for_a_second({5.0, -5.0}).stuck({}, true));
}

// A ball against the side wall: with two opponents within 0.3 m of it (at the ball, or the second
// arriving behind the main, where it would pin the main to the wall) the main stays out of the
// heap (at the trained place between the ball and the own goal) instead of spinning into it;
// against a single opponent, or a second one farther off, it spins, contesting the ball, and keeps
// spinning though held still.
TEST(Recovery, TheMainStaysOutOfAHeapAtTheWallAndSpinsAgainstASingleOpponent) {
  const Vec2 ball{0.10, 0.625};
  const Vec2 me{0.10, 0.555};
  struct Case {
    const char* what;
    std::optional<Vec2> second;
    bool stays_out;
  };
  for (const Case& c : {Case{"a second opponent at the ball", Vec2{0.01, 0.60}, true},
                        Case{"a second arriving 0.26 m off", Vec2{0.10, 0.365}, true},
                        Case{"a second 0.42 m off", Vec2{0.10, 0.205}, false},
                        Case{"a single opponent", std::nullopt, false}}) {
    SCOPED_TRACE(c.what);
    Scenario s =
        team_scenario({{-0.70, 0.0}, std::numbers::pi / 2}, {me, 1.0}, {{-0.40, -0.30}, 0.0});
    s.opponent(0, {0.19, 0.60}, std::numbers::pi);
    if (c.second) s.opponent(1, *c.second, std::numbers::pi / 2);
    s.ball(ball);
    s.tick();
    ASSERT_EQ(s.role(1), Role::Main);
    if (c.stays_out) {
      EXPECT_TRUE(ticked_with(s.team(), s.robot(1), "OpponentNearBall", Status::Success));
      EXPECT_EQ(running_action(s.team(), s.robot(1)), "PositionAtOptimalPlace");
      continue;
    }
    ASSERT_EQ(running_action(s.team(), s.robot(1)), "SpinPrincipal");
    for (int i = 0; i < 120; ++i) s.tick();
    EXPECT_EQ(running_action(s.team(), s.robot(1)), "SpinPrincipal") << "after 2 s";
  }
}

// Stuck's held_spins, in a tree that asks for it: a spin at the ball that two opponents hold
// still backs off, away from the ball, once the stuck window has passed.
TEST(Recovery, AHeldSpinBacksOffWhereTheTreeAsks) {
  const Vec2 ball{0.10, 0.625};
  const Vec2 me{0.10, 0.555};
  ScenarioOptions o;
  o.replace["trees/main.xml"] =
      R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">
  <Fallback>
    <Sequence><Stuck held_spins="true"/><BackOff/></Sequence>
    <SpinPrincipal/>
  </Fallback>
</BehaviorTree></root>)";
  Scenario s =
      team_scenario({{-0.70, 0.0}, std::numbers::pi / 2}, {me, 1.0}, {{-0.40, -0.30}, 0.0}, o);
  s.opponent(0, {0.19, 0.60}, std::numbers::pi).opponent(1, {0.01, 0.60}, 0.0);
  s.ball(ball);
  s.tick();
  ASSERT_EQ(s.role(1), Role::Main);
  ASSERT_EQ(running_action(s.team(), s.robot(1)), "SpinPrincipal");
  const WheelCommand& w = s.robot(1).command;
  ASSERT_TRUE(w.left_radps == -w.right_radps && std::abs(w.left_radps) > 8.0) << "not spinning";
  int frames = 0;
  while (running_action(s.team(), s.robot(1)) != "BackOff" && frames < 120) {
    s.tick();
    ++frames;
  }
  ASSERT_EQ(running_action(s.team(), s.robot(1)), "BackOff") << "never backed off";
  const double window_s = s.config().behaviour.progress.window_s;
  EXPECT_GE(frames * kFrameDt, window_s - 2 * kFrameDt) << "backed off before the window";
  // The wheels ramp from the spin to the back-off (the controller's acceleration limit).
  s.run(10);
  ASSERT_EQ(running_action(s.team(), s.robot(1)), "BackOff");
  EXPECT_LT(s.motion(1).velocity_mps.dot(ball - me), 0.0) << "backs into the ball";
}

// The assistant at the side wall with opponents round it: every obstacle grown by the clearance,
// the planner finds no way out (the call unsolved, its path the point where the robot stands), and
// the assistant waits there, wheels still, instead of turning on the spot toward its place's
// heading, which the wall and the robots beside it do not let it do. With the way open it goes.
TEST(Recovery, ABoxedInAssistantWaitsInsteadOfTurningOnTheSpot) {
  const Pose assistant{{0.40, 0.605}, -1.8};
  const Vec2 ball{0.05, -0.25};
  for (const bool boxed_in : {true, false}) {
    SCOPED_TRACE(boxed_in ? "boxed in" : "the way open");
    Scenario s =
        team_scenario({{-0.70, 0.0}, std::numbers::pi / 2}, {{-0.05, -0.25}, 0.0}, assistant);
    if (boxed_in) {
      s.opponent(0, {0.39, 0.53}, 1.35).opponent(1, {0.31, 0.60}, 0.8);
      s.opponent(2, {0.48, 0.53}, 1.35);
    }
    s.ball(ball);
    s.tick();
    ASSERT_EQ(s.role(2), Role::Assistant)
        << to_string(s.role(0)) << " " << to_string(s.role(1)) << " " << to_string(s.role(2));
    const RobotTrace& r = s.robot(2);
    ASSERT_EQ(running_action(s.team(), r), "PositionAtOptimalPlace");
    ASSERT_EQ(r.rrt_calls.size(), 1u);
    const RrtCall& call = r.rrt_calls[0];
    if (boxed_in) {
      ASSERT_FALSE(call.solved);
      ASSERT_FALSE(call.path_m.empty());
      EXPECT_LT(distance(call.path_m.back(), call.start_m), 0.02) << "a way out was found";
      EXPECT_EQ(r.command.left_radps, 0.0);
      EXPECT_EQ(r.command.right_radps, 0.0);
    } else {
      EXPECT_GT(std::abs(r.command.left_radps) + std::abs(r.command.right_radps), 5.0)
          << "does not go to its place";
    }
  }
}

}  // namespace
}  // namespace vsss::testing

// The goalkeeper's tree (source design, Fig. 4): Get Back to Goal, Goal Center, Goal Predict,
// Goal Spin, Goal Catch, first items first. Each scenario checks from the trace which leaf ran
// and from the wheel command that the keeper moves the right way.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/planning/ball_prediction.h"
#include "tests/core/team/scenario.h"

namespace vsss::testing {
namespace {

using bt::Status;
constexpr double kHalfPi = std::numbers::pi / 2;

// Keeper 0 on its line facing along it, main 1 and assistant 2 up the field, opponents far.
Scenario keeper_scenario(Vec2 keeper = {-0.70, 0.0}, double keeper_heading = kHalfPi,
                         ScenarioOptions o = {}) {
  Scenario s(std::move(o));
  s.ally(0, keeper, keeper_heading).ally(1, {0.0, 0.30}).ally(2, {-0.10, -0.40});
  s.opponent(0, {0.70, 0.0}, std::numbers::pi)
      .opponent(1, {0.45, 0.45}, std::numbers::pi)
      .opponent(2, {0.45, -0.45}, std::numbers::pi);
  return s;
}

TEST(Goalkeeper, GetBackToGoalWhenOutOfItsGoal) {
  Scenario s = keeper_scenario({-0.45, 0.10}, 0.0);
  s.ball({0.30, 0.20});
  s.tick();
  ASSERT_EQ(s.role(0), Role::Goalkeeper);
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "RobotInGoal", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), k, "GetBackToGoal", Status::Running));
  EXPECT_EQ(running_action(s.team(), k), "GetBackToGoal");
  // To its line (x = -0.75 + 0.05) at its own height, planned.
  ASSERT_EQ(k.rrt_calls.size(), 1u);
  EXPECT_EQ(k.rrt_calls[0].purpose, "GetBackToGoal");
  const Vec2 goal = s.to_team(k.rrt_calls[0].goal_m);
  EXPECT_NEAR(goal.x, -0.70, 1e-9);
  EXPECT_NEAR(goal.y, 0.10, 1e-9);
  ASSERT_TRUE(s.path_end(0));
  EXPECT_LT(distance(*s.path_end(0), {-0.70, 0.10}), 0.01);
  // Facing +x with the goal behind: it reverses straight back.
  const Motion m = s.motion(0);
  EXPECT_LT(m.forward_mps, -0.3);
  EXPECT_LT(m.velocity_mps.x, -0.3);
  EXPECT_NEAR(m.velocity_mps.y, 0.0, 0.05);
}

// Back to goal with the ball between the keeper and the goal: around it, not through it (that
// would be an own goal).
TEST(Goalkeeper, GetBackToGoalGoesAroundTheBall) {
  ScenarioOptions o;
  o.drive_allies = true;
  Scenario s = keeper_scenario({-0.35, 0.0}, 0.0, o);
  const Vec2 ball{-0.52, 0.0};
  s.ball(ball);
  s.tick();
  ASSERT_EQ(running_action(s.team(), s.robot(0)), "GetBackToGoal");
  bool home = false;
  for (int i = 0; i < 180 && !home; ++i) {
    s.tick();
    ASSERT_GT(distance(s.ally_pose(0).position_m, ball), 0.059) << "frame " << i;
    home = ticked_with(s.team(), s.robot(0), "RobotInGoal", Status::Success);
  }
  EXPECT_TRUE(home);
}

TEST(Goalkeeper, GetBackToGoalReachesTheLineAndHandsOver) {
  ScenarioOptions o;
  o.drive_allies = true;
  Scenario s = keeper_scenario({-0.45, 0.10}, 0.0, o);
  s.ball({0.30, 0.20});
  s.run(90);
  const Pose k = s.ally_pose(0);
  EXPECT_LT(k.position_m.x, -0.66);
  EXPECT_TRUE(ticked_with(s.team(), s.robot(0), "RobotInGoal", Status::Success));
  EXPECT_FALSE(ticked_with(s.team(), s.robot(0), "GetBackToGoal", Status::Running));
}

TEST(Goalkeeper, GoalCenterWhenTheBallIsFarAndSlow) {
  Scenario s = keeper_scenario({-0.70, 0.15});
  s.ball({0.30, 0.20});
  s.tick();
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "RobotInGoal", Status::Success));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFast", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFar", Status::Success));
  EXPECT_EQ(running_action(s.team(), k), "GoalCenter");
  EXPECT_NEAR(s.target(0).x, -0.70, 1e-9);
  EXPECT_NEAR(s.target(0).y, 0.0, 1e-9);
  // Facing +y, the centre is behind it: it backs down the line.
  const Motion m = s.motion(0);
  EXPECT_LT(m.velocity_mps.y, -0.2);
  EXPECT_NEAR(m.velocity_mps.x, 0.0, 1e-6);
}

// The required scenario: a fast ball from afar toward the own goal; the keeper goes where the
// ball's line crosses the goal line (x = -0.75), within 1 cm.
TEST(Goalkeeper, GoalPredictGoesWhereTheBallWillCrossTheGoalLine) {
  Scenario s = keeper_scenario();
  const Vec2 from{0.30, 0.25}, aim{-0.75, -0.12};
  s.ball(from, (aim - from).normalized() * 1.2);
  s.tick();
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFast", Status::Success));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallTowardOwnGoal", Status::Success));
  EXPECT_EQ(running_action(s.team(), k), "GoalPredict");
  EXPECT_NEAR(s.target(0).y, -0.12, 0.01);
  EXPECT_NEAR(s.target(0).x, -0.70, 1e-9);
  EXPECT_LT(s.motion(0).velocity_mps.y, -0.1);  // facing +y, the crossing is below: reverse

  // Still there, frame after frame, while the ball rolls in.
  for (int i = 0; i < 30; ++i) {
    s.tick();
    ASSERT_EQ(running_action(s.team(), s.robot(0)), "GoalPredict") << "frame " << i;
    const auto crossing = ball_line_crossing(s.ball_position() - s.ball_velocity() * kFrameDt,
                                             s.ball_velocity(), -0.75);
    ASSERT_TRUE(crossing);
    EXPECT_NEAR(s.target(0).y, crossing->first, 0.01);
  }
}

TEST(Goalkeeper, GoalPredictWithAnEstimatedVelocity) {
  Scenario s = keeper_scenario();
  const Vec2 from{0.35, -0.20}, aim{-0.75, 0.08};
  s.ball(from, (aim - from).normalized() * 1.0, /*send_velocity=*/false);
  s.run(6);  // the world model estimates the velocity from the positions
  EXPECT_EQ(running_action(s.team(), s.robot(0)), "GoalPredict");
  EXPECT_NEAR(s.target(0).y, 0.08, 0.01);
}

TEST(Goalkeeper, GoalPredictKeeperIsInPlaceBeforeTheBallArrives) {
  ScenarioOptions o;
  o.drive_allies = true;
  Scenario s = keeper_scenario({-0.70, 0.05}, kHalfPi, o);
  const Vec2 from{0.30, 0.30}, aim{-0.75, -0.14};
  s.ball(from, (aim - from).normalized() * 1.2);
  while (s.ball_position().x > -0.55) s.tick();
  EXPECT_NEAR(s.ally_pose(0).position_m.y, -0.14, 0.03);
  EXPECT_NEAR(s.ally_pose(0).position_m.x, -0.70, 0.02);
}

TEST(Goalkeeper, GoalSpinClearsTheBallForwardWhenNoOpponentIsNear) {
  for (const double side : {1.0, -1.0}) {
    Scenario s = keeper_scenario();
    s.ball({-0.70, 0.065 * side});
    s.tick();
    const RobotTrace& k = s.robot(0);
    EXPECT_TRUE(ticked_with(s.team(), k, "BallFar", Status::Failure));
    EXPECT_TRUE(ticked_with(s.team(), k, "BallNearRobot", Status::Success));
    EXPECT_TRUE(ticked_with(s.team(), k, "OpponentNearBall", Status::Failure));
    EXPECT_EQ(running_action(s.team(), k), "GoalSpin");
    // In place (left = -right), and the side of the robot touching the ball sweeps toward +x:
    // clockwise with the ball above, counter-clockwise with it below.
    EXPECT_DOUBLE_EQ(k.command.left_radps, -k.command.right_radps);
    const Motion m = s.motion(0);
    EXPECT_NEAR(m.forward_mps, 0.0, 1e-12);
    EXPECT_LT(m.turn_radps * side, -10.0) << "side " << side;
    const Vec2 contact = Vec2{0.0, 0.065 * side};  // ball relative to the keeper
    const Vec2 sweep = contact.perpendicular() * m.turn_radps;
    EXPECT_GT(sweep.x, 0.0);
  }
}

// An opponent near the ball: no spin (it could throw the ball to the opponent); the keeper
// blocks, between the ball and its goal.
TEST(Goalkeeper, GoalCatchInsteadOfSpinWhenAnOpponentIsNearTheBall) {
  Scenario s = keeper_scenario({-0.69, -0.04});
  const Vec2 ball{-0.64, 0.0};
  s.ball(ball);
  s.opponent(0, {-0.56, 0.06}, std::numbers::pi);
  s.tick();
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "BallNearRobot", Status::Success));
  EXPECT_TRUE(ticked_with(s.team(), k, "OpponentNearBall", Status::Success));
  EXPECT_FALSE(ticked_with(s.team(), k, "GoalSpin", Status::Running));
  EXPECT_EQ(running_action(s.team(), k), "GoalCatch");
  const Vec2 goal_side =
      ball + (Vec2{-0.75, 0.0} - ball).normalized() *
                 leaf_param(s.team(), Role::Goalkeeper, "GoalCatch", "clear_distance_m");
  EXPECT_LT(distance(s.target(0), goal_side), 1e-9);
  EXPECT_GT(s.motion(0).velocity_mps.y, 0.0);  // up the line, toward the ball's goal side
}

TEST(Goalkeeper, GoalCatchFollowsTheBallAlongTheLine) {
  Scenario s = keeper_scenario();
  s.ball({-0.35, -0.15}, {0.0, -0.2});  // near enough, slow, not toward the goal
  s.tick();
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFar", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFast", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallNearRobot", Status::Failure));
  EXPECT_EQ(running_action(s.team(), k), "GoalCatch");
  // The ball's height, led by lead_s = 0.15 s: -0.15 - 0.2 * 0.15.
  EXPECT_NEAR(s.target(0).y, -0.18, 1e-9);
  EXPECT_NEAR(s.target(0).x, -0.70, 1e-9);
  EXPECT_LT(s.motion(0).velocity_mps.y, -0.2);
}

// A ball resting in the own goal area must be cleared (kept there, it is a penalty; the main
// may not come in): the keeper comes to its goal side, then Goal Spin throws it out. It never
// touches the ball from the field side (that pushes it toward the goal).
TEST(Goalkeeper, GoalCatchComesToClearABallRestingInTheArea) {
  struct Case {
    Vec2 ball, keeper;
    bool round;  // the keeper starts on the field side: it must go round the ball
  };
  const Case cases[] = {{{-0.63, 0.30}, {-0.70, 0.0}, false},
                        {{-0.66, -0.25}, {-0.70, 0.0}, false},
                        {{-0.62, 0.02}, {-0.70, 0.0}, false},
                        {{-0.66, 0.25}, {-0.595, 0.30}, true},
                        {{-0.67, -0.10}, {-0.60, -0.05}, true}};
  for (const Case& c : cases) {
    ScenarioOptions o;
    o.drive_allies = true;
    Scenario s = keeper_scenario(c.keeper, kHalfPi, o);
    s.ball(c.ball);
    s.tick();
    const std::string where = std::to_string(c.ball.x) + ", " + std::to_string(c.ball.y);
    ASSERT_EQ(running_action(s.team(), s.robot(0)), "GoalCatch") << where;
    const Vec2 toward_goal = (Vec2{-0.75, 0.0} - c.ball).normalized();
    const auto param = [&](const char* n) {
      return leaf_param(s.team(), Role::Goalkeeper, "GoalCatch", n);
    };
    if (c.round) {
      // Planned round the ball to its goal side.
      ASSERT_EQ(s.robot(0).rrt_calls.size(), 1u) << where;
      EXPECT_EQ(s.robot(0).rrt_calls[0].purpose, "GoalCatch");
      const Vec2 goal = s.to_team(s.robot(0).rrt_calls[0].goal_m);
      EXPECT_LT(distance(goal, c.ball + toward_goal * param("round_distance_m")), 1e-9) << where;
    } else {
      // Straight to the ball's goal side, not along the line.
      EXPECT_LT(distance(s.target(0), c.ball + toward_goal * param("clear_distance_m")), 1e-9)
          << where;
    }
    bool spun = false;
    for (int i = 0; i < 150 && !spun; ++i) {
      s.tick();
      spun = running_action(s.team(), s.robot(0)) == "GoalSpin";
      const Vec2 k = s.ally_pose(0).position_m;
      if (distance(k, c.ball) < 0.059) {
        ASSERT_GT((k - c.ball).dot(toward_goal), 0.0) << where << ": touched from the field side";
      }
    }
    ASSERT_TRUE(spun) << where;
    // Close enough for the spinning square (corner 0.053 m from its centre) to reach the ball,
    // and on its goal side.
    const Vec2 k = s.ally_pose(0).position_m;
    EXPECT_LT(distance(k, c.ball), 0.053 + 0.0215) << where;
    EXPECT_GT((k - c.ball).dot(toward_goal), 0.0) << where;
  }
}

TEST(Goalkeeper, GoalCatchStaysBetweenThePosts) {
  Scenario s = keeper_scenario();
  s.ball({-0.50, 0.45});  // 0.51 m from the goal centre: not far
  s.tick();
  EXPECT_EQ(running_action(s.team(), s.robot(0)), "GoalCatch");
  EXPECT_NEAR(s.target(0).y, 0.20, 1e-9);  // max_y_m
}

TEST(Goalkeeper, FastBallAwayFromTheGoalIsNotPredicted) {
  for (const Vec2 v : {Vec2{1.0, 0.0}, Vec2{-0.8, 0.6}}) {  // away; toward the wall beside the goal
    Scenario s = keeper_scenario();
    s.ball({-0.30, 0.10}, v);
    s.tick();
    const RobotTrace& k = s.robot(0);
    EXPECT_TRUE(ticked_with(s.team(), k, "BallFast", Status::Success));
    EXPECT_TRUE(ticked_with(s.team(), k, "BallTowardOwnGoal", Status::Failure));
    EXPECT_EQ(running_action(s.team(), k), "GoalCatch");
  }
}

}  // namespace
}  // namespace vsss::testing

// The goalkeeper's tree (source design, Fig. 4): Get Back to Goal, Goal Center, Goal Predict,
// Goal Spin, Goal Catch, first items first; and what it adds: Recover and Goal Clear. Each scenario
// checks from the trace which leaf ran and from the wheel command that the keeper moves the right
// way.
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
  // The keeper at the front of its area, the ball just outside it (inside, Goal Clear plays it).
  for (const double side : {1.0, -1.0}) {
    Scenario s = keeper_scenario({-0.60, 0.0});
    s.ball({-0.56, 0.05 * side});
    s.tick();
    const RobotTrace& k = s.robot(0);
    EXPECT_TRUE(ticked_with(s.team(), k, "BallInAllyGoalArea", Status::Failure));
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
    const Vec2 contact = Vec2{0.04, 0.05 * side};  // ball relative to the keeper
    const Vec2 sweep = contact.perpendicular() * m.turn_radps;
    EXPECT_GT(sweep.x, 0.0);
  }
}

// An opponent near a ball outside the area: no spin (it could throw the ball to the opponent);
// the keeper follows the ball along its line.
TEST(Goalkeeper, GoalCatchInsteadOfSpinWhenAnOpponentIsNearTheBall) {
  Scenario s = keeper_scenario({-0.60, 0.0});
  const Vec2 ball{-0.55, 0.02};
  s.ball(ball);
  s.opponent(0, {-0.47, 0.06}, std::numbers::pi);
  s.tick();
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "BallNearRobot", Status::Success));
  EXPECT_TRUE(ticked_with(s.team(), k, "OpponentNearBall", Status::Success));
  EXPECT_FALSE(ticked_with(s.team(), k, "GoalSpin", Status::Running));
  EXPECT_EQ(running_action(s.team(), k), "GoalCatch");
  EXPECT_NEAR(s.target(0).x, -0.70, 1e-9);  // back on its line
}

// A ball in the own goal area is the keeper's to clear within 3 s, whoever stands near it (the
// old keeper stood still next to it when an opponent was close): it comes round to the ball's
// goal side, planned when far, straight when near, and spins once it touches, throwing the ball
// away from the goal (along the end wall when the ball lies against it).
TEST(Goalkeeper, GoalClearThrowsABallInTheAreaOutEvenWithAnOpponentNear) {
  struct Case {
    Vec2 ball, keeper;
    bool opponent_near;
  };
  const Case cases[] = {{{-0.63, 0.30}, {-0.70, 0.0}, false},
                        {{-0.66, -0.25}, {-0.70, 0.0}, true},
                        {{-0.62, 0.02}, {-0.70, 0.0}, true},
                        {{-0.66, 0.25}, {-0.595, 0.30}, false},
                        {{-0.67, -0.10}, {-0.60, -0.05}, true},
                        {{-0.729, 0.27}, {-0.70, 0.0}, true}};  // against the end wall
  for (const Case& c : cases) {
    ScenarioOptions o;
    o.drive_allies = true;
    Scenario s = keeper_scenario(c.keeper, kHalfPi, o);
    s.ball(c.ball);
    if (c.opponent_near) s.opponent(0, c.ball + Vec2{0.09, 0.0}, std::numbers::pi);
    s.tick();
    const std::string where = std::to_string(c.ball.x) + ", " + std::to_string(c.ball.y);
    ASSERT_EQ(running_action(s.team(), s.robot(0)), "GoalClear") << where;
    const bool on_end_wall = c.ball.x < -0.75 + 0.05;
    const Vec2 push = on_end_wall ? Vec2{0.0, c.ball.y > 0 ? 1.0 : -1.0}
                                  : (c.ball - Vec2{-0.75, 0.0}).normalized();
    bool spun = false;
    for (int i = 0; i < 150 && !spun; ++i) {
      s.tick();
      spun = s.robot(0).command.left_radps == -s.robot(0).command.right_radps &&
             std::abs(s.robot(0).command.left_radps) > 1.0;
      const Vec2 k = s.ally_pose(0).position_m;
      if (distance(k, c.ball) < 0.059) {
        ASSERT_LT((k - c.ball).dot(push), 0.0) << where << ": touched from the field side";
      }
    }
    ASSERT_TRUE(spun) << where;
    EXPECT_EQ(running_action(s.team(), s.robot(0)), "GoalClear") << where;
    const Vec2 k = s.ally_pose(0).position_m;
    // Close enough for the spinning square (corner 0.053 m from its centre) to reach the ball,
    // on its goal side, and turning so that the side touching the ball sweeps along `push`.
    EXPECT_LT(distance(k, c.ball), 0.08 + 0.005) << where;  // and one step of the drive on
    EXPECT_LT((k - c.ball).dot(push), 0.0) << where;
    const Motion m = s.motion(0);
    EXPECT_GT((c.ball - k).perpendicular().dot(push) * m.turn_radps, 0.0) << where;
  }
}

// A ball against the end wall beside the goal, no opponent near: the keeper beside it on the
// goal side pushes it along the wall, away from the goal, instead of spinning (a robot that close
// to the wall cannot turn: the keeper had spun on the spot, held, until the 3 s rule gave the
// opponent a penalty). With an opponent at the ball's other side it spins where it stands
// (GoalClearThrowsABallInTheAreaOutEvenWithAnOpponentNear): the push would be held, and a keeper
// that gave way let the opponent through to the goal.
TEST(Goalkeeper, GoalClearPushesAnUncontestedBallAlongTheEndWall) {
  // Steered by the univector field (shipped) and planned, then driven straight.
  for (const auto& [side, field] :
       {std::pair{1.0, true}, {-1.0, true}, {1.0, false}, {-1.0, false}}) {
    SCOPED_TRACE(std::to_string(side) + (field ? " field" : " planned"));
    ScenarioOptions o;
    o.drive_allies = true;
    if (!field) o.overrides.push_back("nodes.GoalClear.field_speed_mps=0");
    const Vec2 ball{-0.729, 0.27 * side};
    Scenario s = keeper_scenario({-0.705, 0.20 * side}, kHalfPi, o);
    s.ball(ball);
    // Up to the frame its front reaches the ball (the scenario does not push the ball on).
    bool spun = false, reached = false;
    for (int i = 0; i < 40 && !reached; ++i) {
      s.tick();
      ASSERT_EQ(running_action(s.team(), s.robot(0)), "GoalClear") << "at frame " << i;
      const WheelCommand& w = s.robot(0).command;
      spun = spun || (w.left_radps == -w.right_radps && std::abs(w.left_radps) > 1.0);
      EXPECT_GE(s.motion(0).velocity_mps.y * side, 0.0) << "away from the ball at frame " << i;
      reached = (ball.y - s.ally_pose(0).position_m.y) * side < 0.0375 + 0.0215;
    }
    EXPECT_TRUE(reached) << "never drove along the wall to the ball";
    EXPECT_FALSE(spun);
  }
}

// A keeper in the goal mouth and a ball against the end wall beyond the post: the keeper comes
// out along the line its centre can keep off the wall (it had driven along the ball's own line,
// into the post, and stayed there until the 3 s were up), and reaches the ball there.
TEST(Goalkeeper, GoalClearComesOutOfTheGoalMouthPastThePost) {
  ScenarioOptions o;
  o.drive_allies = true;
  const Vec2 ball{-0.729, -0.28};
  Scenario s = keeper_scenario({-0.735, -0.04}, -kHalfPi, o);
  s.ball(ball);
  const FieldGeometry& f = s.config().field;
  const double post_y = f.goal_width_m / 2;
  bool reached = false;
  for (int i = 0; i < 90 && !reached; ++i) {
    s.tick();
    ASSERT_EQ(running_action(s.team(), s.robot(0)), "GoalClear") << "at frame " << i;
    const Vec2 k = s.ally_pose(0).position_m;
    // Level with the post or beyond, the robot's square must clear the end wall.
    if (std::abs(k.y) > post_y - f.robot_size_m / 2) {
      ASSERT_GE(k.x, -f.half_length_m() + f.robot_size_m / 2) << "into the post at frame " << i;
    }
    reached = distance(k, ball) < 0.07;
  }
  EXPECT_TRUE(reached);
}

TEST(Goalkeeper, GoalCatchFollowsTheBallAlongTheLine) {
  Scenario s = keeper_scenario();
  s.ball({-0.35, -0.10}, {0.0, -0.2});  // near enough, slow, not toward the goal
  s.tick();
  const RobotTrace& k = s.robot(0);
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFar", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallFast", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), k, "BallNearRobot", Status::Failure));
  EXPECT_EQ(running_action(s.team(), k), "GoalCatch");
  // The ball's height, led by lead_s = 0.15 s: -0.10 - 0.2 * 0.15 (within max_y_m).
  ASSERT_GT(leaf_param(s.team(), Role::Goalkeeper, "GoalCatch", "max_y_m"), 0.13);
  EXPECT_NEAR(s.target(0).y, -0.13, 1e-9);
  EXPECT_NEAR(s.target(0).x, -0.70, 1e-9);
  EXPECT_LT(s.motion(0).velocity_mps.y, -0.2);
}

TEST(Goalkeeper, GoalCatchStaysBetweenThePosts) {
  Scenario s = keeper_scenario();
  s.ball({-0.50, 0.45});  // 0.51 m from the goal centre: not far
  s.tick();
  EXPECT_EQ(running_action(s.team(), s.robot(0)), "GoalCatch");
  EXPECT_NEAR(s.target(0).y, leaf_param(s.team(), Role::Goalkeeper, "GoalCatch", "max_y_m"), 1e-9);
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

// The source design: ball far -> Goal Center, fast or not; only a fast ball coming at the goal is
// predicted. (The old tree let any fast ball skip Goal Center, and a fast ball moving away pulled
// the keeper to a post.)
TEST(Goalkeeper, AFastBallFarAndMovingAwayKeepsTheKeeperCentred) {
  for (const Vec2 v : {Vec2{1.0, 0.0}, Vec2{0.6, -0.8}}) {
    Scenario s = keeper_scenario({-0.70, 0.12});
    s.ball({0.10, 0.30}, v);
    s.tick();
    const RobotTrace& k = s.robot(0);
    EXPECT_TRUE(ticked_with(s.team(), k, "BallFar", Status::Success));
    EXPECT_TRUE(ticked_with(s.team(), k, "BallFast", Status::Success));
    EXPECT_TRUE(ticked_with(s.team(), k, "BallTowardOwnGoal", Status::Failure));
    EXPECT_EQ(running_action(s.team(), k), "GoalCenter");
    EXPECT_NEAR(s.target(0).y, 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace vsss::testing

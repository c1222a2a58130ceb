// The main player's tree (source design, Fig. 5): Wait for Ball to leave Ally Goalie Area; the
// attack (RRT to Ball aiming to Enemy Goal, Predictive RRT to Ball, Shoot to Goal); Free Ball
// Foul Follow Line; Spin Principal; the clearance (RRT to Ball aiming to far from Ally Goal,
// Shoot to Far from Ally Goal). The assistant's Position at the optimal place is here too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/behaviours/conditions.h"
#include "core/geometry/angle.h"
#include "core/planning/ball_prediction.h"
#include "tests/core/team/scenario.h"

namespace vsss::testing {
namespace {

using bt::Status;
constexpr double kRobotHalf = 0.0375;
constexpr double kNoContact = kRobotHalf + 0.0215;  // robot centre to ball centre at contact

Vec2 enemy_aim(Vec2 ball) {
  return (Vec2{0.75, 0.0} - ball).normalized();
}
Vec2 clear_aim(Vec2 ball) {
  return (ball - Vec2{-0.75, 0.0}).normalized();
}

// Keeper 0 in goal, main 1 at `main`, assistant 2 at `assistant`, opponents out of the way.
Scenario main_scenario(Vec2 main, double main_heading, Vec2 assistant = {-0.45, -0.45},
                       ScenarioOptions o = {}) {
  Scenario s(std::move(o));
  s.ally(0, {-0.70, 0.0}, std::numbers::pi / 2).ally(1, main, main_heading).ally(2, assistant);
  // Opponent 0 beside its goal, off the shot line (a keeper on it moves the aim: see Aim tests).
  s.opponent(0, {0.70, 0.30}, std::numbers::pi)
      .opponent(1, {0.50, 0.50}, std::numbers::pi)
      .opponent(2, {0.50, -0.55}, std::numbers::pi);
  return s;
}

// The velocity points at `target` (within `cos_min` of its direction) at more than `min_mps`.
void expect_moves_toward(const Scenario& s, int id, Vec2 target, double min_mps = 0.05,
                         double cos_min = 0.9) {
  const Motion m = s.motion(id);
  const Vec2 to = target - s.ally_pose(id).position_m;
  ASSERT_GT(m.velocity_mps.norm(), min_mps) << "robot " << id << " does not move";
  EXPECT_GT(m.velocity_mps.normalized().dot(to.normalized()), cos_min)
      << "robot " << id << " moves along (" << m.velocity_mps.x << ", " << m.velocity_mps.y
      << "), the target is along (" << to.x << ", " << to.y << ")";
}

bool in_area_with_body(const FieldGeometry& f, Vec2 p) {
  return f.in_own_goal_area(p, kRobotHalf);
}

// Points along the polyline, every centimetre.
std::vector<Vec2> densify(const std::vector<Vec2>& path) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(distance(path[i], path[i + 1]) / 0.01));
    for (int k = 0; k < n; ++k) out.push_back(path[i] + (path[i + 1] - path[i]) * (double(k) / n));
  }
  if (!path.empty()) out.push_back(path.back());
  return out;
}

// --- Wait for Ball to leave Ally Goalie Area --------------------------------------------------

// The required scenario: the ball in the own goal area; the main waits outside it.
TEST(Main, WaitsOutsideTheGoalAreaWhileTheBallIsInIt) {
  Scenario s = main_scenario({-0.20, 0.25}, 0.0, {0.20, -0.30});
  s.ball({-0.68, 0.10});
  s.tick();
  ASSERT_EQ(s.role(1), Role::Main);
  const RobotTrace& r = s.robot(1);
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInAllyGoalArea", Status::Success));
  EXPECT_EQ(running_action(s.team(), r), "WaitForBallToLeaveAllyGoalieArea");
  ASSERT_EQ(r.rrt_calls.size(), 1u);
  EXPECT_EQ(r.rrt_calls[0].purpose, "WaitForBallToLeaveAllyGoalieArea");
  // main_wait.txt: in front of the area at the ball's height.
  const Vec2 goal = s.to_team(r.rrt_calls[0].goal_m);
  EXPECT_NEAR(goal.x, -0.50, 1e-6);
  EXPECT_NEAR(goal.y, 0.10, 1e-6);
  const auto end = s.path_end(1);
  ASSERT_TRUE(end);
  EXPECT_FALSE(in_area_with_body(s.field(), *end)) << end->x << ", " << end->y;
  EXPECT_FALSE(in_area_with_body(s.field(), s.target(1)));
  for (Vec2 p : densify(s.path(1))) EXPECT_FALSE(in_area_with_body(s.field(), p));
  expect_moves_toward(s, 1, s.target(1), 0.05, 0.7);
}

TEST(Main, WaitingMainNeverEntersTheAreaAndHoldsItsPost) {
  ScenarioOptions o;
  o.drive_allies = true;
  // Starts beside the area, on the far side of the ball.
  Scenario s = main_scenario({-0.55, 0.50}, -std::numbers::pi / 2, {0.20, -0.30}, o);
  s.hide_ally(2);  // no assistant to take over meanwhile
  s.ball({-0.66, -0.15});
  for (int i = 0; i < 180; ++i) {
    s.tick();
    ASSERT_EQ(running_action(s.team(), s.robot(1)), "WaitForBallToLeaveAllyGoalieArea");
    const Vec2 p = s.ally_pose(1).position_m;
    ASSERT_FALSE(in_area_with_body(s.field(), p)) << "frame " << i << " at " << p.x << ", " << p.y;
  }
  EXPECT_NEAR(s.ally_pose(1).position_m.x, -0.50, 0.03);
  EXPECT_NEAR(s.ally_pose(1).position_m.y, -0.15, 0.03);
}

// --- the attack ---------------------------------------------------------------------------

TEST(Main, RrtToBallAimingEnemyGoalPlansBehindTheBall) {
  Scenario s = main_scenario({-0.25, 0.20}, 0.0);
  const Vec2 ball{0.15, -0.05};
  s.ball(ball);
  s.tick();
  ASSERT_EQ(s.role(1), Role::Main);
  const RobotTrace& r = s.robot(1);
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInAllyGoalArea", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), r, "FreeBallRestart", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInCornerQuadrant", Status::Failure));
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInDefence", Status::Failure));
  EXPECT_EQ(running_action(s.team(), r), "RRTToBallAimingEnemyGoal");
  ASSERT_FALSE(r.rrt_calls.empty());
  EXPECT_EQ(r.rrt_calls[0].purpose, "RRTToBallAimingEnemyGoal");
  const Vec2 behind = ball - enemy_aim(ball) * leaf_param(s.team(), Role::Main,
                                                          "RRTToBallAimingEnemyGoal", "behind_m");
  const Vec2 goal = s.to_team(r.rrt_calls[0].goal_m);
  EXPECT_NEAR(goal.x, behind.x, 1e-9);
  EXPECT_NEAR(goal.y, behind.y, 1e-9);
  ASSERT_TRUE(s.path_end(1));
  EXPECT_LT(distance(*s.path_end(1), behind), 0.01);
  // The path does not touch the ball: the robot comes from behind, it does not push it now.
  for (Vec2 p : densify(s.path(1))) EXPECT_GT(distance(p, ball), kNoContact + 0.02);
  expect_moves_toward(s, 1, s.target(1), 0.05, 0.5);
}

TEST(Main, RrtToBallGoesAroundABallItIsInFrontOf) {
  ScenarioOptions o;
  o.drive_allies = true;
  o.overrides = {"nodes.RRTToBallAimingEnemyGoal.field_radius_m=0",
                 "nodes.PredictiveRRTToBall.field_radius_m=0"};  // the RRT all the way
  // In front of the ball (between it and the enemy goal), facing it.
  Scenario s = main_scenario({0.35, 0.0}, std::numbers::pi, {-0.45, -0.45}, o);
  s.hide_ally(2);  // no assistant to take over the ball meanwhile
  const Vec2 ball{0.15, 0.0};
  s.ball(ball);
  s.tick();
  EXPECT_EQ(running_action(s.team(), s.robot(1)), "RRTToBallAimingEnemyGoal");
  for (Vec2 p : densify(s.path(1))) EXPECT_GT(distance(p, ball), kNoContact + 0.02);
  // The robot gets around and behind the ball without touching it.
  bool shot = false;
  for (int i = 0; i < 240 && !shot; ++i) {
    s.tick();
    shot = running_action(s.team(), s.robot(1)) == "ShootToGoal";
    if (!shot) {
      ASSERT_GT(distance(s.ally_pose(1).position_m, ball), kNoContact) << "frame " << i;
    }
  }
  EXPECT_TRUE(shot);
  EXPECT_LT(s.ally_pose(1).position_m.x, ball.x);
}

TEST(Main, PredictiveRrtToBallPlansToWhereTheBallWillBe) {
  const Vec2 ball{0.15, -0.05}, v{0.0, 0.15};
  const Vec2 aim = enemy_aim(ball);
  // Near the point behind the ball, but turned 0.6 rad off the aim: not aligned yet. The
  // univector field, which would steer this near the ball, is off: this is the RRT.
  const Vec2 me = ball - aim * 0.13;
  ScenarioOptions o;
  o.overrides = {"nodes.PredictiveRRTToBall.field_radius_m=0"};
  Scenario s = main_scenario(me, aim.angle_rad() + 0.6, {-0.45, -0.45}, o);
  s.ball(ball, v);
  s.tick();
  ASSERT_EQ(s.role(1), Role::Main);
  const RobotTrace& r = s.robot(1);
  EXPECT_TRUE(ticked_with(s.team(), r, "RRTToBallAimingEnemyGoal", Status::Success));
  EXPECT_EQ(running_action(s.team(), r), "PredictiveRRTToBall");
  ASSERT_EQ(r.rrt_calls.size(), 1u);
  EXPECT_EQ(r.rrt_calls[0].purpose, "PredictiveRRTToBall");
  // Linear prediction over the time to reach the ball at approach_speed_mps = 0.6.
  const auto param = [&](const char* n) {
    return leaf_param(s.team(), Role::Main, "PredictiveRRTToBall", n);
  };
  const double eta =
      std::min(param("max_horizon_s"), distance(me, ball) / param("approach_speed_mps"));
  const Vec2 expected = ball + v * eta - aim * param("behind_m");
  const Vec2 goal = s.to_team(r.rrt_calls[0].goal_m);
  EXPECT_NEAR(goal.x, expected.x, 1e-9);
  EXPECT_NEAR(goal.y, expected.y, 1e-9);
  EXPECT_GT(goal.y, ball.y - aim.y * param("behind_m"));  // ahead of the ball's present position
  expect_moves_toward(s, 1, expected, 0.02, 0.3);
}

// Runs the main from `start` (facing +y) to a still ball; at the first touch, how far the push
// (ball centre from robot centre) is off the aim, and whether the robot was moving toward the
// enemy goal. Fails the test if the first tick planned with RRT or the robot never touches.
struct FirstTouch {
  double off_rad = 0.0;
  bool moving_goalward = false;
};
FirstTouch first_touch(Vec2 start, Vec2 ball, std::vector<std::string> overrides = {}) {
  ScenarioOptions o;
  o.drive_allies = true;
  o.overrides = std::move(overrides);
  Scenario s = main_scenario(start, std::numbers::pi / 2, {-0.45, -0.45}, o);
  s.hide_ally(2);  // no assistant to take over the ball meanwhile
  s.ball(ball);
  s.tick();
  EXPECT_EQ(s.robot(1).role, Role::Main);
  EXPECT_TRUE(s.robot(1).rrt_calls.empty()) << "from " << start.x << ", " << start.y;
  const Vec2 aim = enemy_aim(ball);
  for (int i = 0; i < 240; ++i) {
    s.tick();
    const Vec2 p = s.ally_pose(1).position_m;
    if (distance(p, ball) <= kNoContact)
      return {std::abs(angle_difference_rad((ball - p).angle_rad(), aim.angle_rad())),
              s.motion(1).velocity_mps.dot(aim) > 0.1};
  }
  ADD_FAILURE() << "from " << start.x << ", " << start.y << ": never reached the ball";
  return {std::numbers::pi, false};
}

// Within field_radius_m of the ball the last stretch is steered by the univector field: no RRT
// call, and from in front of the ball, from behind it and from beside it the robot comes round
// and first meets the ball from behind, moving toward the enemy goal: the push is within 45
// degrees of the aim, so the ball goes toward the goal.
TEST(Main, NearTheBallTheFieldBringsTheMainBehindItMovingAlongTheAim) {
  const Vec2 ball{0.15, -0.05};
  for (const Vec2 start : {Vec2{0.35, 0.02}, Vec2{-0.10, -0.20}, Vec2{-0.05, 0.15}}) {
    const FirstTouch t = first_touch(start, ball);
    EXPECT_LT(t.off_rad, std::numbers::pi / 4) << "from " << start.x << ", " << start.y;
    EXPECT_TRUE(t.moving_goalward) << "from " << start.x << ", " << start.y;
  }
}

// Close beside the ball, nearer than the spirals turn at speed, the robot brushes the ball's side
// first (it goes off sideways). behaviour.ball_avoid_angle_rad makes the ball an obstacle until
// the robot is lined up: then it comes round and meets it from behind. Shipped off: in matches
// against univector the robot that keeps off the ball loses it (docs/control.md).
TEST(Main, BallAvoidAngleKeepsARobotBesideTheBallOffItUntilLinedUp) {
  const Vec2 ball{0.15, -0.05}, beside{0.05, 0.20};
  EXPECT_GT(first_touch(beside, ball).off_rad, std::numbers::pi / 4);
  const FirstTouch t = first_touch(beside, ball, {"behaviour.ball_avoid_angle_rad=0.52"});
  EXPECT_LT(t.off_rad, std::numbers::pi / 4);
  EXPECT_TRUE(t.moving_goalward);
}

// A ball just in front of the own goal area: the main, beside the goal, comes round outside the
// area (a second defender in it is a penalty); the field, which would take it round the ball
// through the area, does not steer there.
TEST(Main, AtItsOwnGoalAreaTheMainKeepsOutOfIt) {
  ScenarioOptions o;
  o.drive_allies = true;
  const Vec2 ball{-0.50, 0.05};
  Scenario s = main_scenario({-0.45, 0.42}, 0.0, {-0.45, -0.45}, o);
  s.hide_ally(2);
  s.ball(ball);
  for (int i = 0; i < 180; ++i) {
    s.tick();
    const Vec2 p = s.ally_pose(1).position_m;
    ASSERT_FALSE(s.field().in_own_goal_area(p)) << "frame " << i << " at " << p.x << ", " << p.y;
  }
  EXPECT_LT(distance(s.ally_pose(1).position_m, ball), kNoContact + 0.05);
}

TEST(Main, ShootToGoalWhenAligned) {
  const Vec2 ball{0.20, 0.10};
  const Vec2 aim = enemy_aim(ball);
  for (const double flip : {0.0, std::numbers::pi}) {  // either end of the robot may lead
    Scenario s = main_scenario(ball - aim * 0.07, aim.angle_rad() + flip);
    s.ball(ball);
    s.tick();
    const RobotTrace& r = s.robot(1);
    EXPECT_TRUE(ticked_with(s.team(), r, "RRTToBallAimingEnemyGoal", Status::Success));
    EXPECT_TRUE(ticked_with(s.team(), r, "PredictiveRRTToBall", Status::Success));
    EXPECT_TRUE(ticked_with(s.team(), r, "AlignedWithBallAndGoal", Status::Success));
    EXPECT_EQ(running_action(s.team(), r), "ShootToGoal");
    EXPECT_TRUE(r.rrt_calls.empty());  // straight, no planning
    const Motion m = s.motion(1);
    EXPECT_GT(m.velocity_mps.dot(aim), 0.5) << "flip " << flip;
    EXPECT_GT(m.velocity_mps.normalized().dot(aim), 0.99);
    EXPECT_EQ(m.forward_mps > 0, flip == 0.0);
  }
}

// --- Free Ball Foul Follow Line -------------------------------------------------------------

// The required scenario: FREE_BALL, then STOP, then GAME_ON: the main races for the ball.
TEST(Main, FreeBallRestartRacesForTheBall) {
  for (const bool ours : {true, false}) {
    const Vec2 mark{0.375, 0.25};
    ScenarioOptions o;
    o.drive_allies = true;  // robots that do not move would be stuck after a second
    Scenario s = main_scenario(mark - Vec2{0.20, 0.0}, 0.0, {-0.20, -0.35}, o);
    s.opponent(0, mark + Vec2{0.20, 0.0}, std::numbers::pi);
    s.ball(mark);
    s.referee(Foul::FreeBall, ours, Quadrant::Q1).run(30);
    for (const RobotTrace& r : s.last().robots) {
      EXPECT_TRUE(r.nodes.empty());
      EXPECT_EQ(r.command, WheelCommand{});
    }
    s.referee(Foul::Stop).run(30);
    for (const RobotTrace& r : s.last().robots) EXPECT_TRUE(r.nodes.empty());
    s.referee(Foul::GameOn).tick();
    const RobotTrace& r = s.robot(1);
    ASSERT_EQ(r.role, Role::Main);
    EXPECT_TRUE(ticked_with(s.team(), r, "FreeBallRestart", Status::Success));
    EXPECT_EQ(running_action(s.team(), r), "FreeBallFoulFollowLine") << "ours " << ours;
    const Vec2 expected =
        mark +
        enemy_aim(mark) * leaf_param(s.team(), Role::Main, "FreeBallFoulFollowLine", "through_m");
    EXPECT_NEAR(s.target(1).x, expected.x, 1e-9);
    EXPECT_NEAR(s.target(1).y, expected.y, 1e-9);
    expect_moves_toward(s, 1, mark, 0.5, 0.95);  // flat out, at the ball
    // Only for the restart: a second later the normal attack is back.
    s.run(61);
    EXPECT_TRUE(ticked_with(s.team(), s.robot(1), "FreeBallRestart", Status::Failure));
    EXPECT_NE(running_action(s.team(), s.robot(1)), "FreeBallFoulFollowLine");
  }
}

TEST(Main, FreeBallInTheOwnHalfAlsoRaces) {
  const Vec2 mark{-0.375, -0.25};
  Scenario s = main_scenario(mark - Vec2{0.20, 0.0}, 0.0, {0.0, 0.35});
  s.ball(mark);
  s.referee(Foul::FreeBall, false, Quadrant::Q3).run(10);
  s.referee(Foul::Stop).run(10);
  s.referee(Foul::GameOn).tick();
  EXPECT_EQ(running_action(s.team(), s.robot(1)), "FreeBallFoulFollowLine");
  expect_moves_toward(s, 1, mark, 0.5, 0.9);
}

// --- Penalty Kick ---------------------------------------------------------------------------

// Our penalty: the kicker, placed a run-up behind the mark on the line into one side of the goal
// (the shipped placement), drives through the ball at that side, inside the post, at full speed,
// for the kick only; on the opponent's penalty the usual attack plays.
TEST(Main, OurPenaltyKickDrivesFromTheRunUpThroughTheBallAtTheSideOfTheGoal) {
  const FieldGeometry field;
  const Vec2 mark{field.penalty_mark_x_m, 0.0};
  for (const double side : {1.0, -1.0}) {
    for (const bool ours : {true, false}) {
      SCOPED_TRACE(std::string(ours ? "ours" : "theirs") + ", side " + std::to_string(side));
      const Vec2 runup = mark + Vec2{-0.325, -0.13 * side};
      ScenarioOptions o;
      o.drive_allies = true;
      Scenario s = main_scenario(runup, (mark - runup).angle_rad(), {-0.15, 0.35}, o);
      s.opponent(0, {field.half_length_m() - 0.04, 0.0}, std::numbers::pi / 2);  // on its line
      s.ball(mark);
      s.referee(Foul::PenaltyKick, ours).run(30);
      s.referee(Foul::Stop).run(30);
      s.referee(Foul::GameOn).tick();
      const RobotTrace& r = s.robot(1);
      ASSERT_EQ(r.role, Role::Main);
      if (!ours) {
        EXPECT_TRUE(ticked_with(s.team(), r, "PenaltyRestart", Status::Failure));
        EXPECT_NE(running_action(s.team(), r), "PenaltyShot");
        continue;
      }
      ASSERT_EQ(running_action(s.team(), r), "PenaltyShot");
      const double margin = leaf_param(s.team(), Role::Main, "PenaltyShot", "post_margin_m");
      const Vec2 aim{field.half_length_m(), side * (field.goal_width_m / 2 - margin)};
      EXPECT_NEAR(s.target(1).x, aim.x, 1e-9);
      EXPECT_NEAR(s.target(1).y, aim.y, 1e-9);
      // Along the run-up line: at the ball, and through it at the side of the goal.
      EXPECT_LT(std::abs((aim - runup).normalized().cross(mark - runup)), 0.01);
      s.run(12);
      ASSERT_EQ(running_action(s.team(), s.robot(1)), "PenaltyShot");
      expect_moves_toward(s, 1, mark, 0.4, 0.99);
      // The kick only: after its window the attack is back (the scenario's ball stays where it
      // was, so the kicker, driven on past it, may have handed the main role on).
      const double window_s = leaf_param(s.team(), Role::Main, "PenaltyRestart", "window_s");
      s.run(static_cast<int>(window_s / kFrameDt) + 2 - 12);
      bool main_seen = false;
      for (const RobotTrace& t : s.last().robots) {
        EXPECT_NE(running_action(s.team(), t), "PenaltyShot") << "robot " << t.robot_id;
        if (t.role != Role::Main) continue;
        main_seen = true;
        EXPECT_TRUE(ticked_with(s.team(), t, "PenaltyRestart", Status::Failure));
      }
      EXPECT_TRUE(main_seen);
    }
  }
}

// --- Spin Principal -------------------------------------------------------------------------

// One opponent at most near the ball in these: with two the main keeps out of the heap instead
// (tests/core/team/recovery_test.cpp).
Scenario spin_scenario(Vec2 main, double main_heading, Vec2 assistant) {
  Scenario s = main_scenario(main, main_heading, assistant);
  s.opponent(1, {0.10, 0.30}, std::numbers::pi);
  return s;
}

TEST(Main, SpinPrincipalComesToACornerBall) {
  const Vec2 ball{0.67, 0.55};
  const Vec2 me{0.40, 0.40};
  Scenario s = spin_scenario(me, (ball - me).angle_rad(), {-0.30, -0.30});
  s.ball(ball);
  s.tick();
  ASSERT_EQ(s.role(1), Role::Main);
  const RobotTrace& r = s.robot(1);
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInCornerQuadrant", Status::Success));
  EXPECT_EQ(running_action(s.team(), r), "SpinPrincipal");
  expect_moves_toward(s, 1, ball, 0.3, 0.95);
}

TEST(Main, SpinPrincipalPushesToTheCentreInAnAttackingCornerElseForward) {
  struct Case {
    Vec2 ball, offset;  // robot = ball + offset
    Vec2 push;          // where the ball should go
  };
  const Case cases[] = {
      {{0.67, 0.55}, {-0.065, 0.0}, {0.0, -1.0}},  // attack, top: toward y = 0
      {{0.67, -0.55}, {-0.065, 0.0}, {0.0, 1.0}},  // attack, bottom
      {{-0.67, -0.55}, {0.0, 0.065}, {1.0, 0.0}},  // defence: forward
      {{-0.67, 0.55}, {0.0, -0.065}, {1.0, 0.0}},
      // Against a side wall between the corners, in attack too: along the wall toward the goal
      // (an opponent pinning it presses it into the wall; a throw off the wall meets it).
      {{0.30, 0.625}, {0.0, -0.065}, {1.0, 0.0}},
      {{0.30, -0.625}, {0.0, 0.065}, {1.0, 0.0}},
      {{-0.30, 0.625}, {0.0, -0.065}, {1.0, 0.0}},
  };
  for (const Case& c : cases) {
    Scenario s = spin_scenario(c.ball + c.offset, std::numbers::pi / 2, {0.0, 0.0});
    s.ball(c.ball);
    s.tick();
    ASSERT_EQ(s.role(1), Role::Main);
    const RobotTrace& r = s.robot(1);
    ASSERT_EQ(running_action(s.team(), r), "SpinPrincipal") << c.ball.x << ", " << c.ball.y;
    EXPECT_DOUBLE_EQ(r.command.left_radps, -r.command.right_radps);
    const Motion m = s.motion(1);
    ASSERT_GT(std::abs(m.turn_radps), 10.0);
    // The robot's side touching the ball moves along the push.
    const Vec2 sweep = (c.ball - (c.ball + c.offset)).perpendicular() * m.turn_radps;
    EXPECT_GT(sweep.normalized().dot(c.push), 0.99) << c.ball.x << ", " << c.ball.y;
  }
}

// --- the clearance --------------------------------------------------------------------------

TEST(Main, RrtToBallAimingFarFromAllyGoalInDefence) {
  const Vec2 ball{-0.42, 0.12};
  Scenario s = main_scenario({-0.15, 0.30}, 0.0);
  s.ball(ball);
  s.tick();
  ASSERT_EQ(s.role(1), Role::Main);
  const RobotTrace& r = s.robot(1);
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInDefence", Status::Success));
  EXPECT_TRUE(ticked_with(s.team(), r, "BallInCornerQuadrant", Status::Failure));
  EXPECT_EQ(running_action(s.team(), r), "RRTToBallAimingFarFromAllyGoal");
  ASSERT_FALSE(r.rrt_calls.empty());
  EXPECT_EQ(r.rrt_calls[0].purpose, "RRTToBallAimingFarFromAllyGoal");
  const Vec2 behind =
      ball - clear_aim(ball) *
                 leaf_param(s.team(), Role::Main, "RRTToBallAimingFarFromAllyGoal", "behind_m");
  const Vec2 goal = s.to_team(r.rrt_calls[0].goal_m);
  EXPECT_NEAR(goal.x, behind.x, 1e-9);
  EXPECT_NEAR(goal.y, behind.y, 1e-9);
  // It comes round the ball (it is on the wrong side), never through it.
  for (Vec2 p : densify(s.path(1))) EXPECT_GT(distance(p, ball), kNoContact + 0.02);
  expect_moves_toward(s, 1, s.target(1), 0.05, 0.3);
}

TEST(Main, ShootToFarFromAllyGoalWhenAligned) {
  const Vec2 ball{-0.42, 0.12};
  const Vec2 aim = clear_aim(ball);
  Scenario s = main_scenario(ball - aim * 0.07, aim.angle_rad());
  s.ball(ball);
  s.tick();
  const RobotTrace& r = s.robot(1);
  EXPECT_TRUE(ticked_with(s.team(), r, "RRTToBallAimingFarFromAllyGoal", Status::Success));
  EXPECT_TRUE(ticked_with(s.team(), r, "AlignedWithBallAndFarFromAllyGoal", Status::Success));
  EXPECT_EQ(running_action(s.team(), r), "ShootToFarFromAllyGoal");
  const Motion m = s.motion(1);
  EXPECT_GT(m.velocity_mps.dot(aim), 0.5);
  EXPECT_GT(m.velocity_mps.normalized().dot(aim), 0.99);
}

// Near the point behind the ball but facing across the aim: the main must finish getting into
// position, not stop (the clearance sequence has no Predictive step to turn it).
TEST(Main, ClearanceNearTheBallButMisalignedKeepsPositioning) {
  ScenarioOptions o;
  o.drive_allies = true;
  const Vec2 ball{-0.42, 0.12};
  const Vec2 aim = clear_aim(ball);
  Scenario s = main_scenario(ball - aim * 0.10 + aim.perpendicular() * 0.02,
                             aim.angle_rad() + std::numbers::pi / 2, {-0.45, -0.45}, o);
  s.ball(ball);
  s.tick();
  const RobotTrace& r = s.robot(1);
  EXPECT_NE(r.root_status, Status::Failure);
  EXPECT_EQ(running_action(s.team(), r), "RRTToBallAimingFarFromAllyGoal");
  EXPECT_GT(std::abs(s.motion(1).turn_radps) + std::abs(s.motion(1).forward_mps), 0.1);
  bool shot = false;
  for (int i = 0; i < 120 && !shot; ++i) {
    s.tick();
    ASSERT_NE(s.robot(1).root_status, Status::Failure) << "frame " << i;
    shot = running_action(s.team(), s.robot(1)) == "ShootToFarFromAllyGoal";
  }
  EXPECT_TRUE(shot);
}

// --- the assistant --------------------------------------------------------------------------

TEST(Assistant, PositionAtOptimalPlaceHoldsTheTrainedPose) {
  struct Case {
    Vec2 ball, place;
  };
  // Samples of config/positioning/assistant.txt (and the mirror image of one).
  const Case cases[] = {{{0.20, 0.0}, {-0.10, 0.0}},
                        {{0.40, 0.20}, {0.10, 0.09}},
                        {{0.40, -0.20}, {0.10, -0.09}},
                        {{-0.40, 0.20}, {-0.50, 0.14}}};
  for (const Case& c : cases) {
    Scenario s = main_scenario(c.ball - Vec2{0.12, 0.0}, 0.0, {-0.30, -0.50});
    s.ball(c.ball);
    s.tick();
    ASSERT_EQ(s.role(2), Role::Assistant);
    const RobotTrace& r = s.robot(2);
    EXPECT_EQ(running_action(s.team(), r), "PositionAtOptimalPlace");
    ASSERT_EQ(r.rrt_calls.size(), 1u);
    EXPECT_EQ(r.rrt_calls[0].purpose, "PositionAtOptimalPlace");
    const Vec2 goal = s.to_team(r.rrt_calls[0].goal_m);
    EXPECT_NEAR(goal.x, c.place.x, 1e-9) << c.ball.x << ", " << c.ball.y;
    EXPECT_NEAR(goal.y, c.place.y, 1e-9) << c.ball.x << ", " << c.ball.y;
    EXPECT_GT(s.motion(2).velocity_mps.dot(s.target(2) - s.ally_pose(2).position_m), 0.0);
  }
}

TEST(Assistant, ReachesItsPlace) {
  ScenarioOptions o;
  o.drive_allies = true;
  // The scenario's ball is not pushed: the main drives through it and comes round again, and
  // by the univector field it comes round close enough to the assistant for the coach to swap
  // them; with the RRT it keeps away and the assistant holds its role.
  o.overrides = {"nodes.RRTToBallAimingEnemyGoal.field_radius_m=0",
                 "nodes.PredictiveRRTToBall.field_radius_m=0"};
  Scenario s = main_scenario({0.05, 0.0}, 0.0, {-0.30, -0.50}, o);
  s.ball({0.20, 0.0});
  s.run(150);
  ASSERT_EQ(s.role(2), Role::Assistant);
  EXPECT_LT(distance(s.ally_pose(2).position_m, {-0.10, 0.0}), 0.03);
}

}  // namespace
}  // namespace vsss::testing

namespace vsss {
namespace {

// The shot goes where the goalkeeper is not: the centre while it is open, a third of the way
// to the more open post when an opponent stands on the centre line.
TEST(Aim, EnemyGoalAimAvoidsAnOpponentOnTheCentreLine) {
  WorldState w;
  w.ball = {true, {0.30, 0.0}, {}, 0};
  EXPECT_EQ(aim_direction(w, Aim::EnemyGoal), (Vec2{1.0, 0.0}));
  RobotState keeper;
  keeper.present = true;
  keeper.pose.position_m = {0.70, 0.03};  // on the centre line, a little to +y
  w.opponents.push_back(keeper);
  const Vec2 aim = aim_direction(w, Aim::EnemyGoal);
  const Vec2 expected = (Vec2{0.75, -w.field.goal_width_m / 3.0} - w.ball.position_m).normalized();
  EXPECT_NEAR(aim.x, expected.x, 1e-12);
  EXPECT_NEAR(aim.y, expected.y, 1e-12);
  keeper.pose.position_m = {0.70, 0.30};  // beside the goal: the centre is open again
  w.opponents = {keeper};
  EXPECT_EQ(aim_direction(w, Aim::EnemyGoal), (Vec2{1.0, 0.0}));
}

// A ball against a side wall is pushed along the wall: the point behind it on a line to the
// goal would be inside the wall.
TEST(Aim, BallAgainstASideWallIsPushedAlongIt) {
  WorldState w;
  w.ball = {true, {0.0, 0.63}, {}, 0};
  EXPECT_EQ(aim_direction(w, Aim::EnemyGoal), (Vec2{1.0, 0.0}));
  EXPECT_EQ(aim_direction(w, Aim::FarFromAllyGoal), (Vec2{1.0, 0.0}));
  w.ball.position_m = {0.0, 0.55};  // off the wall: aimed at the goal again
  const Vec2 to_goal = (Vec2{0.75, 0.0} - w.ball.position_m).normalized();
  EXPECT_EQ(aim_direction(w, Aim::EnemyGoal), to_goal);
}

}  // namespace
}  // namespace vsss

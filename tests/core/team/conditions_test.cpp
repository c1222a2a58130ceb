// Every condition leaf, both ways: each runs alone as the main's whole tree (a one-leaf tree file
// replacing config/trees/main.xml, parameters from config/strategy.json), so the root's status is
// the condition's answer for the scenario.
#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "tests/core/team/scenario.h"

namespace vsss::testing {
namespace {

using bt::Status;

struct Case {
  const char* what;
  std::function<void(Scenario&)> setup;  // robot 1 is the main; the ball must be placed
  Status expected;
};

Status run_condition(const std::string& leaf, const Case& c) {
  ScenarioOptions o;
  o.overrides = {R"(coach.formation=["main","main","main"])"};
  o.replace["trees/main.xml"] = one_leaf_tree("Main", "<" + leaf + "/>");
  Scenario s(o);
  s.ally(1, {0.0, 0.0});
  c.setup(s);
  s.tick();
  const RobotTrace& r = s.robot(1);
  EXPECT_EQ(r.role, Role::Main);
  const auto statuses = leaf_statuses(s.team(), r, leaf);
  EXPECT_EQ(statuses.size(), 1u) << leaf << ": " << c.what;
  return statuses.empty() ? Status::Running : statuses.front();
}

void check(const std::string& leaf, const std::vector<Case>& cases) {
  for (const Case& c : cases)
    EXPECT_EQ(run_condition(leaf, c), c.expected) << leaf << ": " << c.what;
}

using Setup = std::function<void(Scenario&)>;

Setup ball_at(Vec2 p, Vec2 v = {}) {
  return [=](Scenario& s) { s.ball(p, v); };
}
Setup robot_at(Vec2 p) {
  return [=](Scenario& s) { s.ally(1, p).ball({0.0, 0.0}); };
}
Setup opponent_at(Vec2 ball, Vec2 opponent) {
  return [=](Scenario& s) { s.ball(ball).opponent(0, opponent, std::numbers::pi); };
}

TEST(Conditions, BallFar) {
  check("BallFar", {{"ball in the attack half", ball_at({0.30, 0.0}), Status::Success},
                    {"ball 0.35 m from the goal", ball_at({-0.40, 0.0}), Status::Failure},
                    {"ball 0.56 m from the goal", ball_at({-0.19, 0.0}), Status::Success}});
}

TEST(Conditions, BallFast) {
  check("BallFast", {{"0.30 m/s", ball_at({0.0, 0.2}, {0.0, -0.30}), Status::Success},
                     {"0.20 m/s", ball_at({0.0, 0.2}, {0.2, 0.0}), Status::Failure},
                     {"still", ball_at({0.0, 0.2}), Status::Failure}});
}

TEST(Conditions, BallTowardOwnGoal) {
  check("BallTowardOwnGoal",
        {{"at the goal", ball_at({0.0, 0.0}, {-1.0, 0.1}), Status::Success},
         {"at the post plus margin", ball_at({0.0, 0.0}, {-0.75, 0.24}), Status::Success},
         {"wide of the post", ball_at({0.0, 0.0}, {-1.0, 0.4}), Status::Failure},
         {"away from the goal", ball_at({0.0, 0.0}, {1.0, 0.0}), Status::Failure},
         {"along the goal line", ball_at({0.0, 0.0}, {0.0, 1.0}), Status::Failure}});
}

TEST(Conditions, BallNearRobot) {
  check("BallNearRobot", {{"touching", ball_at({0.06, 0.0}), Status::Success},
                          {"0.20 m away", ball_at({0.0, 0.20}), Status::Failure}});
}

TEST(Conditions, OpponentNearBall) {
  check("OpponentNearBall", {{"0.10 m", opponent_at({0.3, 0.0}, {0.4, 0.0}), Status::Success},
                             {"0.30 m", opponent_at({0.3, 0.0}, {0.3, 0.3}), Status::Failure},
                             {"an ally near does not count",
                              [](Scenario& s) {
                                s.ball({0.3, 0.0}).ally(2, {0.35, 0.0}).opponent(0, {0.6, 0.5});
                              },
                              Status::Failure}});
}

TEST(Conditions, BallInAllyGoalArea) {
  check("BallInAllyGoalArea", {{"deep in it", ball_at({-0.70, 0.30}), Status::Success},
                               {"on its margin", ball_at({-0.59, 0.0}), Status::Success},
                               {"just out", ball_at({-0.55, 0.0}), Status::Failure},
                               {"beside it", ball_at({-0.70, 0.45}), Status::Failure},
                               {"the enemy's area", ball_at({0.70, 0.0}), Status::Failure}});
}

TEST(Conditions, BallInCornerQuadrant) {
  check("BallInCornerQuadrant",
        {{"attack top", ball_at({0.67, 0.55}), Status::Success},
         {"attack bottom", ball_at({0.67, -0.55}), Status::Success},
         {"defence top", ball_at({-0.67, 0.55}), Status::Success},
         {"near the end wall, centre", ball_at({0.67, 0.30}), Status::Failure},
         {"near the side wall, middle", ball_at({0.20, 0.60}), Status::Failure}});
}

TEST(Conditions, BallInDefence) {
  check("BallInDefence", {{"x = -0.35", ball_at({-0.35, 0.1}), Status::Success},
                          {"x = -0.25", ball_at({-0.25, 0.1}), Status::Failure}});
}

TEST(Conditions, RobotInGoal) {
  check("RobotInGoal", {{"on the line", robot_at({-0.70, 0.10}), Status::Success},
                        {"in the goal area's corner", robot_at({-0.61, 0.34}), Status::Success},
                        {"out in front", robot_at({-0.55, 0.0}), Status::Failure},
                        {"beside the goal area", robot_at({-0.70, 0.42}), Status::Failure}});
}

// Behind `ball` on the aim `aim` at `back` metres, `side` metres off the line, turned `turn`.
Setup behind(Vec2 ball, Vec2 aim, double back, double side, double turn) {
  return [=](Scenario& s) {
    s.ball(ball);
    s.ally(1, ball - aim * back + aim.perpendicular() * side, aim.angle_rad() + turn);
  };
}

TEST(Conditions, AlignedWithBallAndGoal) {
  const Vec2 ball{0.2, 0.1};
  const Vec2 aim = (Vec2{0.75, 0} - ball).normalized();
  check(
      "AlignedWithBallAndGoal",
      {{"behind, facing the goal", behind(ball, aim, 0.08, 0.0, 0.0), Status::Success},
       {"behind, back end first", behind(ball, aim, 0.08, 0.0, std::numbers::pi), Status::Success},
       {"slightly off", behind(ball, aim, 0.15, 0.03, 0.3), Status::Success},
       {"turned away", behind(ball, aim, 0.08, 0.0, 0.6), Status::Failure},
       {"beside the line", behind(ball, aim, 0.08, 0.06, 0.0), Status::Failure},
       {"too far back", behind(ball, aim, 0.25, 0.0, 0.0), Status::Failure},
       {"in front of the ball", behind(ball, aim, -0.08, 0.0, 0.0), Status::Failure},
       {"aimed at the own goal instead", behind(ball, -aim, 0.08, 0.0, 0.0), Status::Failure}});
}

TEST(Conditions, AlignedWithBallAndFarFromAllyGoal) {
  const Vec2 ball{-0.45, 0.2};
  const Vec2 aim = (ball - Vec2{-0.75, 0}).normalized();
  check("AlignedWithBallAndFarFromAllyGoal",
        {{"behind, facing away", behind(ball, aim, 0.08, 0.0, 0.0), Status::Success},
         {"back end first", behind(ball, aim, 0.08, 0.0, std::numbers::pi), Status::Success},
         {"turned away", behind(ball, aim, 0.08, 0.0, 0.7), Status::Failure},
         {"beside the line", behind(ball, aim, 0.08, 0.07, 0.0), Status::Failure},
         {"between the ball and the goal it protects", behind(ball, aim, -0.08, 0.0, 0.0),
          Status::Failure}});
}

// FREE_BALL, STOP, GAME_ON: true for window_s after the GAME_ON, and only after a free ball.
TEST(Conditions, FreeBallRestart) {
  ScenarioOptions o;
  o.overrides = {R"(coach.formation=["main","main","main"])"};
  o.replace["trees/main.xml"] = one_leaf_tree("Main", "<FreeBallRestart/>");
  for (const Foul set_piece : {Foul::FreeBall, Foul::Kickoff, Foul::PenaltyKick, Foul::GoalKick}) {
    for (const bool ours : {true, false}) {
      Scenario s(o);
      s.ally(1, {0.0, 0.0}).ball({0.375, 0.25});
      s.referee(set_piece, ours, Quadrant::Q1).run(20);
      s.referee(Foul::Stop).run(20);
      s.referee(Foul::GameOn).tick();
      const Status want = set_piece == Foul::FreeBall ? Status::Success : Status::Failure;
      EXPECT_EQ(s.robot(1).root_status, want) << to_string(set_piece) << " ours " << ours;
      s.run(58);  // 59/60 s after GAME_ON
      EXPECT_EQ(s.robot(1).root_status, want) << to_string(set_piece);
      s.run(3);  // past the 1 s window
      EXPECT_EQ(s.robot(1).root_status, Status::Failure) << to_string(set_piece);
    }
  }
  // Directly from FREE_BALL to GAME_ON (no STOP between) counts too.
  Scenario s(o);
  s.ally(1, {0.0, 0.0}).ball({0.375, 0.25});
  s.referee(Foul::FreeBall, true, Quadrant::Q4).run(5);
  s.referee(Foul::GameOn).tick();
  EXPECT_EQ(s.robot(1).root_status, Status::Success);
}

// The referee's timestamp may change with every packet of the same command; the restart window
// counts from when GAME_ON was first given, not from the latest packet.
TEST(Conditions, FreeBallRestartWindowIgnoresRepeatedPackets) {
  ScenarioOptions o;
  o.overrides = {R"(coach.formation=["main","main","main"])"};
  o.replace["trees/main.xml"] = one_leaf_tree("Main", "<FreeBallRestart/>");
  Scenario s(o);
  s.ally(1, {0.0, 0.0}).ball({0.375, 0.25});
  s.referee(Foul::FreeBall, true, Quadrant::Q1).run(5);
  s.referee(Foul::Stop).run(5);
  for (int i = 0; i < 90; ++i) s.referee(Foul::GameOn).tick();  // re-sent, fresh timestamp each
  EXPECT_EQ(s.robot(1).root_status, Status::Failure);
}

}  // namespace
}  // namespace vsss::testing

// The rules' default placements (docs/vsss-rules.md "Fouls" restart column) and place(): bodies
// always inside the walls, robots never overlapping each other or the ball.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "tests/sim/referee/referee_test_support.h"

namespace vsss::sim {
namespace {

using test::Match;
using Placement = std::vector<std::pair<int, Pose>>;

constexpr double kRobotDiscM = 0.075 / 2.0 * std::numbers::sqrt2;  // half the square's diagonal

std::map<int, Vec2> by_id(const Placement& p) {
  std::map<int, Vec2> out;
  for (const auto& [id, pose] : p) out[id] = pose.position_m;
  return out;
}

// Every robot of both teams inside the walls and clear of every other robot and of the ball.
void expect_legal_world(const PhysicsWorld& w) {
  const FieldGeometry& f = w.field();
  std::vector<Vec2> robots;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
    for (int id = 0; id < 3; ++id) {
      const Vec2 p = w.robot(team, id).pose.position_m;
      EXPECT_TRUE(f.contains(p, 0.075 / 2.0))
          << to_string(team) << id << " at " << p.x << "," << p.y;
      robots.push_back(p);
    }
  const Vec2 ball = w.ball().pose.position_m;
  EXPECT_TRUE(f.contains(ball, 0.0215));
  for (std::size_t i = 0; i < robots.size(); ++i) {
    EXPECT_GE(distance(robots[i], ball), kRobotDiscM + 0.0215) << "robot " << i;
    for (std::size_t j = i + 1; j < robots.size(); ++j)
      EXPECT_GE(distance(robots[i], robots[j]), 2 * kRobotDiscM) << i << " and " << j;
  }
}

// Places both teams' defaults and checks place() kept them exactly (no nudge needed: the
// defaults are legal as they are).
void place_defaults_and_expect_unchanged(Match& m) {
  const Placement y = m.referee.default_placement(TeamColor::Yellow, 3);
  const Placement b = m.referee.default_placement(TeamColor::Blue, 3);
  ASSERT_EQ(y.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  m.referee.place(m.world, y, b);
  // The physics keeps positions in single precision and headings in (-pi, pi].
  auto expect_at = [&](TeamColor team, int id, const Pose& want) {
    const Pose got = m.world.robot(team, id).pose;
    EXPECT_NEAR(got.position_m.x, want.position_m.x, 1e-6) << to_string(team) << id;
    EXPECT_NEAR(got.position_m.y, want.position_m.y, 1e-6) << to_string(team) << id;
    EXPECT_NEAR(std::cos(got.heading_rad - want.heading_rad), 1.0, 1e-9) << to_string(team) << id;
  };
  for (const auto& [id, pose] : y) expect_at(TeamColor::Yellow, id, pose);
  for (const auto& [id, pose] : b) expect_at(TeamColor::Blue, id, pose);
  EXPECT_NEAR(distance(m.world.ball().pose.position_m, m.referee.ball_placement()), 0.0, 1e-6);
  expect_legal_world(m.world);
}

TEST(DefaultPlacement, KickoffEachTeamInItsHalfOpponentsOutsideTheCentreCircle) {
  for (bool blue_on_left : {true, false}) {
    RefereeSettings s;
    s.blue_on_left = blue_on_left;
    Match m(s);  // first half: blue kicks off
    const double blue_side = blue_on_left ? -1.0 : 1.0;
    for (const auto& [id, p] : m.referee.default_placement(TeamColor::Blue, 3))
      EXPECT_GT(p.position_m.x * blue_side, 0.0) << id;
    for (const auto& [id, p] : m.referee.default_placement(TeamColor::Yellow, 3)) {
      EXPECT_LT(p.position_m.x * blue_side, 0.0) << id;
      EXPECT_GE(p.position_m.norm(), 0.20 + 0.0375);  // wholly outside the circle
    }
    // The kicker stands 0.10 behind the ball facing the other goal.
    const Pose kicker = m.referee.default_placement(TeamColor::Blue, 3)[0].second;
    EXPECT_NEAR(kicker.position_m.x, 0.10 * blue_side, 1e-12);
    EXPECT_NEAR(std::cos(kicker.heading_rad), -blue_side, 1e-12);
    EXPECT_EQ(m.referee.ball_placement(), (Vec2{0.0, 0.0}));
    place_defaults_and_expect_unchanged(m);
  }
}

Match in_game_with_ball(Vec2 ball) {
  Match m;
  EXPECT_EQ(m.to_game_on(), 90);
  m.park_robots();
  m.world.place_ball(ball);
  return m;
}

void tick_until_foul(Match& m) {
  for (int i = 0; i < 400 && m.tick().foul == Foul::GameOn; ++i) {
  }
  ASSERT_TRUE(m.referee.placement_due());
}

class FreeBallPlacement : public ::testing::TestWithParam<Vec2> {};

TEST_P(FreeBallPlacement, OneRobotPerTeam20cmEachSideOthersOutsideTheQuadrant) {
  Match m = in_game_with_ball(GetParam());
  tick_until_foul(m);
  ASSERT_EQ(m.referee.command().foul, Foul::FreeBall);
  const Quadrant q = m.referee.command().quadrant;
  const Vec2 mark = m.world.field().free_ball_mark(q);
  EXPECT_EQ(m.referee.ball_placement(), mark);
  EXPECT_EQ(FieldGeometry::quadrant_of(mark), q);
  const auto blue = by_id(m.referee.default_placement(TeamColor::Blue, 3));
  const auto yellow = by_id(m.referee.default_placement(TeamColor::Yellow, 3));
  // Each team's robot 0 on the side of its own goal (blue: x < 0), 0.20 from the ball along x.
  EXPECT_NEAR(blue.at(0).x, mark.x - 0.20, 1e-12);
  EXPECT_NEAR(yellow.at(0).x, mark.x + 0.20, 1e-12);
  EXPECT_NEAR(blue.at(0).y, mark.y, 1e-12);
  EXPECT_NEAR(yellow.at(0).y, mark.y, 1e-12);
  for (int id = 1; id < 3; ++id) {
    EXPECT_NE(FieldGeometry::quadrant_of(blue.at(id)), q) << id;
    EXPECT_NE(FieldGeometry::quadrant_of(yellow.at(id)), q) << id;
    // And out of it by more than half a robot: wholly outside.
    EXPECT_GE(std::abs(blue.at(id).y), 0.075 / 2.0);
    EXPECT_GE(std::abs(yellow.at(id).y), 0.075 / 2.0);
  }
  place_defaults_and_expect_unchanged(m);
}

INSTANTIATE_TEST_SUITE_P(AllQuadrants, FreeBallPlacement,
                         ::testing::Values(Vec2{0.3, 0.2}, Vec2{-0.3, 0.2}, Vec2{-0.3, -0.2},
                                           Vec2{0.3, -0.2}));

TEST(PenaltyPlacement, BallOnTheMarkKickerBehindKeeperOnTheLineOthersInTheOtherHalf) {
  Match m = in_game_with_ball({-0.66, 0.0});
  m.world.place_robot(TeamColor::Blue, 1, Pose{{-0.70, 0.15}, 0.0});
  m.world.place_robot(TeamColor::Blue, 2, Pose{{-0.68, -0.15}, 0.0});
  tick_until_foul(m);
  ASSERT_EQ(m.referee.command().foul, Foul::PenaltyKick);
  ASSERT_EQ(m.referee.command().team, TeamColor::Yellow);
  const Vec2 ball = m.referee.ball_placement();
  EXPECT_EQ(ball, (Vec2{-0.375, 0.0}));
  const Placement yellow = m.referee.default_placement(TeamColor::Yellow, 3);
  const Placement blue = m.referee.default_placement(TeamColor::Blue, 3);
  // Kicker (yellow 0) behind the ball, between it and the centre, facing blue's goal (-x).
  const Pose kicker = yellow[0].second;
  EXPECT_GT(kicker.position_m.x, ball.x);
  EXPECT_LT(kicker.position_m.x - ball.x, 0.12);
  EXPECT_NEAR(kicker.position_m.y, 0.0, 1e-12);
  EXPECT_NEAR(std::cos(kicker.heading_rad), -1.0, 1e-12);
  // Blue's goalkeeper (robot 2) touching its goal line, inside the goal mouth.
  const Pose keeper = blue[2].second;
  EXPECT_NEAR(keeper.position_m.x - 0.075 / 2.0, -0.75, 0.01);
  EXPECT_LT(std::abs(keeper.position_m.y), 0.20);
  // Everyone else in the other half (x > 0), wholly.
  for (const auto& [id, p] : yellow)
    if (id != 0) {
      EXPECT_GE(p.position_m.x, 0.075 / 2.0) << "yellow " << id;
    }
  for (const auto& [id, p] : blue)
    if (id != 2) {
      EXPECT_GE(p.position_m.x, 0.075 / 2.0) << "blue " << id;
    }
  place_defaults_and_expect_unchanged(m);
}

TEST(GoalKickPlacement, KeeperInItsAreaBallInFrontAttackersOutOfTheArea) {
  Match m = in_game_with_ball({0.68, -0.1});
  m.world.place_robot(TeamColor::Blue, 0, Pose{{0.70, 0.10}, 0.0});
  m.world.place_robot(TeamColor::Blue, 1, Pose{{0.63, -0.30}, 0.0});
  tick_until_foul(m);
  ASSERT_EQ(m.referee.command().foul, Foul::GoalKick);
  ASSERT_EQ(m.referee.command().team, TeamColor::Yellow);
  const Vec2 ball = m.referee.ball_placement();
  const auto yellow = by_id(m.referee.default_placement(TeamColor::Yellow, 3));
  const auto blue = by_id(m.referee.default_placement(TeamColor::Blue, 3));
  EXPECT_TRUE(m.referee.in_goal_area_of(TeamColor::Yellow, ball));
  EXPECT_TRUE(m.referee.in_goal_area_of(TeamColor::Yellow, yellow.at(2)));
  // The ball in front of the keeper: between it and the field, on its line of sight.
  EXPECT_LT(ball.x, yellow.at(2).x);
  EXPECT_NEAR(ball.y, yellow.at(2).y, 1e-12);
  for (int id = 0; id < 3; ++id) {
    EXPECT_FALSE(m.referee.in_goal_area_of(TeamColor::Yellow, blue.at(id))) << id;
    if (id != 2) {
      EXPECT_FALSE(m.referee.in_goal_area_of(TeamColor::Yellow, yellow.at(id))) << id;
    }
  }
  place_defaults_and_expect_unchanged(m);
  // And the restart is clean: one robot (the keeper) in its area with the ball is no foul.
  EXPECT_EQ(m.until_command_changes(200), 60);
  EXPECT_EQ(m.until_command_changes(200), 30);
  ASSERT_EQ(m.referee.command().foul, Foul::GameOn);
  for (int i = 0; i < 60; ++i) ASSERT_EQ(m.tick().foul, Foul::GameOn);
}

TEST(Place, PilesOfRobotsOnTheBallAndOutsideTheWallsEndLegal) {
  Match m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Placement yellow = {{0, Pose{{0.0, 0.0}, 0.3}},
                            {1, Pose{{0.01, 0.0}, 1.0}},
                            {2, Pose{{5.0, -3.0}, 0.0}}};  // far outside
  const Placement blue = {{0, Pose{{0.0, 0.01}, 0.0}},
                          {1, Pose{{-0.75, 0.65}, 0.7}},  // in the corner triangle
                          {2, Pose{{nan, 0.0}, 0.0}},     // ignored: stays where it was
                          {7, Pose{{0.2, 0.2}, 0.0}}};    // no such robot: ignored
  const Vec2 blue2_before = m.world.robot(TeamColor::Blue, 2).pose.position_m;
  m.referee.place(m.world, yellow, blue);
  expect_legal_world(m.world);
  EXPECT_EQ(m.world.robot(TeamColor::Blue, 2).pose.position_m, blue2_before);
  // Corner: pushed back along the hypotenuse's normal, still near the corner.
  EXPECT_LT(distance(m.world.robot(TeamColor::Blue, 1).pose.position_m, {-0.75, 0.65}), 0.20);
  // Deterministic: the same call on the same world gives the same bodies.
  Match again;
  again.referee.place(again.world, yellow, blue);
  EXPECT_EQ(again.world.state_hash(), m.world.state_hash());
  // And the physics accepts it: a few frames later everything is still inside.
  for (int i = 0; i < 30; ++i) m.tick();
  expect_legal_world(m.world);
}

TEST(Place, EveryRobotOnOnePointEveryWhereOnTheFieldEndsLegal) {
  // A sweep of pile-ups: all six robots asked onto the same spot, on a grid covering the field.
  for (double x = -0.74; x <= 0.741; x += 0.185)
    for (double y = -0.64; y <= 0.641; y += 0.16) {
      Match m;
      Placement all;
      for (int id = 0; id < 3; ++id) all.emplace_back(id, Pose{{x, y}, 0.4 * id});
      m.referee.place(m.world, all, all);
      SCOPED_TRACE(testing::Message() << "pile at " << x << "," << y);
      expect_legal_world(m.world);
    }
}

TEST(Place, UnlistedRobotOnTheBallSpotIsMovedOff) {
  Match m;
  m.world.place_robot(TeamColor::Yellow, 1, Pose{{0.0, 0.0}, 0.0});
  m.referee.place(m.world, {}, {});
  expect_legal_world(m.world);
  EXPECT_EQ(m.world.ball().pose.position_m, (Vec2{0.0, 0.0}));
}

}  // namespace
}  // namespace vsss::sim

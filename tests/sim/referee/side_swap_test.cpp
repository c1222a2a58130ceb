// The change of ends at half time (docs/vsss-rules.md "Match"): in the second half the referee's
// goals, goal areas, penalty marks and kick-off placements follow the swapped sides, and with
// swap_sides_at_half off they stay where the first half had them.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/referee/referee_test_support.h"

namespace vsss::sim {
namespace {

using test::Match;

constexpr double kHalfS = 3.0;  // the second half begins at frame 180

// A match of two 3 s halves, ticked to the frame of the half-time KICKOFF.
Match at_half_time(bool swap) {
  RefereeSettings s;
  s.half_duration_s = kHalfS;
  s.swap_sides_at_half = swap;
  Match m(s);
  m.park_robots();
  m.world.place_ball({0.1, 0.3});
  while (m.referee.half() == Half::First) m.tick();
  EXPECT_EQ(m.frame, 180);
  EXPECT_EQ(m.referee.command().foul, Foul::Kickoff);
  m.events();
  return m;
}

// Then on to the second half's GAME_ON, robots parked and the ball at rest at `ball`.
void second_half_game_on(Match& m, Vec2 ball) {
  ASSERT_EQ(m.to_game_on(), 90);
  ASSERT_EQ(m.referee.half(), Half::Second);
  m.park_robots();
  m.world.place_ball(ball);
}

// A shot into the goal at -x (blue's goal in the first half, blue on the left).
TeamColor scorer_of_a_shot_at_negative_x(Match& m) {
  m.world.place_ball({-0.3, 0.05}, {-2.0, -0.1});
  for (int i = 0; i < 120 && m.tick().foul == Foul::GameOn; ++i) {
  }
  const auto events = m.events();
  EXPECT_EQ(events.size(), 1u);
  if (events.empty()) return TeamColor::None;
  EXPECT_EQ(events[0].kind, "goal");
  return events[0].team;
}

TEST(SideSwap, TheGoalAtNegativeXIsYellowsInTheSecondHalf) {
  {
    Match m(RefereeSettings{});
    ASSERT_EQ(m.to_game_on(), 90);
    m.park_robots();
    EXPECT_EQ(scorer_of_a_shot_at_negative_x(m), TeamColor::Yellow);  // first half: blue's goal
  }
  {
    Match m = at_half_time(true);
    second_half_game_on(m, {0.1, 0.3});
    EXPECT_EQ(scorer_of_a_shot_at_negative_x(m), TeamColor::Blue);
    EXPECT_EQ(m.referee.score(), (Score{0, 1}));
    // Yellow conceded: yellow kicks off, still in the second half.
    EXPECT_EQ(m.referee.command().foul, Foul::Kickoff);
    EXPECT_EQ(m.referee.command().team, TeamColor::Yellow);
    EXPECT_EQ(m.referee.half(), Half::Second);
  }
  {
    Match m = at_half_time(false);
    second_half_game_on(m, {0.1, 0.3});
    EXPECT_EQ(scorer_of_a_shot_at_negative_x(m), TeamColor::Yellow);
  }
}

TEST(SideSwap, TheDefendedSideFollowsTheHalf) {
  Match m = at_half_time(true);
  EXPECT_EQ(m.referee.defended_side(TeamColor::Blue), 1.0);
  EXPECT_EQ(m.referee.defended_side(TeamColor::Yellow), -1.0);
  EXPECT_TRUE(m.referee.in_goal_area_of(TeamColor::Blue, {0.70, 0.0}));
  EXPECT_FALSE(m.referee.in_goal_area_of(TeamColor::Blue, {-0.70, 0.0}));
  Match fixed = at_half_time(false);
  EXPECT_EQ(fixed.referee.defended_side(TeamColor::Blue), -1.0);
  EXPECT_TRUE(fixed.referee.in_goal_area_of(TeamColor::Blue, {-0.70, 0.0}));
}

// Two blue robots in the goal area at +x with the ball in it: attackers in yellow's area in the
// first half (GOAL_KICK for yellow), defenders in their own in the swapped second half
// (PENALTY_KICK for yellow, the ball on the mark in front of blue's goal at +x).
TEST(SideSwap, AreaFoulsFollowTheSwappedSides) {
  auto stage = [](Match& m) {
    m.world.place_ball({0.66, 0.1});
    m.world.place_robot(TeamColor::Blue, 0, Pose{{0.70, 0.25}, 0.0});
    m.world.place_robot(TeamColor::Blue, 1, Pose{{0.64, -0.10}, 0.0});
    m.tick();
    const auto events = m.events();
    EXPECT_EQ(events.size(), 1u);
  };
  {
    Match m(RefereeSettings{});
    ASSERT_EQ(m.to_game_on(), 90);
    m.park_robots();
    stage(m);
    EXPECT_EQ(m.referee.command().foul, Foul::GoalKick);
    EXPECT_EQ(m.referee.command().team, TeamColor::Yellow);
  }
  {
    Match m = at_half_time(true);
    second_half_game_on(m, {0.1, 0.3});
    stage(m);
    EXPECT_EQ(m.referee.command().foul, Foul::PenaltyKick);
    EXPECT_EQ(m.referee.command().team, TeamColor::Yellow);
    EXPECT_EQ(m.referee.ball_placement(), (Vec2{0.375, 0.0}));
  }
  {
    Match m = at_half_time(false);
    second_half_game_on(m, {0.1, 0.3});
    stage(m);
    EXPECT_EQ(m.referee.command().foul, Foul::GoalKick);
  }
}

TEST(SideSwap, TheHalfTimeKickoffPlacesEachTeamInItsNewHalf) {
  for (const bool swap : {true, false}) {
    Match m = at_half_time(swap);
    ASSERT_TRUE(m.referee.placement_due());
    const double blue = swap ? 1.0 : -1.0;  // the sign of blue's half in the second half
    const auto b = m.referee.default_placement(TeamColor::Blue, 3);
    const auto y = m.referee.default_placement(TeamColor::Yellow, 3);
    for (const auto& [id, p] : b) EXPECT_GT(p.position_m.x * blue, 0.0) << swap << " blue " << id;
    for (const auto& [id, p] : y) EXPECT_LT(p.position_m.x * blue, 0.0) << swap << " yellow " << id;
    // Yellow kicks off the second half: its kicker 0.10 behind the ball, facing blue's goal.
    EXPECT_NEAR(y[0].second.position_m.x, -0.10 * blue, 1e-12);
    EXPECT_NEAR(std::cos(y[0].second.heading_rad), blue, 1e-12);
    m.referee.place(m.world, y, b);
    for (int id = 0; id < 3; ++id) {
      EXPECT_GT(m.world.robot(TeamColor::Blue, id).pose.position_m.x * blue, 0.0);
      EXPECT_LT(m.world.robot(TeamColor::Yellow, id).pose.position_m.x * blue, 0.0);
    }
  }
}

}  // namespace
}  // namespace vsss::sim

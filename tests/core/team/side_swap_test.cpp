// The change of ends at half time (docs/vsss-rules.md, core/referee/team_sides.h): a team set up
// to swap takes its side from the half of each referee command, sees the field turned round in
// the second halves, places itself for the half-time kick-off in its new half before it has
// ticked there, and defends the other goal.
#include <gtest/gtest.h>

#include <numbers>

#include "tests/core/team/scenario.h"
#include "tests/support/observations.h"

namespace vsss::testing {
namespace {

TEST(TeamSides, TheSideOfEachHalf) {
  const TeamSides swapping{false, true}, fixed{false, false};
  EXPECT_FALSE(swapping.defends_positive_x(Half::First));
  EXPECT_TRUE(swapping.defends_positive_x(Half::Second));
  EXPECT_FALSE(swapping.defends_positive_x(Half::OvertimeFirst));
  EXPECT_TRUE(swapping.defends_positive_x(Half::OvertimeSecond));
  // No half named, and the shoot-out: the side the team was set up with.
  EXPECT_FALSE(swapping.defends_positive_x(Half::None));
  EXPECT_FALSE(swapping.defends_positive_x(Half::PenaltyShootouts));
  EXPECT_TRUE((TeamSides{true, true}).defends_positive_x(Half::First));
  EXPECT_FALSE((TeamSides{true, true}).defends_positive_x(Half::Second));
  for (Half h : {Half::None, Half::First, Half::Second, Half::OvertimeFirst, Half::OvertimeSecond,
                 Half::PenaltyShootouts})
    EXPECT_FALSE(fixed.defends_positive_x(h)) << to_string(h);
}

// A frame in field coordinates: the ball at (0.30, 0.10), yellow's three robots in the -x half.
Frame field_frame(std::int64_t number) {
  Frame f;
  f.number = number;
  f.time_s = static_cast<double>(number) / 60.0;
  f.ball = {true, {0.30, 0.10}, true, {0.5, 0.0}};
  f.team(TeamColor::Yellow) = {test::seen_robot(0, {-0.20, 0.30}, 0.0),
                               test::seen_robot(1, {-0.65, -0.05}, 1.0),
                               test::seen_robot(2, {-0.35, -0.40}, 2.0)};
  f.team(TeamColor::Blue) = {test::seen_robot(0, {0.60, 0.0}, std::numbers::pi)};
  return f;
}

RefereeCommand command(Foul foul, Half half, TeamColor team = TeamColor::None) {
  RefereeCommand c;
  c.foul = foul;
  c.team = team;
  c.half = half;
  return c;
}

std::unique_ptr<Team> yellow_team(bool swap, const SteppingClock& clock) {
  auto config = std::make_shared<const TeamConfig>(load_config());
  TeamSetup setup{TeamColor::Yellow, false, 7, false};  // the aggregate of before the swap
  setup.swap_sides_at_half = swap;
  return std::make_unique<Team>(config, setup, clock);
}

TEST(SideSwap, TheWorldStateIsMirroredInTheSecondHalfsOnly) {
  const SteppingClock clock(1);
  auto team = yellow_team(true, clock);
  team->tick(field_frame(0), command(Foul::GameOn, Half::First));
  EXPECT_FALSE(team->world_model().defends_positive_x());
  EXPECT_NEAR(team->world_model().state().ball.position_m.x, 0.30, 1e-3);
  EXPECT_NEAR(team->world_model().state().ball.position_m.y, 0.10, 1e-3);

  // The half-time kick-off: from this tick on the team defends +x, and the same field position
  // is the other way round in its frame; the filters (field coordinates) carry on.
  team->tick(field_frame(1), command(Foul::Kickoff, Half::Second, TeamColor::Yellow));
  EXPECT_TRUE(team->world_model().defends_positive_x());
  const WorldState& w = team->world_model().state();
  EXPECT_NEAR(w.ball.position_m.x, -0.30, 1e-3);
  EXPECT_NEAR(w.ball.position_m.y, -0.10, 1e-3);
  EXPECT_LT(w.ball.velocity_mps.x, 0.0);
  ASSERT_EQ(w.allies.size(), 3u);
  EXPECT_NEAR(w.allies[1].pose.position_m.x, 0.65, 1e-3);
  EXPECT_NEAR(w.allies[1].pose.heading_rad, wrap_angle_rad(1.0 + std::numbers::pi), 1e-3);

  team->tick(field_frame(2), command(Foul::Kickoff, Half::OvertimeFirst, TeamColor::Blue));
  EXPECT_FALSE(team->world_model().defends_positive_x());
  team->tick(field_frame(3), command(Foul::Kickoff, Half::OvertimeSecond, TeamColor::Yellow));
  EXPECT_TRUE(team->world_model().defends_positive_x());

  // Without the swap the second half is played on the first half's side.
  auto fixed = yellow_team(false, clock);
  fixed->tick(field_frame(0), command(Foul::GameOn, Half::First));
  fixed->tick(field_frame(1), command(Foul::Kickoff, Half::Second, TeamColor::Yellow));
  EXPECT_FALSE(fixed->world_model().defends_positive_x());
  EXPECT_NEAR(fixed->world_model().state().ball.position_m.x, 0.30, 1e-3);
}

TEST(SideSwap, TheHalfTimeKickoffIsPlacedInTheNewHalfBeforeTheTeamTicksInIt) {
  const SteppingClock clock(1);
  for (const bool ours : {true, false}) {
    auto team = yellow_team(true, clock);
    team->tick(field_frame(0), command(Foul::GameOn, Half::First));
    const TeamColor kicker = ours ? TeamColor::Yellow : TeamColor::Blue;
    const auto first = team->placement(command(Foul::Kickoff, Half::First, kicker), field_frame(1));
    const auto second =
        team->placement(command(Foul::Kickoff, Half::Second, kicker), field_frame(1));
    ASSERT_EQ(first.size(), 3u);
    ASSERT_EQ(second.size(), 3u);
    for (const PlacedRobot& r : first) EXPECT_LT(r.pose.position_m.x, 0.0) << r.id;
    for (const PlacedRobot& r : second) EXPECT_GT(r.pose.position_m.x, 0.0) << r.id;
    // The goalkeeper at the goal it now defends: the spot nearest +x.
    double keeper_x = 0.0;
    for (const PlacedRobot& r : second) keeper_x = std::max(keeper_x, r.pose.position_m.x);
    EXPECT_GT(keeper_x, 0.6);

    auto fixed = yellow_team(false, clock);
    for (const PlacedRobot& r :
         fixed->placement(command(Foul::Kickoff, Half::Second, kicker), field_frame(1)))
      EXPECT_LT(r.pose.position_m.x, 0.0) << r.id;
  }
}

// Where the goalkeeper goes when the ball rolls at the goal at -x, all positions the same in the
// field whatever the half: in the first half that goal is the team's own, and the keeper meets
// the ball's crossing at (-0.70, -0.12); in a swapped second half it is the enemy's, and the
// keeper (the robot nearest +x) keeps the goal at +x.
Vec2 keeper_target(bool swap, Half half) {
  ScenarioOptions o;
  o.swap_sides_at_half = swap;
  Scenario s(o);
  s.half(half);
  // The scenario's coordinates are in the team frame of the half: turned round in field terms
  // when the team defends +x.
  const double k = s.side().mirrored ? -1.0 : 1.0;
  const Vec2 ball{0.30, 0.25}, crossing{-0.75, -0.12};
  s.ally(0, Vec2{-0.70, 0.0} * k, std::numbers::pi / 2).ally(1, Vec2{-0.20, 0.25} * k);
  s.ally(2, Vec2{0.45, -0.30} * k);
  s.opponent(0, Vec2{0.70, 0.0} * k, std::numbers::pi);
  s.ball(ball * k, (crossing - ball).normalized() * 1.2 * k);
  s.run(3);
  for (const RobotTrace& r : s.last().robots)
    if (r.role == Role::Goalkeeper) return r.target_m;  // field coordinates
  ADD_FAILURE() << "no goalkeeper";
  return {};
}

TEST(SideSwap, InTheSecondHalfTheTeamDefendsTheOtherGoal) {
  for (const auto& [swap, half] : {std::pair{true, Half::First}, std::pair{false, Half::Second}}) {
    const Vec2 t = keeper_target(swap, half);
    EXPECT_NEAR(t.x, -0.70, 1e-6) << to_string(half);
    EXPECT_NEAR(t.y, -0.12, 0.01) << to_string(half);
  }
  // The keeper of the goal at +x, by its goal (on its way back to it from 0.45 m out).
  EXPECT_GT(keeper_target(true, Half::Second).x, 0.5);
  EXPECT_GT(keeper_target(true, Half::OvertimeSecond).x, 0.5);
}

}  // namespace
}  // namespace vsss::testing

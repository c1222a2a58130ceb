// The fouls the league's referee calls (docs/vsss-rules.md "Fouls"), each staged with the physics
// world: it fires with the right team and quadrant, and a clean situation next to it does not.
#include <gtest/gtest.h>

#include "tests/sim/referee/referee_test_support.h"

namespace vsss::sim {
namespace {

using test::Match;

// A match in GAME_ON with every robot parked by the side walls and the ball placed at rest.
Match playing(Vec2 ball, RefereeSettings s = {}) {
  Match m(s);
  EXPECT_EQ(m.to_game_on(), 90);
  m.park_robots();
  m.world.place_ball(ball);
  return m;
}

// Ticks until a foul is called (the command leaves GAME_ON); returns the frames it took, or
// `max_frames` + 1 when none came.
int frames_to_foul(Match& m, int max_frames) {
  for (int i = 1; i <= max_frames; ++i)
    if (m.tick().foul != Foul::GameOn) return i;
  return max_frames + 1;
}

void expect_foul_event(Match& m, Foul foul, TeamColor team) {
  const auto events = m.events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "foul");
  EXPECT_EQ(events[0].detail, to_string(foul));
  EXPECT_EQ(events[0].team, team);
  EXPECT_EQ(events[0].frame, m.frame);
  EXPECT_FALSE(events[0].reason.empty());
}

// ---- FREE_BALL -------------------------------------------------------------------------------

struct QuadrantCase {
  Vec2 ball;
  Quadrant quadrant;
};
class FreeBall : public ::testing::TestWithParam<QuadrantCase> {};

TEST_P(FreeBall, StillBallForFiveSecondsIsAFreeBallInItsQuadrant) {
  const QuadrantCase c = GetParam();
  Match m = playing(c.ball);
  // The slow stretch starts on the first frame of play: 5 s later is 300 frames after that.
  EXPECT_EQ(frames_to_foul(m, 400), 301);
  EXPECT_EQ(m.referee.command(),
            (RefereeCommand{Foul::FreeBall, TeamColor::None, c.quadrant, m.time_s(), Half::First}));
  EXPECT_TRUE(m.referee.placement_due());
  expect_foul_event(m, Foul::FreeBall, TeamColor::None);
  EXPECT_EQ(m.referee.ball_placement(), m.world.field().free_ball_mark(c.quadrant));
  // Then STOP and GAME_ON as after any foul.
  EXPECT_EQ(m.until_command_changes(200), 60);
  EXPECT_EQ(m.referee.command().foul, Foul::Stop);
  EXPECT_EQ(m.until_command_changes(200), 30);
  EXPECT_EQ(m.referee.command().foul, Foul::GameOn);
}

INSTANTIATE_TEST_SUITE_P(AllQuadrants, FreeBall,
                         ::testing::Values(QuadrantCase{{0.3, 0.2}, Quadrant::Q1},
                                           QuadrantCase{{-0.3, 0.2}, Quadrant::Q2},
                                           QuadrantCase{{-0.3, -0.2}, Quadrant::Q3},
                                           QuadrantCase{{0.3, -0.2}, Quadrant::Q4}));

TEST(FreeBallClean, BallStillFor4Point9SecondsIsNoFoul) {
  Match m = playing({0.3, 0.2});
  EXPECT_EQ(frames_to_foul(m, 294), 295);  // 4.9 s
  EXPECT_TRUE(m.events().empty());
}

TEST(FreeBallClean, SlowBallAboveTheThresholdIsNoFoulAndTheClockRestartsWhenItSlows) {
  Match m = playing({-0.35, -0.3});
  // 0.12 m/s kept up for 6 s (the rolling loss takes a fraction of 0.02 m/s a frame, never
  // below 0.1).
  for (int i = 0; i < 360; ++i) {
    m.world.place_ball(m.world.ball().pose.position_m, {0.12, 0.0});
    ASSERT_EQ(m.tick().foul, Foul::GameOn) << "frame " << i;
    ASSERT_GT(m.world.ball().velocity_mps.norm(), 0.1);
  }
  EXPECT_TRUE(m.events().empty());
  // Left alone it falls below 0.1 m/s once its rolling resistance has taken 0.02 m/s (a quarter
  // of a second at FIRASim's 0.0756 m/s^2): the free ball comes 5 s after it first went slow, in
  // the quadrant where it stopped.
  const double slow_after_frames = 0.02 / m.world.settings().ball_rolling_decel_mps2 * 60.0;
  const int frames = frames_to_foul(m, 600);
  EXPECT_GE(frames, 300 + slow_after_frames - 2);
  EXPECT_LE(frames, 300 + slow_after_frames + 3);
  EXPECT_EQ(m.referee.command().foul, Foul::FreeBall);
  EXPECT_EQ(m.referee.command().quadrant, Quadrant::Q4);
}

// ---- PENALTY_KICK ----------------------------------------------------------------------------

TEST(PenaltyKick, TwoBlueDefendersInTheirAreaWithTheBallGiveYellowAPenalty) {
  Match m = playing({-0.66, 0.0});
  m.world.place_robot(TeamColor::Blue, 1, Pose{{-0.70, 0.15}, 0.0});
  m.world.place_robot(TeamColor::Blue, 2, Pose{{-0.68, -0.15}, 0.0});
  EXPECT_EQ(frames_to_foul(m, 10), 1);
  EXPECT_EQ(m.referee.command(), (RefereeCommand{Foul::PenaltyKick, TeamColor::Yellow,
                                                 Quadrant::None, m.time_s(), Half::First}));
  expect_foul_event(m, Foul::PenaltyKick, TeamColor::Yellow);
  EXPECT_EQ(m.referee.ball_placement(), (Vec2{-0.375, 0.0}));
}

TEST(PenaltyKick, TwoYellowDefendersInTheirAreaGiveBluePenaltyAndSidesFollowTheSetting) {
  {
    Match m = playing({0.66, 0.1});
    m.world.place_robot(TeamColor::Yellow, 0, Pose{{0.70, 0.25}, 0.0});
    m.world.place_robot(TeamColor::Yellow, 1, Pose{{0.64, -0.10}, 0.0});
    EXPECT_EQ(frames_to_foul(m, 10), 1);
    EXPECT_EQ(m.referee.command().foul, Foul::PenaltyKick);
    EXPECT_EQ(m.referee.command().team, TeamColor::Blue);
    EXPECT_EQ(m.referee.ball_placement(), (Vec2{0.375, 0.0}));
  }
  {
    // Blue on the right: the same staging with blue robots is blue's own area.
    RefereeSettings s;
    s.blue_on_left = false;
    Match m = playing({0.66, 0.1}, s);
    m.world.place_robot(TeamColor::Blue, 0, Pose{{0.70, 0.25}, 0.0});
    m.world.place_robot(TeamColor::Blue, 1, Pose{{0.64, -0.10}, 0.0});
    EXPECT_EQ(frames_to_foul(m, 10), 1);
    EXPECT_EQ(m.referee.command().foul, Foul::PenaltyKick);
    EXPECT_EQ(m.referee.command().team, TeamColor::Yellow);
  }
}

TEST(PenaltyKick, GoalkeeperHoldingTheBallMoreThanThreeSecondsGivesAPenalty) {
  Match m = playing({-0.66, 0.0});
  m.world.place_robot(TeamColor::Blue, 2, Pose{{-0.71, 0.0}, 0.0});
  // One defender with the ball is fine for 3 s: the hold clock starts on the first frame of play,
  // so 3 s later is that frame + 180, still fine ...
  EXPECT_EQ(frames_to_foul(m, 181), 182);
  EXPECT_TRUE(m.events().empty());
  // ... and a penalty the frame after: more than 3 s (3.017 s).
  EXPECT_EQ(frames_to_foul(m, 10), 1);
  EXPECT_EQ(m.referee.command().foul, Foul::PenaltyKick);
  EXPECT_EQ(m.referee.command().team, TeamColor::Yellow);
  expect_foul_event(m, Foul::PenaltyKick, TeamColor::Yellow);
}

TEST(PenaltyKick, HoldClockRestartsWhenTheBallLeavesTheArea) {
  RefereeSettings s;
  s.stuck_time_s = 10.0;  // the ball rests 5.6 s here: keep the free ball out of this test
  Match m = playing({-0.66, 0.0}, s);
  m.world.place_robot(TeamColor::Blue, 2, Pose{{-0.71, 0.0}, 0.0});
  EXPECT_EQ(frames_to_foul(m, 150), 151);
  m.world.place_ball({-0.40, 0.0});  // cleared ...
  EXPECT_EQ(frames_to_foul(m, 5), 6);
  m.world.place_ball({-0.66, 0.0});  // ... and back: a new 3 s
  EXPECT_EQ(frames_to_foul(m, 181), 182);
  EXPECT_EQ(frames_to_foul(m, 10), 1);
  EXPECT_EQ(m.referee.command().foul, Foul::PenaltyKick);
}

TEST(PenaltyKick, NotCalledBeforeGameOnThenCalledOnItsFirstFrame) {
  Match m;
  m.park_robots();
  m.world.place_ball({-0.66, 0.0});
  m.world.place_robot(TeamColor::Blue, 1, Pose{{-0.70, 0.15}, 0.0});
  m.world.place_robot(TeamColor::Blue, 2, Pose{{-0.68, -0.15}, 0.0});
  // KICKOFF then STOP: no fouls while the command is not GAME_ON.
  EXPECT_EQ(m.to_game_on(), 90);
  EXPECT_TRUE(m.events().empty());
  EXPECT_EQ(frames_to_foul(m, 10), 1);
  EXPECT_EQ(m.referee.command().foul, Foul::PenaltyKick);
}

// ---- GOAL_KICK -------------------------------------------------------------------------------

TEST(GoalKick, TwoYellowAttackersInBluesAreaWithTheBallGiveBlueAGoalKick) {
  Match m = playing({-0.66, 0.0});
  m.world.place_robot(TeamColor::Yellow, 0, Pose{{-0.70, 0.15}, 0.0});
  m.world.place_robot(TeamColor::Yellow, 1, Pose{{-0.66, -0.20}, 0.0});
  EXPECT_EQ(frames_to_foul(m, 10), 1);
  EXPECT_EQ(m.referee.command(), (RefereeCommand{Foul::GoalKick, TeamColor::Blue, Quadrant::None,
                                                 m.time_s(), Half::First}));
  expect_foul_event(m, Foul::GoalKick, TeamColor::Blue);
  const Vec2 ball = m.referee.ball_placement();
  EXPECT_TRUE(m.referee.in_goal_area_of(TeamColor::Blue, ball));
}

TEST(GoalKick, TwoBlueAttackersInYellowsAreaGiveYellowAGoalKick) {
  Match m = playing({0.68, -0.1});
  m.world.place_robot(TeamColor::Blue, 0, Pose{{0.70, 0.10}, 0.0});
  m.world.place_robot(TeamColor::Blue, 1, Pose{{0.63, -0.30}, 0.0});
  EXPECT_EQ(frames_to_foul(m, 10), 1);
  EXPECT_EQ(m.referee.command().foul, Foul::GoalKick);
  EXPECT_EQ(m.referee.command().team, TeamColor::Yellow);
  EXPECT_GT(m.referee.ball_placement().x, 0.6);
}

TEST(GoalKick, OneAttackerInTheAreaWithTheBallIsFine) {
  Match m = playing({-0.66, 0.0});
  m.world.place_robot(TeamColor::Yellow, 0, Pose{{-0.70, 0.15}, 0.0});
  // No defender there either, so no hold clock: nothing for 4 s.
  EXPECT_EQ(frames_to_foul(m, 240), 241);
  EXPECT_TRUE(m.events().empty());
}

TEST(GoalKick, TwoAttackersInTheAreaWithoutTheBallAreFine) {
  Match m = playing({-0.40, 0.0});
  m.world.place_robot(TeamColor::Yellow, 0, Pose{{-0.70, 0.15}, 0.0});
  m.world.place_robot(TeamColor::Yellow, 1, Pose{{-0.66, -0.20}, 0.0});
  EXPECT_EQ(frames_to_foul(m, 120), 121);
}

TEST(GoalKick, RobotsJustOutsideTheAreaDoNotCount) {
  // Area: x <= -0.60, |y| <= 0.35; a robot counts by its centre.
  Match m = playing({-0.66, 0.0});
  m.world.place_robot(TeamColor::Yellow, 0, Pose{{-0.58, 0.10}, 0.0});
  m.world.place_robot(TeamColor::Yellow, 1, Pose{{-0.70, -0.37}, 0.0});
  m.world.place_robot(TeamColor::Blue, 1, Pose{{-0.70, 0.37}, 0.0});
  m.world.place_robot(TeamColor::Blue, 2, Pose{{-0.58, -0.10}, 0.0});
  EXPECT_EQ(frames_to_foul(m, 120), 121);
}

}  // namespace
}  // namespace vsss::sim

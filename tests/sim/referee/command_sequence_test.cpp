// The referee's command sequence: kick-off, STOP, GAME_ON with the configured timings; goals and
// the score; halves and the end of the match (docs/vsss-rules.md "Match", docs/protocols.md
// VSSReferee).
#include <gtest/gtest.h>

#include "tests/sim/referee/referee_test_support.h"

namespace vsss::sim {
namespace {

using test::Match;

TEST(RefereeSequence, StartsWithBluesFirstHalfKickoffThenStopThenGameOn) {
  Match m;
  EXPECT_EQ(m.referee.command(),
            (RefereeCommand{Foul::Kickoff, TeamColor::Blue, Quadrant::None, 0.0, Half::First}));
  EXPECT_TRUE(m.referee.placement_due());
  // placement_s = 1.0: the kick-off stays in force 60 frames, then STOP for 30 (stop_s = 0.5).
  EXPECT_EQ(m.until_command_changes(200), 60);
  EXPECT_FALSE(m.referee.placement_due());
  EXPECT_EQ(m.referee.command(),
            (RefereeCommand{Foul::Stop, TeamColor::None, Quadrant::None, m.time_s(), Half::First}));
  EXPECT_NEAR(m.referee.command().timestamp_s, 1.0, 1e-9);
  EXPECT_EQ(m.until_command_changes(200), 30);
  EXPECT_EQ(m.referee.command().foul, Foul::GameOn);
  EXPECT_NEAR(m.referee.command().timestamp_s, 1.5, 1e-9);
  EXPECT_TRUE(m.events().empty());
}

TEST(RefereeSequence, ConfiguredTimingsAreHonoured) {
  RefereeSettings s;
  s.placement_s = 2.0;
  s.stop_s = 0.25;
  Match m(s);
  EXPECT_EQ(m.until_command_changes(400), 120);
  EXPECT_EQ(m.referee.command().foul, Foul::Stop);
  EXPECT_EQ(m.until_command_changes(400), 15);
  EXPECT_EQ(m.referee.command().foul, Foul::GameOn);
}

struct GoalCase {
  bool blue_on_left;
  Vec2 from, velocity;
  TeamColor scorer;
};

class RefereeGoal : public ::testing::TestWithParam<GoalCase> {};

TEST_P(RefereeGoal, ShotScoresForTheRightTeamThenConcedingTeamKicksOff) {
  const GoalCase c = GetParam();
  RefereeSettings s;
  s.blue_on_left = c.blue_on_left;
  Match m(s);
  ASSERT_EQ(m.to_game_on(), 90);
  m.park_robots();
  m.world.place_ball(c.from, c.velocity);
  int frames = 0;
  while (m.tick().foul == Foul::GameOn && frames < 120) ++frames;
  // 0.45 m at about 2 m/s: the goal is seen on the frame the ball is in, about 0.23 s later.
  EXPECT_NEAR(frames / 60.0, 0.23, 0.05);
  EXPECT_NE(m.world.ball_in_goal(), 0);

  const TeamColor conceding = opponent_of(c.scorer);
  EXPECT_EQ(m.referee.score(), (c.scorer == TeamColor::Yellow ? Score{1, 0} : Score{0, 1}));
  const auto events = m.events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "goal");
  EXPECT_EQ(events[0].team, c.scorer);
  EXPECT_EQ(events[0].frame, m.frame);
  EXPECT_EQ(events[0].detail, c.scorer == TeamColor::Yellow ? "1-0" : "0-1");

  EXPECT_EQ(m.referee.command(),
            (RefereeCommand{Foul::Kickoff, conceding, Quadrant::None, m.time_s(), Half::First}));
  EXPECT_TRUE(m.referee.placement_due());
  EXPECT_EQ(m.referee.ball_placement(), (Vec2{0.0, 0.0}));
  m.referee.place(m.world, m.referee.default_placement(TeamColor::Yellow, 3),
                  m.referee.default_placement(TeamColor::Blue, 3));
  EXPECT_EQ(m.world.ball().pose.position_m, (Vec2{0.0, 0.0}));

  EXPECT_EQ(m.until_command_changes(200), 60);
  EXPECT_EQ(m.referee.command().foul, Foul::Stop);
  EXPECT_EQ(m.until_command_changes(200), 30);
  EXPECT_EQ(m.referee.command().foul, Foul::GameOn);
  EXPECT_TRUE(m.events().empty());
  EXPECT_EQ(m.referee.score(), (c.scorer == TeamColor::Yellow ? Score{1, 0} : Score{0, 1}));
}

INSTANTIATE_TEST_SUITE_P(
    BothGoalsBothSides, RefereeGoal,
    ::testing::Values(GoalCase{true, {0.3, 0.05}, {2.0, -0.1}, TeamColor::Blue},  // yellow's goal
                      GoalCase{true, {-0.3, 0.05}, {-2.0, -0.1}, TeamColor::Yellow},  // blue's goal
                      GoalCase{false, {0.3, 0.05}, {2.0, -0.1}, TeamColor::Yellow},
                      GoalCase{false, {-0.3, 0.05}, {-2.0, -0.1}, TeamColor::Blue}));

TEST(RefereeSequence, ABallInTheGoalDuringStopIsNoGoal) {
  Match m;
  m.park_robots();
  // Play has not resumed (KICKOFF in force): the rules' restart, not a goal.
  m.world.place_ball({0.3, 0.05}, {2.0, -0.1});
  for (int i = 0; i < 40; ++i) m.tick();
  EXPECT_EQ(m.referee.score(), (Score{0, 0}));
  EXPECT_TRUE(m.events().empty());
}

TEST(RefereeSequence, ShortHalvesGiveHalfEventsSecondHalfKickoffAndTheEnd) {
  RefereeSettings s;
  s.half_duration_s = 3.0;
  Match m(s);
  m.park_robots();
  m.world.place_ball({0.1, 0.3});
  // The first half ends at t = 3.0 s, frame 180.
  while (m.frame < 179) {
    m.tick();
    ASSERT_EQ(m.referee.half(), Half::First);
  }
  EXPECT_TRUE(m.events().empty());
  m.tick();
  const auto half_events = m.events();
  ASSERT_EQ(half_events.size(), 1u);
  EXPECT_EQ(half_events[0].kind, "half");
  EXPECT_EQ(half_events[0].detail, "FIRST_HALF");
  EXPECT_EQ(half_events[0].frame, 180);
  // Rules: yellow kicks off the second half.
  EXPECT_EQ(m.referee.command(), (RefereeCommand{Foul::Kickoff, TeamColor::Yellow, Quadrant::None,
                                                 m.time_s(), Half::Second}));
  EXPECT_TRUE(m.referee.placement_due());
  EXPECT_FALSE(m.referee.finished());
  EXPECT_EQ(m.until_command_changes(200), 60);
  EXPECT_EQ(m.referee.command().foul, Foul::Stop);
  EXPECT_EQ(m.referee.half(), Half::Second);

  while (m.frame < 359) m.tick();
  EXPECT_FALSE(m.referee.finished());
  m.tick();
  EXPECT_TRUE(m.referee.finished());
  const auto end_events = m.events();
  ASSERT_EQ(end_events.size(), 2u);
  EXPECT_EQ(end_events[0].kind, "half");
  EXPECT_EQ(end_events[0].detail, "SECOND_HALF");
  EXPECT_EQ(end_events[1].kind, "end");
  EXPECT_EQ(end_events[1].detail, "0-0");
  EXPECT_EQ(end_events[1].frame, 360);
  EXPECT_EQ(m.referee.command().foul, Foul::Halt);
  // Nothing more happens after the end.
  m.tick();
  EXPECT_TRUE(m.events().empty());
  EXPECT_EQ(m.referee.command().foul, Foul::Halt);
}

TEST(RefereeSequence, SameInputsSameCommandsAndEvents) {
  auto run = [] {
    RefereeSettings s;
    s.half_duration_s = 8.0;
    Match m(s);
    std::vector<RefereeCommand> commands;
    m.world.place_ball({0.2, 0.1}, {0.0, 0.0});
    while (!m.referee.finished()) commands.push_back(m.tick());
    return commands;
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 960u);
}

}  // namespace
}  // namespace vsss::sim

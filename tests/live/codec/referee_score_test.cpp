#include "live/referee_score.h"

#include <gtest/gtest.h>

namespace vsss::live {
namespace {

RefereeCommand command(Foul f, TeamColor team, Half half) {
  RefereeCommand c;
  c.foul = f;
  c.team = team;
  c.half = half;
  return c;
}

TEST(live_referee_score, AKickoffAfterTheHalfsFirstIsAGoalForTheOtherTeam) {
  RefereeScore s;
  EXPECT_FALSE(s.update(command(Foul::Kickoff, TeamColor::Blue, Half::First)));  // the start
  EXPECT_FALSE(s.update(command(Foul::GameOn, TeamColor::None, Half::First)));
  EXPECT_EQ(s.update(command(Foul::Kickoff, TeamColor::Blue, Half::First)), TeamColor::Yellow);
  EXPECT_FALSE(s.update(command(Foul::FreeBall, TeamColor::Blue, Half::First)));
  EXPECT_EQ(s.update(command(Foul::Kickoff, TeamColor::Yellow, Half::First)), TeamColor::Blue);
  EXPECT_FALSE(s.update(command(Foul::Kickoff, TeamColor::Yellow, Half::Second)));  // the half
  EXPECT_EQ(s.update(command(Foul::Kickoff, TeamColor::Yellow, Half::Second)), TeamColor::Blue);
  EXPECT_EQ(s.yellow(), 1);
  EXPECT_EQ(s.blue(), 2);
}

}  // namespace
}  // namespace vsss::live

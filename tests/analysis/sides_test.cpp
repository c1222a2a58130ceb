// The side of the half each frame is in: a staged match whose teams change ends at half time
// (the referee's SECOND_HALF from frame 300 on) attributes a shot at the goal at +x to yellow's
// goal in the first half and to blue's in the second, cuts the end thirds by who defended them,
// and says so in match_summary; the same log without the change keeps yellow at +x throughout.
#include <gtest/gtest.h>

#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

constexpr std::int64_t kHalfTimeFrame = 300;

void put_ball(Frame& f, Vec2 p, Vec2 v) {
  f.ball.seen = true;
  f.ball.position_m = p;
  f.ball.has_velocity = true;
  f.ball.velocity_mps = v;
}

// 600 frames. The ball rolls +x at 1.2 m/s from 0.3 m on y = 0 over frames 100-110 (first half)
// and 400-420 (second half); otherwise it is unseen. The half-time KICKOFF comes at frame 300,
// with the "half" event a sim log has.
void stage_two_halves(replay::MatchLogWriter& w) {
  RefereeCommand c;
  c.foul = vsss::Foul::GameOn;
  c.half = Half::First;
  w.add_referee(0, c);
  c.foul = vsss::Foul::Kickoff;
  c.team = TeamColor::Yellow;
  c.half = Half::Second;
  w.add_referee(kHalfTimeFrame, c);
  c.foul = vsss::Foul::GameOn;
  c.team = TeamColor::None;
  w.add_referee(kHalfTimeFrame + 90, c);
  w.add_event(
      {kHalfTimeFrame, kHalfTimeFrame / 60.0, "half", TeamColor::None, -1, "FIRST_HALF", ""});
  for (std::int64_t n = 0; n < 600; ++n) {
    Frame f = staged_frame(n);
    const double k = static_cast<double>(n);
    if (n >= 100 && n <= 110) put_ball(f, {0.3 + 0.02 * (k - 100), 0.0}, {1.2, 0.0});
    if (n >= 400 && n <= 420) put_ball(f, {0.3 + 0.02 * (k - 400), 0.0}, {1.2, 0.0});
    w.add_frame(f);
  }
}

MatchAnalysis analysed(bool swap) {
  StagedMatch m;
  for (replay::TeamInfo& t : m.meta.teams) t.swaps_sides_at_half = swap;
  return m.analyse_with(stage_two_halves);
}

TEST(AnalysisSides, ShotsInTheSecondHalfAreOnTheSwappedGoals) {
  const MatchAnalysis a = analysed(true);
  ASSERT_EQ(a.play.shots.size(), 2u);
  EXPECT_EQ(a.play.shots[0].first_frame, 100);
  EXPECT_EQ(a.play.shots[0].defender, TeamColor::Yellow);  // yellow defends +x in the first half
  EXPECT_EQ(a.play.shots[0].team, TeamColor::Blue);
  EXPECT_EQ(a.play.shots[1].first_frame, 400);
  EXPECT_EQ(a.play.shots[1].defender, TeamColor::Blue);  // and blue in the second
  EXPECT_EQ(a.play.shots[1].team, TeamColor::Yellow);

  const MatchAnalysis fixed = analysed(false);
  ASSERT_EQ(fixed.play.shots.size(), 2u);
  EXPECT_EQ(fixed.play.shots[1].defender, TeamColor::Yellow);
}

TEST(AnalysisSides, EndThirdsAreCutByWhoDefendedThem) {
  const MatchAnalysis a = analysed(true);
  const auto& t = a.play.thirds;
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].third, "x_negative");
  EXPECT_EQ(t[0].defended_by, TeamColor::Blue);
  EXPECT_EQ(t[1].third, "x_negative");
  EXPECT_EQ(t[1].defended_by, TeamColor::Yellow);
  EXPECT_EQ(t[2].third, "middle");
  EXPECT_EQ(t[2].defended_by, TeamColor::None);
  EXPECT_EQ(t[3].third, "x_positive");
  EXPECT_EQ(t[3].defended_by, TeamColor::Yellow);
  EXPECT_EQ(t[4].third, "x_positive");
  EXPECT_EQ(t[4].defended_by, TeamColor::Blue);
  // Ball at x > 0.25 m: frames 100-110 (x from 0.3) and 400-420.
  EXPECT_EQ(t[3].frames, 11);
  EXPECT_EQ(t[4].frames, 21);
  EXPECT_NEAR(t[3].fraction + t[4].fraction, 1.0, 1e-12);

  const MatchAnalysis fixed = analysed(false);
  ASSERT_EQ(fixed.play.thirds.size(), 3u);
  EXPECT_EQ(fixed.play.thirds[2].frames, 32);
  EXPECT_EQ(fixed.play.thirds[2].defended_by, TeamColor::Yellow);
}

TEST(AnalysisSides, TheSummarySaysTheTeamsChangedEnds) {
  const Table swapped = summary_table(analysed(true));
  const auto row = find_row(swapped, {{"key", "yellow_defends"}});
  ASSERT_TRUE(row);
  EXPECT_EQ(cell_text(swapped.at(*row, "value")), "x_positive, swapped at half time");
  const Table fixed = summary_table(analysed(false));
  const auto blue = find_row(fixed, {{"key", "blue_defends"}});
  ASSERT_TRUE(blue);
  EXPECT_EQ(cell_text(fixed.at(*blue, "value")), "x_negative");
}

}  // namespace
}  // namespace vsss::analysis::test

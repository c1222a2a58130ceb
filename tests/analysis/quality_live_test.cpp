// The quality figures of a match as it is played (QualityFeed, what `vsss simulate` prints) are
// those of the analysis of the log it wrote, to the last bit: one code path. The match has vision
// noise and dropped detections, so that gaps and noisy speeds are part of what must agree, and
// a chaser without traces beside the strategy team.
#include <gtest/gtest.h>

#include <memory>

#include "analysis/analysis.h"
#include "core/clock/clock.h"
#include "replay/match_log_reader.h"
#include "sim/match_recording.h"
#include "tests/support/temp_dir.h"

namespace vsss::analysis {
namespace {

TEST(AnalysisQualityLive, FiguresOfTheMatchAsPlayedEqualThoseOfItsLog) {
  sim::MatchSettings s;
  s.seed = 4;
  s.duration_s = 60.0;
  s.yellow = TeamKind::strategy();
  s.blue = TeamKind::of(TeamKind::Id::Chaser);
  s.yellow_config = std::make_shared<const TeamConfig>(load_team_config("config", s.field));
  s.noise.position_sigma_m = 0.002;
  s.noise.angle_sigma_rad = 0.01;
  s.noise.drop_probability = 0.02;

  const vsss::test::TempDir dir;
  const std::string path = dir.file("live.vsslog");
  QualityAnalysisBuilder builder(AnalysisOptions{}, s.field, s.physics.frame_dt_s);
  QualityFeed<sim::MatchObserver> feed(builder);
  const SteadyClock clock;
  sim::record_match(s, sim::match_metadata(s), path, clock, &feed);
  const QualityAnalysis played = builder.finish();

  const MatchAnalysis analysed = analyse(replay::MatchLogReader::open(path));
  EXPECT_EQ(analysed.coverage.frame_period_s, s.physics.frame_dt_s);
  const std::vector<Table> live = tables(played), logged = tables(analysed.quality);
  ASSERT_EQ(live.size(), logged.size());
  for (std::size_t i = 0; i < live.size(); ++i)
    EXPECT_EQ(to_csv(live[i]), to_csv(logged[i])) << live[i].name;

  // Not a comparison of empty tables: the match was played and the robots moved.
  EXPECT_GT(played.game_on_s, 30.0);
  ASSERT_EQ(played.robots.size(), 6u);
  ASSERT_EQ(played.teams.size(), 2u);
  EXPECT_TRUE(played.teams[0].stuck_pct);   // yellow has traces
  EXPECT_FALSE(played.teams[1].stuck_pct);  // the chaser has none
  double reversals = 0.0, wall = 0.0;
  for (const RobotQuality& r : played.robots) reversals += r.reversals, wall += r.wall_s;
  EXPECT_GT(reversals, 0.0);
  EXPECT_GT(wall, 0.0);
}

}  // namespace
}  // namespace vsss::analysis

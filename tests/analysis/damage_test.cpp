// Damaged logs: missing frames and traces are skipped and counted, never bridged; a log with
// overwritten pages is analysed as far as it can be read, without a crash or an exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "replay/match_log_synthetic.h"
#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

// 100 frames; frame rows 40-44 and yellow's traces 60-69 left out.
void stage_gaps(replay::MatchLogWriter& w) {
  for (std::int64_t n = 0; n < 100; ++n) {
    if (n < 40 || n > 44) w.add_frame(staged_frame(n));
    if (n < 60 || n > 69) w.add_trace(TeamColor::Yellow, staged_trace(n));
  }
}

TEST(AnalysisDamage, GapsAreCountedAndNeverBridged) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_gaps);
  EXPECT_EQ(a.coverage.first_frame, 0);
  EXPECT_EQ(a.coverage.last_frame, 99);
  EXPECT_EQ(a.coverage.frames_read, 95);
  EXPECT_EQ(a.coverage.frames_missing, 5);
  ASSERT_FALSE(a.teams.empty());
  EXPECT_EQ(a.teams[0].color, TeamColor::Yellow);
  EXPECT_EQ(a.teams[0].traces_read, 90);
  EXPECT_EQ(a.teams[0].traces_missing, 10);
  EXPECT_EQ(a.teams[1].traces_read, 0);
  EXPECT_EQ(a.teams[1].traces_missing, 0);  // blue has no traces at all: nothing is missing

  // Robot 0 is main throughout, but the role timeline has a hole where the traces are missing.
  std::vector<RoleInterval> robot0;
  for (const auto& i : a.roles.intervals)
    if (i.robot_id == 0) robot0.push_back(i);
  ASSERT_EQ(robot0.size(), 2u);
  EXPECT_EQ(robot0[0].last_frame, 59);
  EXPECT_NEAR(robot0[0].end_s, 1.0, 1e-12);  // tick 59 plus one frame, not tick 70's time
  EXPECT_FALSE(robot0[0].complete);
  EXPECT_EQ(robot0[1].first_frame, 70);
  EXPECT_NEAR(a.roles.rates[0].traced_s, 100.0 / 60.0, 1e-12);

  // The robots' travel is not bridged over the missing frames either.
  EXPECT_EQ(a.play.distances[0].frames_seen, 95);
  EXPECT_EQ(a.play.distances[0].steps, 93);
  const Table s = summary_table(a);
  EXPECT_EQ(cell_text(s.at(*find_row(s, {{"key", "frames_missing"}}), "value")), "5");
}

TEST(AnalysisDamage, OverwrittenPagesNeverCrashTheAnalysis) {
  TempDir dir;
  const std::string original = dir.file("synthetic.vsslog");
  {
    replay::SyntheticMatch match({.seed = 3});
    replay::MatchLogWriter w(original, match.metadata());
    for (int n = 0; n < 1200; ++n) {
      w.add_frame(match.next_frame());
      for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) w.add_trace(c, match.trace(c));
    }
    w.close();
  }
  const auto clean = analyse(replay::MatchLogReader::open(original));
  EXPECT_EQ(clean.coverage.frames_read, 1200);
  // The synthetic trees do not load: nodes are counted without names, and no leaf is guessed.
  EXPECT_FALSE(clean.trees.trees_known);
  EXPECT_TRUE(clean.trees.leaves.empty());
  EXPECT_FALSE(clean.trees.nodes.empty());

  const auto size = std::filesystem::file_size(original);
  std::mt19937_64 rng(11);
  int analysed = 0, damaged = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::string path = dir.file("damaged.vsslog");
    std::filesystem::copy_file(original, path, std::filesystem::copy_options::overwrite_existing);
    {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      const auto at = static_cast<std::streamoff>(4096 + rng() % (size - 8192));
      f.seekp(at);
      for (int i = 0; i < 4096; ++i) f.put(static_cast<char>(rng()));
    }
    std::optional<replay::MatchLogReader> log;
    try {
      log.emplace(replay::MatchLogReader::open(path));
    } catch (const std::runtime_error&) {
      continue;  // too damaged to open: the reader says so, nothing to analyse
    }
    MatchAnalysis a;
    EXPECT_NO_THROW(a = analyse(*log)) << "trial " << trial;
    EXPECT_NO_THROW((void)tables(a));
    EXPECT_EQ(a.coverage.frames_read + a.coverage.frames_missing,
              a.coverage.last_frame >= 0 ? a.coverage.last_frame - a.coverage.first_frame + 1 : 0);
    ++analysed;
    if (!a.coverage.damage.empty()) ++damaged;
  }
  EXPECT_GT(analysed, 0);
  EXPECT_GT(damaged, 0);  // the trials did hit rows the analysis needed
}

}  // namespace
}  // namespace vsss::analysis::test

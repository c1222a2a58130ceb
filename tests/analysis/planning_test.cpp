// RRT statistics by purpose on a staged log: three calls of known results.
#include <gtest/gtest.h>

#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

RrtCall call_of(std::string purpose, bool solved, int iterations, std::vector<Vec2> path,
                std::int64_t duration_us) {
  RrtCall c;
  c.purpose = std::move(purpose);
  c.solved = solved;
  c.iterations = iterations;
  c.tree_vertices = iterations / 2;
  c.path_m = std::move(path);
  c.duration_ns = duration_us * 1000;
  return c;
}

TEST(AnalysisPlanning, CallsSolvedAndDistributionsByPurpose) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with([](replay::MatchLogWriter& w) {
    for (std::int64_t n = 0; n < 3; ++n) {
      w.add_frame(staged_frame(n));
      TickTrace t = staged_trace(n);
      if (n == 0) t.robots[0].rrt_calls = {call_of("Shoot", true, 10, {{0, 0}, {0.3, 0.4}}, 50)};
      if (n == 1)
        t.robots[1].rrt_calls = {call_of("Shoot", true, 20, {{0, 0}, {0.1, 0}, {0.1, 0.1}}, 70),
                                 call_of("Shoot", false, 400, {}, 900)};
      if (n == 2) t.robots[2].rrt_calls = {call_of("Catch", true, 4, {{0, 0}, {0, 1}}, 10)};
      w.add_trace(TeamColor::Yellow, t);
    }
  });
  ASSERT_EQ(a.planning.purposes.size(), 3u);  // Catch, Shoot, (all)
  const RrtPurposeStats& shoot = a.planning.purposes[1];
  EXPECT_EQ(shoot.purpose, "Shoot");
  EXPECT_EQ(shoot.calls, 3);
  EXPECT_EQ(shoot.solved, 2);
  EXPECT_DOUBLE_EQ(shoot.iterations.median, 20.0);
  EXPECT_DOUBLE_EQ(shoot.iterations.max, 400.0);
  EXPECT_DOUBLE_EQ(shoot.tree_vertices.max, 200.0);
  EXPECT_EQ(shoot.path_length_m.count, 2u);  // solved calls only
  EXPECT_NEAR(shoot.path_length_m.median, 0.2, 1e-12);
  EXPECT_NEAR(shoot.path_length_m.max, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(shoot.duration_us.median, 70.0);
  EXPECT_DOUBLE_EQ(shoot.duration_us.p99, 900.0);
  const RrtPurposeStats& all = a.planning.purposes[2];
  EXPECT_EQ(all.purpose, kAllPurposes);
  EXPECT_EQ(all.calls, 4);
  EXPECT_EQ(all.solved, 3);

  const Table t = table_named(tables(a.planning), "planning_rrt");
  const auto row = find_row(t, {{"purpose", "Shoot"}});
  ASSERT_TRUE(row);
  EXPECT_NEAR(*cell_number(t.at(*row, "solved_fraction")), 2.0 / 3.0, 1e-12);
  const auto catch_row = find_row(t, {{"purpose", "Catch"}});
  ASSERT_TRUE(catch_row);
  EXPECT_EQ(cell_text(t.at(*catch_row, "path_length_max_m")), "1");
}

}  // namespace
}  // namespace vsss::analysis::test

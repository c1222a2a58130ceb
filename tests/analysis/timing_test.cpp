// The timing budget on a staged log: ticks of known durations, hence known percentiles, and one
// tick over the 10 ms budget with a known breakdown.
#include <gtest/gtest.h>

#include <limits>

#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

constexpr std::int64_t kUs = 1000;  // nanoseconds

RrtCall call_of(std::int64_t duration_ns) {
  RrtCall c;
  c.purpose = "RRTToBallAimingEnemyGoal";
  c.duration_ns = duration_ns;
  return c;
}

// Ticks 0..99 last (n + 1) x 100 us, spent in robot 0's tree; tick 100 lasts 12.5 ms: world
// 0.5 ms, coach 1 ms, robot 0's tree 9 ms (two RRT calls of 3 and 4 ms) and control 0.2 ms,
// robot 1's tree 1 ms and control 0.1 ms, robot 2's tree 0.5 ms and control 0.1 ms: 0.1 ms left.
void stage_ticks(replay::MatchLogWriter& w) {
  for (std::int64_t n = 0; n <= 100; ++n) {
    w.add_frame(staged_frame(n));
    TickTrace t = staged_trace(n);
    if (n < 100) {
      t.total_ns = (n + 1) * 100 * kUs;
      t.robots[0].tree_ns = t.total_ns;
    } else {
      t.total_ns = 12500 * kUs;
      t.world_ns = 500 * kUs;
      t.coach_ns = 1000 * kUs;
      t.robots[0].tree_ns = 9000 * kUs;
      t.robots[0].control_ns = 200 * kUs;
      t.robots[0].rrt_calls = {call_of(3000 * kUs), call_of(4000 * kUs)};
      t.robots[1].tree_ns = 1000 * kUs;
      t.robots[1].control_ns = 100 * kUs;
      t.robots[2].tree_ns = 500 * kUs;
      t.robots[2].control_ns = 100 * kUs;
    }
    w.add_trace(TeamColor::Yellow, t);
  }
}

const PartTiming& part(const TimingAnalysis& t, const std::string& name) {
  for (const auto& p : t.parts)
    if (p.part == name) return p;
  throw std::out_of_range(name);
}

TEST(AnalysisTiming, NearestRankPercentilesOfTheWholeTick) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_ticks);
  // 101 ticks: 100, 200, ..., 10000 us and 12500 us.
  const TimingSummary& tick = part(a.timing, "tick").us;
  EXPECT_EQ(tick.count, 101u);
  EXPECT_DOUBLE_EQ(tick.median, 5100.0);  // rank ceil(0.5 x 101) = 51
  EXPECT_DOUBLE_EQ(tick.p90, 9100.0);     // rank 91
  EXPECT_DOUBLE_EQ(tick.p99, 10000.0);    // rank 100
  EXPECT_DOUBLE_EQ(tick.max, 12500.0);
  const TimingSummary& rrt = part(a.timing, "rrt_call").us;
  EXPECT_EQ(rrt.count, 2u);
  EXPECT_DOUBLE_EQ(rrt.median, 3000.0);
  EXPECT_DOUBLE_EQ(rrt.max, 4000.0);
  EXPECT_EQ(part(a.timing, "rrt_tick").us.count, 101u);
  EXPECT_DOUBLE_EQ(part(a.timing, "control").us.max, 400.0);
  EXPECT_DOUBLE_EQ(part(a.timing, "tree.robot1").us.max, 1000.0);

  const Table t = table_named(tables(a.timing), "timing_parts");
  const auto row = find_row(t, {{"team", "yellow"}, {"part", "tick"}});
  ASSERT_TRUE(row);
  EXPECT_EQ(cell_text(t.at(*row, "p90_us")), "9100");
  EXPECT_EQ(cell_text(t.at(*row, "samples")), "101");
}

TEST(AnalysisTiming, OnlyTheTickOverBudgetWithItsBreakdown) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_ticks);
  // Tick 99 lasts exactly 10 ms: at the budget is not over it.
  ASSERT_EQ(a.timing.over_budget.size(), 1u);
  const TickBreakdown& b = a.timing.over_budget[0];
  EXPECT_EQ(b.frame, 100);
  EXPECT_DOUBLE_EQ(b.total_us, 12500.0);
  EXPECT_DOUBLE_EQ(b.world_us, 500.0);
  EXPECT_DOUBLE_EQ(b.coach_us, 1000.0);
  ASSERT_EQ(b.robots.size(), 3u);
  EXPECT_DOUBLE_EQ(b.robots[0].tree_us, 9000.0);
  EXPECT_DOUBLE_EQ(b.robots[0].rrt_us, 7000.0);
  EXPECT_EQ(b.robots[0].rrt_calls, 2);
  EXPECT_NEAR(b.other_us, 100.0, 1e-9);

  const Table t = table_named(tables(a.timing), "timing_over_budget");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(cell_text(t.at(0, "trees_us")), "10500");
  EXPECT_EQ(cell_text(t.at(0, "control_us")), "400");
  EXPECT_EQ(cell_text(t.at(0, "rrt_calls")), "2");
  EXPECT_EQ(cell_text(t.at(0, "rrt_robot0_us")), "7000");

  AnalysisOptions o;
  o.budget_ms = 9.95;  // now tick 99 (10 ms) is over too
  StagedMatch m2;
  EXPECT_EQ(m2.analyse_with(stage_ticks, o).timing.over_budget.size(), 2u);
}

TEST(AnalysisTiming, TheWorstTicksWorstFirstAndEveryTotal) {
  StagedMatch m;
  AnalysisOptions o;
  o.worst_ticks = 3;
  const MatchAnalysis a = m.analyse_with(stage_ticks, o);
  ASSERT_EQ(a.timing.worst.size(), 3u);
  EXPECT_EQ(a.timing.worst[0].frame, 100);
  EXPECT_EQ(a.timing.worst[1].frame, 99);
  EXPECT_EQ(a.timing.worst[2].frame, 98);
  ASSERT_EQ(a.timing.ticks.size(), 1u);
  ASSERT_EQ(a.timing.ticks[0].total_us.size(), 101u);
  EXPECT_DOUBLE_EQ(a.timing.ticks[0].total_us[41], 4200.0);
  EXPECT_DOUBLE_EQ(a.timing.budget_us, 10000.0);
}

// Times read from a log may be absurd (a forged or damaged file): their sums saturate at the
// int64 limits instead of overflowing (UBSan found world_ns + coach_ns overflowing).
void stage_absurd_ticks(replay::MatchLogWriter& w) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  for (std::int64_t n = 0; n < 2; ++n) {
    w.add_frame(staged_frame(n));
    TickTrace t = staged_trace(n);
    t.total_ns = n == 0 ? kMax : std::numeric_limits<std::int64_t>::min();
    t.world_ns = t.coach_ns = kMax;
    for (RobotTrace& r : t.robots) {
      r.tree_ns = r.control_ns = kMax;
      r.rrt_calls = {call_of(kMax), call_of(kMax)};
    }
    w.add_trace(TeamColor::Yellow, t);
  }
}

TEST(AnalysisTiming, AbsurdTimesSaturateInsteadOfOverflowing) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_absurd_ticks);
  constexpr double kMaxUs = static_cast<double>(std::numeric_limits<std::int64_t>::max()) / 1000;
  ASSERT_EQ(a.timing.over_budget.size(), 1u);
  const TickBreakdown& b = a.timing.over_budget[0];
  EXPECT_DOUBLE_EQ(b.total_us, kMaxUs);
  EXPECT_DOUBLE_EQ(b.other_us, 0.0);  // the parts' sum stops at the total's own limit
  ASSERT_FALSE(b.robots.empty());
  EXPECT_DOUBLE_EQ(b.robots[0].rrt_us, kMaxUs);
  EXPECT_DOUBLE_EQ(part(a.timing, "control").us.max, kMaxUs);
  EXPECT_DOUBLE_EQ(part(a.timing, "rrt_tick").us.max, kMaxUs);
  ASSERT_EQ(a.timing.worst.size(), 2u);
  EXPECT_DOUBLE_EQ(a.timing.worst[1].other_us, -kMaxUs);  // INT64_MIN - INT64_MAX saturates
}

}  // namespace
}  // namespace vsss::analysis::test

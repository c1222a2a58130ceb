// The merged statistics (batch/tournament_results.h) on records made here: counts and intervals
// per configuration and colour, both colours pooled, the swept parameter's values, a pair that
// differs and one that does not, the worst matches, and a match not counted left out of all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch/plan_builder.h"
#include "batch/tournament_report.h"
#include "batch/tournament_results.h"
#include "batch/wilson_interval.h"

namespace vsss::batch {
namespace {

using ::testing::HasSubstr;

// 10 seeds x 2 values x 2 colours against chaser: c0 wins 7 of 10 as yellow (3-0, else 0-1) and
// draws every match as blue; c1 loses every match by 2.
struct Fixture {
  BatchPlan plan;
  std::vector<MatchRecord> records;
  Fixture() {
    PlanRequest r;
    r.first_seed = 1;
    r.last_seed = 10;
    r.sets = {"coach.switch_margin_s=0.2,0.4"};
    r.opponents = {"chaser"};
    r.swap_sides = true;
    plan = make_plan(r).plan;
    for (const PlannedMatch& m : plan.matches) {
      MatchRecord rec;
      rec.match = m;
      rec.status = MatchStatus::Done;
      rec.counted = true;
      if (m.configuration == "c1") {
        rec.goals_against = 2;
      } else if (m.colour == "yellow") {
        (m.seed <= 7 ? rec.goals_for : rec.goals_against) = m.seed <= 7 ? 3 : 1;
      }
      rec.fouls["PENALTY_KICK"][kAwardedToOpponent] = 2;
      rec.role_swaps_per_min = m.seed;
      records.push_back(rec);
    }
  }
  const ConfigurationResult& find(const TournamentResults& t, const std::string& c,
                                  const std::string& colour) const {
    for (const ConfigurationResult& r : t.configurations)
      if (r.configuration == c && r.colour == colour) return r;
    throw std::logic_error("no such configuration");
  }
};

TEST(TournamentResults, CountsAndIntervalsPerConfiguration) {
  const Fixture f;
  const TournamentResults t = tournament_results(f.plan, f.records);
  EXPECT_EQ(t.counted, 40);
  ASSERT_EQ(t.configurations.size(), 6u);  // 2 values x (yellow, blue, both)
  const ConfigurationResult& y = f.find(t, "c0", "yellow");
  EXPECT_EQ(y.matches, 10);
  EXPECT_EQ(y.wins, 7);
  EXPECT_EQ(y.losses, 3);
  EXPECT_NEAR(y.win.low, 0.3968, 1e-4);
  EXPECT_NEAR(y.win.high, 0.8922, 1e-4);
  EXPECT_DOUBLE_EQ(y.mean_goal_difference, (7 * 3 - 3) / 10.0);
  EXPECT_LT(y.goal_difference.low, 1.8);
  EXPECT_GT(y.goal_difference.high, 1.8);
  EXPECT_DOUBLE_EQ(y.goals_for, 2.1);
  EXPECT_DOUBLE_EQ(y.fouls.at("PENALTY_KICK").at(kAwardedToOpponent), 2.0);
  EXPECT_DOUBLE_EQ(*y.role_swaps_per_min, 5.5);
  const ConfigurationResult& both = f.find(t, "c0", kBothColours);
  EXPECT_EQ(both.matches, 20);
  EXPECT_EQ(both.draws, 10);
  const ConfigurationResult& bad = f.find(t, "c1", kBothColours);
  EXPECT_EQ(bad.losses, 20);
  EXPECT_DOUBLE_EQ(bad.goal_difference.low, -2.0);
  EXPECT_DOUBLE_EQ(bad.goal_difference.high, -2.0);
  // The same records, the same report: the resamples are seeded by name.
  const TournamentResults again = tournament_results(f.plan, f.records);
  EXPECT_EQ(again.configurations[0].goal_difference.low, t.configurations[0].goal_difference.low);
}

TEST(TournamentResults, PairwiseAndParameters) {
  const Fixture f;
  const TournamentResults t = tournament_results(f.plan, f.records);
  ASSERT_EQ(t.pairs.size(), 1u);  // c0 against c1, both colours pooled
  EXPECT_DOUBLE_EQ(t.pairs[0].difference, 0.9 - -2.0);
  EXPECT_LT(t.pairs[0].p, 0.001);
  EXPECT_TRUE(t.pairs[0].significant);
  ASSERT_EQ(t.parameters.size(), 1u);
  ASSERT_EQ(t.parameters[0].results.size(), 2u);  // 2 values x 1 opponent
  EXPECT_EQ(t.parameters[0].results[0].matches, 20);
  EXPECT_EQ(t.parameters[0].results[0].wins, 7);
  // The worst: c1's losses by 2, lowest id first.
  ASSERT_EQ(t.worst.size(), kWorstMatches);
  EXPECT_EQ(f.records[t.worst[0]].goal_difference(), -2);
}

TEST(TournamentResults, ANotCountedMatchIsListedAndLeftOut) {
  Fixture f;
  f.records[0].counted = false;
  f.records[0].status = MatchStatus::Damaged;
  f.records[0].problem = "0.vsslog holds 10 bytes";
  const TournamentResults t = tournament_results(f.plan, f.records);
  EXPECT_EQ(t.counted, 39);
  EXPECT_EQ(t.not_counted, std::vector<std::size_t>{0});
  EXPECT_EQ(f.find(t, "c0", "yellow").matches, 9);
  const auto tables = tournament_tables(f.plan, f.records, t, "/data/sweep");
  const auto named = [&](const std::string& name) {
    for (const analysis::Table& table : tables)
      if (table.name == name) return table;
    throw std::logic_error(name);
  };
  const std::string not_counted = analysis::to_csv(named("not_counted"));
  EXPECT_THAT(not_counted, HasSubstr("0,1,c0,yellow,chaser,damaged,0.vsslog holds 10 bytes"));
  const std::string worst = analysis::to_csv(named("worst_matches"));
  EXPECT_THAT(worst, HasSubstr("cd /data/sweep && vsss simulate --seed 1 --yellow vsss "
                               "--yellow-config configs/c1 --blue chaser --out replay-2.vsslog"));
  EXPECT_THAT(worst, HasSubstr("vsss replay step /data/sweep/matches/2.vsslog"));
  EXPECT_THAT(analysis::to_csv(named("pairwise")), HasSubstr(",yes\n"));
}

}  // namespace
}  // namespace vsss::batch

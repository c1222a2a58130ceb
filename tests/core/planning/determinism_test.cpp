// Contract 1 for planning: a call's result depends on its problem and seed only, never on the
// calls that ran before it, in this planner or in another.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "core/planning/planning.h"
#include "planning_test_geometry.h"

namespace vsss {
namespace {

using Algorithm = PlannerSettings::Algorithm;

void expect_identical(const RrtCall& a, const RrtCall& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.start_used_m, b.start_used_m);
  EXPECT_EQ(a.goal_used_m, b.goal_used_m);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.solved, b.solved);
  EXPECT_EQ(a.path_m, b.path_m);  // Vec2 == compares the doubles bit for bit (no NaN here)
  EXPECT_EQ(a.tree_vertices, b.tree_vertices);
  EXPECT_EQ(a.tree_edges, b.tree_edges);
  EXPECT_EQ(a.tree_vertex_m, b.tree_vertex_m);
  EXPECT_EQ(a.tree_edge, b.tree_edge);
}

class DeterminismByAlgorithm : public ::testing::TestWithParam<Algorithm> {
 protected:
  PlannerSettings settings() const {
    PlannerSettings s;
    s.algorithm = GetParam();
    s.max_iterations = 600;
    return s;
  }
  FieldGeometry field_;
};

INSTANTIATE_TEST_SUITE_P(Both, DeterminismByAlgorithm,
                         ::testing::Values(Algorithm::Rrt, Algorithm::RrtConnect),
                         [](const auto& info) {
                           return info.param == Algorithm::Rrt ? "Rrt" : "RrtConnect";
                         });

TEST_P(DeterminismByAlgorithm, SameSeedGivesTheSameCallAfterOtherCallsWithOtherSeeds) {
  RrtPlanner planner(field_, settings());
  const PlanningProblem detour = testing_planning::five_robot_detour();
  const PlanningProblem enclosed = testing_planning::enclosed_goal();
  const std::uint64_t seed = rrt_seed(2024, 1234, 1, 0);

  RrtCall first;
  planner.plan(detour, seed, true, first);
  ASSERT_TRUE(first.solved);
  ASSERT_GT(first.iterations, 0);

  // Interleave: other seeds, another problem that grows a big tree, the same problem again.
  for (int k = 0; k < 5; ++k) {
    RrtCall other;
    planner.plan(k % 2 == 0 ? enclosed : detour, rrt_seed(7, k, 2, k), k == 3, other);
  }
  RrtCall again;
  planner.plan(detour, seed, true, again);
  expect_identical(first, again);

  // A fresh planner that never ran anything else, and one that ran something else first.
  RrtPlanner fresh(field_, settings());
  RrtCall from_fresh;
  fresh.plan(detour, seed, true, from_fresh);
  expect_identical(first, from_fresh);
}

TEST_P(DeterminismByAlgorithm, AskingForTheTreeDoesNotChangeTheResult) {
  RrtPlanner planner(field_, settings());
  const PlanningProblem detour = testing_planning::five_robot_detour();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    RrtCall with_tree, without;
    planner.plan(detour, seed, true, with_tree);
    planner.plan(detour, seed, false, without);
    EXPECT_EQ(with_tree.path_m, without.path_m);
    EXPECT_EQ(with_tree.iterations, without.iterations);
    EXPECT_EQ(with_tree.tree_vertices, without.tree_vertices);
    EXPECT_EQ(with_tree.tree_edges, without.tree_edges);
    EXPECT_TRUE(without.tree_vertex_m.empty());
    EXPECT_TRUE(without.tree_edge.empty());
  }
}

TEST_P(DeterminismByAlgorithm, DifferentSeedsGrowDifferentTrees) {
  RrtPlanner planner(field_, settings());
  const PlanningProblem detour = testing_planning::five_robot_detour();
  std::set<std::vector<std::pair<double, double>>> trees;
  std::set<std::vector<std::pair<double, double>>> paths;
  for (int robot = 0; robot < 8; ++robot) {
    RrtCall call;
    planner.plan(detour, rrt_seed(99, 10, robot, 0), true, call);
    std::vector<std::pair<double, double>> tree, path;
    for (const Vec2 v : call.tree_vertex_m) tree.emplace_back(v.x, v.y);
    for (const Vec2 v : call.path_m) path.emplace_back(v.x, v.y);
    trees.insert(tree);
    paths.insert(path);
  }
  EXPECT_EQ(trees.size(), 8u);
  EXPECT_GT(paths.size(), 1u);
}

}  // namespace
}  // namespace vsss

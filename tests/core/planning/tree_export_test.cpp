// The exported tree (PlannerData): sizes agree with the counts, edges name real vertices, and
// every vertex and edge lies in free space.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/planning/planning.h"
#include "planning_test_geometry.h"

namespace vsss {
namespace {

using Algorithm = PlannerSettings::Algorithm;

struct Case {
  Algorithm algorithm;
  bool enclosed;  // unsolved at the cap instead of solved
};

class TreeExport : public ::testing::TestWithParam<Case> {};

INSTANTIATE_TEST_SUITE_P(
    All, TreeExport,
    ::testing::Values(Case{Algorithm::Rrt, false}, Case{Algorithm::Rrt, true},
                      Case{Algorithm::RrtConnect, false}, Case{Algorithm::RrtConnect, true}),
    [](const auto& info) {
      return std::string(info.param.algorithm == Algorithm::Rrt ? "Rrt" : "RrtConnect") +
             (info.param.enclosed ? "Unsolved" : "Solved");
    });

TEST_P(TreeExport, SizesAndEdgesAreConsistentAndFree) {
  const FieldGeometry field;
  PlannerSettings s;
  s.algorithm = GetParam().algorithm;
  s.max_iterations = 300;
  RrtPlanner planner(field, s);
  const PlanningProblem problem = GetParam().enclosed ? testing_planning::enclosed_goal()
                                                      : testing_planning::five_robot_detour();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    RrtCall call;
    planner.plan(problem, seed, true, call);
    EXPECT_EQ(call.solved, !GetParam().enclosed);
    const auto n = static_cast<std::int32_t>(call.tree_vertex_m.size());
    EXPECT_EQ(call.tree_vertices, n);
    EXPECT_EQ(call.tree_edges, static_cast<std::int32_t>(call.tree_edge.size()));
    // A tree has one edge fewer than vertices; RRT-Connect's two trees gain one edge where they
    // meet.
    if (s.algorithm == Algorithm::Rrt) {
      EXPECT_EQ(call.tree_edges, n - 1);
    } else {
      EXPECT_EQ(call.tree_edges, n - 2 + (call.solved ? 1 : 0));
    }
    std::vector<int> degree(static_cast<std::size_t>(n), 0);
    for (const RrtEdge& e : call.tree_edge) {
      ASSERT_GE(e.from, 0);
      ASSERT_LT(e.from, n);
      ASSERT_GE(e.to, 0);
      ASSERT_LT(e.to, n);
      EXPECT_NE(e.from, e.to);
      ++degree[static_cast<std::size_t>(e.from)];
      ++degree[static_cast<std::size_t>(e.to)];
      EXPECT_TRUE(testing_planning::segment_is_free(field, problem, call.tree_vertex_m[e.from],
                                                    call.tree_vertex_m[e.to]));
      EXPECT_LE(distance(call.tree_vertex_m[e.from], call.tree_vertex_m[e.to]), s.range_m + 1e-12);
    }
    for (std::int32_t i = 0; i < n; ++i) {
      EXPECT_TRUE(testing_planning::point_is_free(field, problem, call.tree_vertex_m[i]));
      // Only RRT-Connect's goal root may be alone: in the ring, its tree can hardly grow.
      if (degree[static_cast<std::size_t>(i)] == 0) {
        EXPECT_EQ(s.algorithm, Algorithm::RrtConnect);
        EXPECT_EQ(call.tree_vertex_m[i], call.goal_used_m) << "vertex " << i << " is isolated";
      }
    }
    // The start is a vertex, and so is the goal when RRT-Connect rooted its second tree there.
    EXPECT_NE(std::find(call.tree_vertex_m.begin(), call.tree_vertex_m.end(), call.start_used_m),
              call.tree_vertex_m.end());
    if (s.algorithm == Algorithm::RrtConnect) {
      EXPECT_NE(std::find(call.tree_vertex_m.begin(), call.tree_vertex_m.end(), call.goal_used_m),
                call.tree_vertex_m.end());
    }
  }
}

}  // namespace
}  // namespace vsss

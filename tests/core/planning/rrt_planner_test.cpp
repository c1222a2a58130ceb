// The planner's paths: direct when nothing is in the way, collision-free detours for both
// algorithms, the iteration cap on an unreachable goal, and its settings.
#include <gtest/gtest.h>

#include <utility>

#include "core/config_error.h"
#include "core/planning/planning.h"
#include "planning_test_geometry.h"

namespace vsss {
namespace {

using testing_planning::enclosed_goal;
using testing_planning::five_robot_detour;
using testing_planning::open_field;
using testing_planning::path_is_free;

using Algorithm = PlannerSettings::Algorithm;

PlannerSettings settings_for(Algorithm a) {
  PlannerSettings s;
  s.algorithm = a;
  return s;
}

class PlannerByAlgorithm : public ::testing::TestWithParam<Algorithm> {
 protected:
  FieldGeometry field_;
  RrtPlanner planner_{field_, settings_for(GetParam())};
};

INSTANTIATE_TEST_SUITE_P(Both, PlannerByAlgorithm,
                         ::testing::Values(Algorithm::Rrt, Algorithm::RrtConnect),
                         [](const auto& info) {
                           return info.param == Algorithm::Rrt ? "Rrt" : "RrtConnect";
                         });

TEST_P(PlannerByAlgorithm, MutuallyVisibleStartAndGoalGiveTheTwoPointPathWithoutSampling) {
  const PlanningProblem problem = open_field();
  RrtCall call;
  call.purpose = "kept";
  call.duration_ns = 77;
  planner_.plan(problem, 42, true, call);
  EXPECT_TRUE(call.solved);
  EXPECT_EQ(call.iterations, 0);
  EXPECT_EQ(call.max_iterations, 1500);
  EXPECT_EQ(call.seed, 42u);
  EXPECT_EQ(call.start_m, problem.start_m);
  EXPECT_EQ(call.goal_m, problem.goal_m);
  EXPECT_EQ(call.start_used_m, problem.start_m);
  EXPECT_EQ(call.goal_used_m, problem.goal_m);
  ASSERT_EQ(call.path_m.size(), 2u);
  EXPECT_EQ(call.path_m[0], problem.start_m);
  EXPECT_EQ(call.path_m[1], problem.goal_m);
  EXPECT_EQ(call.tree_vertices, 0);
  EXPECT_EQ(call.tree_edges, 0);
  EXPECT_TRUE(call.tree_vertex_m.empty());
  EXPECT_TRUE(call.tree_edge.empty());
  // Not the planner's to fill.
  EXPECT_EQ(call.purpose, "kept");
  EXPECT_EQ(call.duration_ns, 77);
}

TEST_P(PlannerByAlgorithm, DetourPathsAreCollisionFreeFromStartToGoal) {
  const PlanningProblem problem = five_robot_detour();
  // The straight line is blocked, so the planner must sample.
  EXPECT_FALSE(testing_planning::segment_is_free(field_, problem, problem.start_m, problem.goal_m));
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(seed);
    RrtCall call;
    planner_.plan(problem, seed, false, call);
    ASSERT_TRUE(call.solved);
    EXPECT_GT(call.iterations, 0);
    EXPECT_LE(call.iterations, call.max_iterations);
    EXPECT_EQ(call.start_used_m, problem.start_m);
    EXPECT_EQ(call.goal_used_m, problem.goal_m);
    ASSERT_GE(call.path_m.size(), 3u);  // a detour has a corner
    EXPECT_EQ(call.path_m.front(), call.start_used_m);
    EXPECT_EQ(call.path_m.back(), call.goal_used_m);
    EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
    EXPECT_GT(call.tree_vertices, 1);
  }
}

TEST_P(PlannerByAlgorithm, WithoutShortcutEveryPathEdgeIsATreeEdgeNoLongerThanTheRange) {
  PlannerSettings s = settings_for(GetParam());
  s.shortcut = false;
  RrtPlanner raw(field_, s);
  const PlanningProblem problem = five_robot_detour();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(seed);
    RrtCall unshortened, shortened;
    raw.plan(problem, seed, false, unshortened);
    planner_.plan(problem, seed, false, shortened);
    ASSERT_TRUE(unshortened.solved);
    EXPECT_TRUE(path_is_free(field_, problem, unshortened.path_m));
    for (std::size_t i = 0; i + 1 < unshortened.path_m.size(); ++i) {
      // The last edge of an RRT path may be the step from within the tolerance to the goal.
      EXPECT_LE(distance(unshortened.path_m[i], unshortened.path_m[i + 1]), s.range_m + 1e-12);
    }
    // Same tree, so the shortcut only removes vertices of the same path.
    EXPECT_EQ(unshortened.iterations, shortened.iterations);
    EXPECT_LE(shortened.path_m.size(), unshortened.path_m.size());
    EXPECT_EQ(shortened.path_m.front(), unshortened.path_m.front());
    EXPECT_EQ(shortened.path_m.back(), unshortened.path_m.back());
  }
}

TEST_P(PlannerByAlgorithm, UnreachableGoalStopsAtTheCapAndStillReturnsAPathTowardIt) {
  PlannerSettings s = settings_for(GetParam());
  s.max_iterations = 400;
  RrtPlanner capped(field_, s);
  const PlanningProblem problem = enclosed_goal();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    RrtCall call;
    capped.plan(problem, seed, true, call);
    EXPECT_FALSE(call.solved);
    EXPECT_EQ(call.goal_used_m, problem.goal_m);  // free, only enclosed
    EXPECT_EQ(call.max_iterations, 400);
    EXPECT_EQ(call.iterations, 400);  // ran to the cap, and not one more
    ASSERT_FALSE(call.path_m.empty());
    EXPECT_EQ(call.path_m.front(), call.start_used_m);
    EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
    // It ends at a tree vertex, outside the ring, closer to the goal than where it started.
    const Vec2 end = call.path_m.back();
    EXPECT_NE(std::find(call.tree_vertex_m.begin(), call.tree_vertex_m.end(), end),
              call.tree_vertex_m.end());
    EXPECT_LT(distance(end, problem.goal_m), distance(call.start_used_m, problem.goal_m));
    EXPECT_GT(distance(end, problem.goal_m), 0.12);
    if (GetParam() == Algorithm::Rrt) {
      // One tree: no vertex is nearer to the goal than the path's end.
      for (const Vec2 v : call.tree_vertex_m) {
        EXPECT_GE(distance(v, problem.goal_m), distance(end, problem.goal_m));
      }
    }
  }
}

TEST_P(PlannerByAlgorithm, TheIterationCountNeverExceedsTheCap) {
  for (const int cap : {1, 2, 5, 17, 1500}) {
    PlannerSettings s = settings_for(GetParam());
    s.max_iterations = cap;
    RrtPlanner capped(field_, s);
    for (const PlanningProblem& problem : {five_robot_detour(), enclosed_goal()}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        RrtCall call;
        capped.plan(problem, seed, false, call);
        EXPECT_EQ(call.max_iterations, cap);
        EXPECT_GE(call.iterations, 1);
        EXPECT_LE(call.iterations, cap);
        if (!call.solved) {
          EXPECT_EQ(call.iterations, cap);
        }
        EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
      }
    }
  }
}

TEST_P(PlannerByAlgorithm, ZeroIterationsAllowedLeavesTheRobotWhereItIs) {
  PlannerSettings s = settings_for(GetParam());
  s.max_iterations = 0;
  RrtPlanner none(field_, s);
  RrtCall call;
  none.plan(five_robot_detour(), 3, true, call);
  EXPECT_FALSE(call.solved);
  EXPECT_EQ(call.iterations, 0);
  ASSERT_EQ(call.path_m.size(), 1u);
  EXPECT_EQ(call.path_m[0], call.start_used_m);
  EXPECT_EQ(call.tree_vertices, 0);
}

TEST_P(PlannerByAlgorithm, GoalInsideTheOwnGoalAreaBoxIsReachedOutsideIt) {
  PlanningProblem problem = five_robot_detour();
  problem.start_m = {0.4, 0.0};
  problem.goal_m = {-0.70, 0.02};
  problem.boxes = {{{-0.75, -0.35}, {-0.60, 0.35}}};
  RrtCall call;
  planner_.plan(problem, 9, false, call);
  ASSERT_TRUE(call.solved);
  EXPECT_NEAR(call.goal_used_m.x, -0.60 + problem.clearance_m, 1e-5);
  EXPECT_NEAR(call.goal_used_m.y, 0.02, 1e-12);
  EXPECT_EQ(call.path_m.back(), call.goal_used_m);
  EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
}

TEST(RrtPlanner, NonFiniteInputGivesNoPathAndNoTree) {
  RrtPlanner planner(FieldGeometry{}, PlannerSettings{});
  PlanningProblem problem = five_robot_detour();
  problem.goal_m.x = std::numeric_limits<double>::quiet_NaN();
  RrtCall call;
  planner.plan(problem, 1, true, call);
  EXPECT_FALSE(call.solved);
  EXPECT_TRUE(call.path_m.empty());
  EXPECT_EQ(call.iterations, 0);
  problem = five_robot_detour();
  problem.clearance_m = -0.01;
  planner.plan(problem, 1, true, call);
  EXPECT_FALSE(call.solved);
  EXPECT_TRUE(call.path_m.empty());
}

TEST(RrtPlanner, NoFreeSpaceAtAllLeavesTheRobotWhereItIs) {
  RrtPlanner planner(FieldGeometry{}, PlannerSettings{});
  PlanningProblem problem = five_robot_detour();
  problem.clearance_m = 0.7;  // wider than half the field
  RrtCall call;
  planner.plan(problem, 1, false, call);
  EXPECT_FALSE(call.solved);
  EXPECT_EQ(call.iterations, 0);
  ASSERT_EQ(call.path_m.size(), 1u);
  EXPECT_EQ(call.path_m[0], problem.start_m);
}

TEST(RrtPlanner, RejectsSettingsOutOfRange) {
  const FieldGeometry field;
  const auto with = [](auto change) {
    PlannerSettings s;
    change(s);
    return s;
  };
  EXPECT_THROW(RrtPlanner(field, with([](auto& s) { s.max_iterations = -1; })), ConfigError);
  EXPECT_THROW(RrtPlanner(field, with([](auto& s) { s.range_m = 0.0; })), ConfigError);
  EXPECT_THROW(RrtPlanner(field, with([](auto& s) { s.range_m = -0.1; })), ConfigError);
  EXPECT_THROW(RrtPlanner(field, with([](auto& s) { s.goal_bias = 1.5; })), ConfigError);
  EXPECT_THROW(RrtPlanner(field, with([](auto& s) { s.goal_tolerance_m = -1.0; })), ConfigError);
  EXPECT_NO_THROW(RrtPlanner(field, with([](auto& s) { s.goal_tolerance_m = 0.0; })));
}

TEST(RrtPlanner, ZeroGoalToleranceStillReachesTheGoalThroughGoalBias) {
  PlannerSettings s;
  s.algorithm = Algorithm::Rrt;
  s.goal_tolerance_m = 0.0;
  s.goal_bias = 0.2;
  RrtPlanner planner(FieldGeometry{}, s);
  RrtCall call;
  planner.plan(five_robot_detour(), 5, false, call);
  ASSERT_TRUE(call.solved);
  EXPECT_EQ(call.path_m.back(), call.goal_used_m);
}

TEST(RrtPlanner, KeepsItsSettingsAndWorksAfterBeingMoved) {
  PlannerSettings s;
  s.algorithm = Algorithm::Rrt;
  s.max_iterations = 321;
  s.range_m = 0.1;
  RrtPlanner a(FieldGeometry{}, s);
  EXPECT_EQ(a.settings().max_iterations, 321);
  EXPECT_EQ(a.settings().algorithm, Algorithm::Rrt);
  RrtCall before;
  a.plan(five_robot_detour(), 11, false, before);
  RrtPlanner b(std::move(a));
  RrtCall after;
  b.plan(five_robot_detour(), 11, false, after);
  EXPECT_EQ(b.settings().range_m, 0.1);
  EXPECT_EQ(after.path_m, before.path_m);
  RrtPlanner c(FieldGeometry{}, PlannerSettings{});
  c = std::move(b);
  RrtCall assigned;
  c.plan(five_robot_detour(), 11, false, assigned);
  EXPECT_EQ(assigned.path_m, before.path_m);
}

TEST(RrtPlanner, PlansOnTheFiveAsideField) {
  const FieldGeometry field = FieldGeometry::division_a();
  RrtPlanner planner(field, PlannerSettings{});
  PlanningProblem problem = five_robot_detour();
  problem.goal_m = {1.0, 0.7};
  RrtCall call;
  planner.plan(problem, 2, false, call);
  ASSERT_TRUE(call.solved);
  EXPECT_EQ(call.path_m.back(), problem.goal_m);
  EXPECT_TRUE(path_is_free(field, problem, call.path_m));
}

}  // namespace
}  // namespace vsss

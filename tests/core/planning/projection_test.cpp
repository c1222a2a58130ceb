// Start and goal are moved onto free space before any sampling: a goal inside a robot or outside
// the field, a start touching a robot. Expected points are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/planning/planning.h"
#include "planning_test_geometry.h"

namespace vsss {
namespace {

using testing_planning::path_is_free;
using testing_planning::point_is_free;

// The projection lands a micrometre beyond the boundary.
constexpr double kNearM = 1e-5;

class Projection : public ::testing::Test {
 protected:
  RrtCall plan(const PlanningProblem& problem) {
    RrtCall call;
    planner_.plan(problem, 7, false, call);
    return call;
  }
  FieldGeometry field_;
  RrtPlanner planner_{field_, PlannerSettings{}};
};

TEST_F(Projection, GoalInsideARobotMovesRadiallyOutOfIt) {
  PlanningProblem problem;
  problem.start_m = {-0.4, 0.1};
  problem.goal_m = {0.23, 0.0};
  problem.circles = {{{0.2, 0.0}, 0.05}};  // 0.09 m once grown
  const RrtCall call = plan(problem);
  EXPECT_EQ(call.goal_m, problem.goal_m);
  EXPECT_NEAR(call.goal_used_m.x, 0.29, kNearM);
  EXPECT_NEAR(call.goal_used_m.y, 0.0, 1e-12);
  EXPECT_GE(distance(call.goal_used_m, {0.2, 0.0}), 0.09);
  EXPECT_TRUE(call.solved);
  EXPECT_EQ(call.path_m.back(), call.goal_used_m);
  EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
}

TEST_F(Projection, GoalBeyondTheEndWallMovesToTheFieldEdgeLessTheClearance) {
  PlanningProblem problem;
  problem.start_m = {0.0, 0.0};
  problem.goal_m = {1.0, 0.2};
  const RrtCall call = plan(problem);
  EXPECT_NEAR(call.goal_used_m.x, 0.75 - 0.04, kNearM);
  EXPECT_NEAR(call.goal_used_m.y, 0.2, 1e-12);
  EXPECT_TRUE(field_.contains(call.goal_used_m, problem.clearance_m));
  EXPECT_TRUE(call.solved);
  EXPECT_EQ(call.iterations, 0);  // then visible from the start
}

TEST_F(Projection, GoalInACornerTriangleMovesOntoItsHypotenuse) {
  PlanningProblem problem;
  problem.start_m = {0.0, 0.0};
  problem.goal_m = {0.74, 0.64};
  // Free: x + y <= 0.75 + 0.65 - 0.07 - 0.04 sqrt(2) = 1.2734315; the foot of the perpendicular
  // from (0.74, 0.64) is (0.74, 0.64) - 0.0532843 (1, 1).
  const double excess = (0.74 + 0.64 - (1.33 - 0.04 * std::sqrt(2.0))) / 2.0;
  const RrtCall call = plan(problem);
  EXPECT_NEAR(call.goal_used_m.x, 0.74 - excess, kNearM);
  EXPECT_NEAR(call.goal_used_m.y, 0.64 - excess, kNearM);
  EXPECT_NEAR(excess, 0.0532843, 1e-6);
  EXPECT_TRUE(field_.contains(call.goal_used_m, problem.clearance_m));
}

TEST_F(Projection, StartTouchingARobotMovesOutBeforePlanning) {
  PlanningProblem problem = testing_planning::five_robot_detour();
  problem.circles.push_back({{-0.52, -0.05}, 0.05});  // 0.03 m from the start: touching
  const RrtCall call = plan(problem);
  EXPECT_EQ(call.start_m, problem.start_m);
  EXPECT_NEAR(call.start_used_m.x, -0.52 - 0.09, kNearM);
  EXPECT_NEAR(call.start_used_m.y, -0.05, 1e-12);
  ASSERT_TRUE(call.solved);
  EXPECT_EQ(call.path_m.front(), call.start_used_m);
  EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
}

TEST_F(Projection, InsideTwoOverlappingRobotsGoesToWhereTheirEdgesCross) {
  PlanningProblem problem;
  problem.start_m = {-0.4, 0.3};
  problem.goal_m = {0.0, 0.0};
  problem.circles = {{{-0.05, 0.0}, 0.05}, {{0.05, 0.0}, 0.05}};
  // Pushing out of one disc lands in the other; the crossings of the two 0.09 m circles are
  // (0, +-sqrt(0.09^2 - 0.05^2)) = (0, +-0.0748331).
  const RrtCall call = plan(problem);
  EXPECT_NEAR(call.goal_used_m.x, 0.0, kNearM);
  EXPECT_NEAR(std::abs(call.goal_used_m.y), std::sqrt(0.09 * 0.09 - 0.05 * 0.05), kNearM);
  EXPECT_TRUE(point_is_free(field_, problem, call.goal_used_m));
}

TEST_F(Projection, GoalBetweenARobotAndTheWallMovesToTheNearerCrossingOfTheirEdges) {
  PlanningProblem problem;
  problem.start_m = {0.0, -0.4};
  problem.goal_m = {0.0, 0.55};
  // Grown to 0.09 m, the disc just touches the wall's clearance line y = 0.61. Straight up is
  // outside the field, straight down is 0.12 m away; the nearest free points are where the disc
  // (pushed out 1 um) crosses the line (pulled in 1 um): x = +-sqrt(0.090001^2 - 0.089999^2)
  // = +-0.0006, y = 0.61, 0.06 m away.
  problem.circles = {{{0.0, 0.52}, 0.05}};
  const RrtCall call = plan(problem);
  EXPECT_TRUE(point_is_free(field_, problem, call.goal_used_m));
  EXPECT_NEAR(std::abs(call.goal_used_m.x), 0.0006, 1e-6);
  EXPECT_NEAR(call.goal_used_m.y, 0.61, 2e-6);
  EXPECT_TRUE(call.solved);
  EXPECT_EQ(call.path_m.back(), call.goal_used_m);
  EXPECT_TRUE(path_is_free(field_, problem, call.path_m));
}

}  // namespace
}  // namespace vsss

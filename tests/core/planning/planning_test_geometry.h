// Checks for the planner's output that share no code with the planner: dense sampling along each
// segment plus exact point-to-segment distances, and the staged problems the tests plan on.
#pragma once
#include <gtest/gtest.h>

#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/planning/planning.h"

namespace vsss::testing_planning {

// Slack for the planner's boundary points: obstacles are open, and projected points sit a
// micrometre outside.
constexpr double kToleranceM = 1e-9;

::testing::AssertionResult point_is_free(const FieldGeometry& field, const PlanningProblem& problem,
                                         Vec2 p);
::testing::AssertionResult segment_is_free(const FieldGeometry& field,
                                           const PlanningProblem& problem, Vec2 a, Vec2 b);
::testing::AssertionResult path_is_free(const FieldGeometry& field, const PlanningProblem& problem,
                                        const std::vector<Vec2>& path);

// Five robots (0.05 m discs) across the straight line from the left to the right half: a detour.
PlanningProblem five_robot_detour();
// Nothing between start and goal.
PlanningProblem open_field();
// The goal inside a closed ring of eight discs: free, but unreachable.
PlanningProblem enclosed_goal();

}  // namespace vsss::testing_planning

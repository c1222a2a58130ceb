// Checks for the planner's output that share no code with the planner: dense sampling along each
// segment plus exact point-to-segment distances; the staged problems are in
// tests/support/planning_problems.h.
#pragma once
#include <gtest/gtest.h>

#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/planning/planning.h"
#include "tests/support/planning_problems.h"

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

}  // namespace vsss::testing_planning

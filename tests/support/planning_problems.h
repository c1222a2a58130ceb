// Staged planning problems shared by the planner's tests (tests/core/planning) and its
// benchmark (bench/rrt_bench.cpp), so that both measure the same situations.
#pragma once
#include <cmath>

#include "core/planning/planning_problem.h"

namespace vsss::testing_planning {

// Five robots (0.05 m discs) across the straight line from the left to the right half: a wall of
// three at x = 0 (overlapping once grown) and two more on the way; a detour.
inline PlanningProblem five_robot_detour() {
  PlanningProblem p;
  p.start_m = {-0.55, -0.05};
  p.goal_m = {0.50, 0.08};
  p.clearance_m = 0.04;
  p.circles = {{{0.0, -0.12}, 0.05},
               {{0.0, 0.0}, 0.05},
               {{0.0, 0.12}, 0.05},
               {{-0.3, -0.02}, 0.05},
               {{0.28, 0.10}, 0.05}};
  return p;
}

// Nothing between start and goal.
inline PlanningProblem open_field() {
  PlanningProblem p;
  p.start_m = {-0.4, -0.3};
  p.goal_m = {0.3, 0.2};
  p.circles = {{{0.0, 0.4}, 0.05}, {{0.2, -0.3}, 0.05}};
  return p;
}

// The goal inside a closed ring of eight discs: free, but unreachable.
inline PlanningProblem enclosed_goal() {
  PlanningProblem p;
  p.start_m = {-0.5, -0.3};
  p.goal_m = {0.3, 0.2};
  p.clearance_m = 0.04;
  // Eight discs of 0.03 m (0.07 m grown) on a 0.12 m circle: neighbours 0.092 m apart overlap.
  for (int k = 0; k < 8; ++k) {
    const double a = k * (3.14159265358979323846 / 4.0);
    p.circles.push_back({p.goal_m + Vec2{0.12 * std::cos(a), 0.12 * std::sin(a)}, 0.03});
  }
  return p;
}

}  // namespace vsss::testing_planning

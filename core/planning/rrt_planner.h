// Rapidly-exploring random trees for the robot's centre on the field (OMPL 1.5, R^2):
//   RRT: S. M. LaValle, "Rapidly-exploring random trees: a new tool for path planning",
//        TR 98-11, Computer Science Dept., Iowa State University, 1998.
//   RRT-Connect: J. J. Kuffner and S. M. LaValle, "RRT-Connect: an efficient approach to
//        single-query path planning", Proc. IEEE ICRA 2000, pp. 995-1001.
// Each call is bounded by an iteration count and seeded by the caller, so that it gives the same
// result whatever ran before it (docs/architecture.md, contract 1). OMPL appears only in the .cpp.
#pragma once
#include <cstdint>
#include <memory>

#include "core/geometry/field_geometry.h"
#include "core/planning/planning_problem.h"
#include "core/trace/tick_trace.h"

namespace vsss {

class RrtPlanner {
 public:
  // Throws ConfigError when a setting is out of range (range_m <= 0, max_iterations < 0, ...).
  RrtPlanner(const FieldGeometry& field, PlannerSettings settings);
  ~RrtPlanner();
  // A moved-from planner may only be destroyed or assigned to.
  RrtPlanner(RrtPlanner&&) noexcept;
  RrtPlanner& operator=(RrtPlanner&&) noexcept;

  // Plans from problem.start_m to problem.goal_m. Fills every field of `out` except purpose and
  // duration_ns (the caller times the call with its own clock):
  //  - start_m / goal_m as requested; start_used_m / goal_used_m after moving each to the nearest
  //    free point (a goal inside an obstacle or outside the field, a start touching a robot);
  //  - seed, max_iterations, and iterations actually run (0 when start and goal see each other:
  //    the 2-point path is returned without sampling; never more than max_iterations);
  //  - solved, and path_m from start_used_m to goal_used_m; when unsolved, the path to the tree
  //    vertex closest to the goal, so the robot still moves sensibly (just {start_used_m} when
  //    no free point exists; empty when start or goal is not finite);
  //  - tree_vertices and tree_edges (0 when no tree was grown); tree_vertex_m and tree_edge only
  //    when want_tree (OMPL's PlannerData: RRT-Connect exports both of its trees).
  void plan(const PlanningProblem& problem, std::uint64_t seed, bool want_tree, RrtCall& out);

  const PlannerSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The seed of one planning call: a splitmix64 chain over the match seed, the frame number, the
// robot and the call's index within that robot's tick, so that every call of a match has its own
// well-mixed seed and replay from any frame draws the same numbers.
std::uint64_t rrt_seed(std::uint64_t match_seed, std::int64_t frame, int robot_id, int call_index);

}  // namespace vsss

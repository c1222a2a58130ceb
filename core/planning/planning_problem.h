// What one planning call is asked: where from, where to, and what is in the way. Plain values, so
// a call can be traced, logged and re-run from the log exactly.
#pragma once
#include <vector>

#include "core/geometry/vec2.h"

namespace vsss {

// A disc the robot's centre must stay out of, once grown by PlanningProblem::clearance_m.
struct CircleObstacle {
  Vec2 centre_m;
  double radius_m = 0.0;  // metres; already includes any inflation the caller wants
};

// An axis-aligned forbidden box (e.g. the own goal area), grown by PlanningProblem::clearance_m.
struct BoxObstacle {
  Vec2 min_m;  // the corner with the smaller x and y
  Vec2 max_m;  // the corner with the larger x and y
};

struct PlanningProblem {
  Vec2 start_m;  // the robot's centre
  Vec2 goal_m;
  std::vector<CircleObstacle> circles;
  std::vector<BoxObstacle> boxes;
  // Metres: the robot's radius. Kept from the walls and corner triangles and added to every
  // obstacle, so that the planner can treat the robot as a point.
  double clearance_m = 0.04;
};

struct PlannerSettings {
  // Rrt: LaValle 1998. RrtConnect: Kuffner and LaValle 2000, two trees, usually far fewer
  // iterations on the detours of a robot-soccer field.
  enum class Algorithm { Rrt, RrtConnect } algorithm = Algorithm::RrtConnect;
  // Hard cap on the planner's iterations (one random sample each) per call. An iteration count
  // and never a time limit, so that a slower machine makes the same decisions.
  int max_iterations = 1500;
  double range_m = 0.15;           // metres: the longest edge one extension adds to a tree
  double goal_bias = 0.05;         // Rrt only: probability of sampling the goal itself, [0, 1]
  double goal_tolerance_m = 0.01;  // Rrt only: a vertex this close to the goal reaches it
  // Greedy line-of-sight shortcut of the returned path: cheap and deterministic, unlike OMPL's
  // simplifySolution(), which costs more than the solve.
  bool shortcut = true;
};

}  // namespace vsss

// The free space of one planning problem for the robot's centre: inside the field by the
// clearance (FieldGeometry::contains: walls and corner triangles), outside every circle and box
// grown by it. Exact geometry, no discretisation; OMPL's state validity checker, its motion
// validator and the start/goal projection all ask this one object, so they never disagree.
// Obstacles are open sets: a point exactly on a grown obstacle's boundary is free.
#pragma once
#include <optional>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/planning/planning_problem.h"

namespace vsss::planning_detail {

class FreeSpace {
 public:
  // Takes the problem's obstacles, keeping the vectors' capacity from call to call.
  void reset(const FieldGeometry& field, const PlanningProblem& problem);

  bool is_free(Vec2 p) const;
  // The whole segment: the field's free region is convex (a rectangle with its corners cut), so
  // its endpoints decide the walls; obstacles are tested exactly against the segment.
  bool segment_is_free(Vec2 a, Vec2 b) const;
  // The fraction t in [0, 1] of the segment at which it first leaves free space (1 when it never
  // does, 0 when `a` is not free).
  double first_blocked_fraction(Vec2 a, Vec2 b) const;
  // The nearest free point (within about a micrometre), or nullopt when there is none. Exact
  // for a union of discs and boxes: the nearest point is either the projection onto one
  // boundary or a crossing of two, and every such candidate is tried.
  std::optional<Vec2> nearest_free(Vec2 p) const;

  // The rectangle the robot's centre can reach (the field shrunk by the clearance).
  Vec2 reach_min_m() const;
  Vec2 reach_max_m() const;

 private:
  struct Disc {
    Vec2 centre_m;
    double radius_m = 0.0;  // grown by the clearance
    double radius_sq_m2 = 0.0;
  };
  struct Rect {
    Vec2 lo_m;  // grown by the clearance
    Vec2 hi_m;
  };

  FieldGeometry field_;
  double clearance_m_ = 0.0;
  std::vector<Disc> discs_;
  std::vector<Rect> rects_;
};

}  // namespace vsss::planning_detail

// The team's frame: the field as a team sees it, attacking +x whichever goal it defends. For a
// team that defends the goal at +x it is the field rotated by pi about the centre; the rotation
// is its own inverse, so to_team and to_field are the same map. Which goal a team defends
// changes at half time (core/referee/team_sides.h): a frame is chosen per half, never fixed.
#pragma once
#include <numbers>

#include "core/geometry/angle.h"
#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"

namespace vsss {

struct TeamFrame {
  bool mirrored = false;  // the team defends +x: the field rotated by pi

  static constexpr TeamFrame defending_positive_x(bool defends_positive_x) {
    return TeamFrame{defends_positive_x};
  }

  Vec2 to_team(Vec2 p) const { return mirrored ? -p : p; }
  Pose to_team(const Pose& p) const {
    if (!mirrored) return p;
    return {-p.position_m, wrap_angle_rad(p.heading_rad + std::numbers::pi)};
  }
  Quadrant to_team(Quadrant q) const {
    if (!mirrored || q == Quadrant::None) return q;
    // A half turn maps Q1 <-> Q3 and Q2 <-> Q4.
    return static_cast<Quadrant>((static_cast<int>(q) + 1) % 4 + 1);
  }
  Vec2 to_field(Vec2 p) const { return to_team(p); }
  Pose to_field(const Pose& p) const { return to_team(p); }
  Quadrant to_field(Quadrant q) const { return to_team(q); }

  bool operator==(const TeamFrame&) const = default;
};

}  // namespace vsss

// A robot's position and heading on the field.
#pragma once
#include "core/geometry/vec2.h"

namespace vsss {

struct Pose {
  Vec2 position_m;
  double heading_rad = 0.0;  // counter-clockwise from +x

  bool operator==(const Pose&) const = default;
  Vec2 forward() const { return Vec2::from_polar(1.0, heading_rad); }
};

}  // namespace vsss

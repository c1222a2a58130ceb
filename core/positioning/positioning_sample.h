// One calibration sample of the positioning: where a robot should stand, facing which way, when
// the ball is at a given place (the "training data" of Akiyama & Noda 2007). Strategy frame: the
// team attacks +x, its own goal is at x = -L/2.
#pragma once
#include "core/geometry/pose.h"
#include "core/geometry/vec2.h"

namespace vsss {

struct PositioningSample {
  Vec2 ball_m;            // ball position, metres
  Pose robot;             // robot position (metres) and heading (radians, wrapped to (-pi, pi])
  int line = 0;           // source line (1-based; 0 when not from a file), for errors and drawing
  bool mirrored = false;  // added by the `mirror y` directive from the sample on `line`

  bool operator==(const PositioningSample&) const = default;
};

}  // namespace vsss

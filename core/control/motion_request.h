// What an action leaf asks of control for this tick: stop, go somewhere (straight or along a
// planned path, optionally ending with a heading), spin in place, or drive at (v, w).
#pragma once
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"

namespace vsss {

struct MotionRequest {
  enum class Kind { Stop, GoTo, FollowPath, Spin, Drive };
  Kind kind = Kind::Stop;
  Vec2 target_m;                            // GoTo: the point; FollowPath: the path's end
  std::vector<Vec2> path_m;                 // FollowPath: from the robot to the target
  std::optional<double> final_heading_rad;  // align (either way: the robot is symmetric)
  double speed_mps = 0.0;                   // cruising speed; 0 = control's maximum
  double spin_radps = 0.0;                  // Spin: positive counter-clockwise
  double v_mps = 0.0, w_radps = 0.0;        // Drive
  bool allow_reverse = true;                // drive backwards when the target is behind

  static MotionRequest stop() { return {}; }
  static MotionRequest go_to(Vec2 target, double speed_mps = 0.0) {
    MotionRequest m;
    m.kind = Kind::GoTo;
    m.target_m = target;
    m.speed_mps = speed_mps;
    return m;
  }
  static MotionRequest spin(double radps) {
    MotionRequest m;
    m.kind = Kind::Spin;
    m.spin_radps = radps;
    return m;
  }
};

}  // namespace vsss

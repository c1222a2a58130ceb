// What an action leaf asks of control for this tick: stop, go somewhere (straight or along a
// planned path, optionally ending with a heading), arrive somewhere moving in a given direction
// (steered by the univector field), spin in place, or drive at (v, w).
#pragma once
#include <optional>
#include <vector>

#include "core/control/univector_field.h"
#include "core/geometry/vec2.h"

namespace vsss {

// A rectangle an approach keeps the robot's centre out of (the own goal area: a second defender in
// it is a penalty): within margin_m of it, a direction into it becomes one along it.
struct KeepOutBox {
  Vec2 min_m, max_m;
  double margin_m = 0.0;
};

struct MotionRequest {
  enum class Kind { Stop, GoTo, FollowPath, Approach, Spin, Drive };
  Kind kind = Kind::Stop;
  Vec2 target_m;  // GoTo: the point; FollowPath: the path's end; Approach: where to arrive
  std::vector<Vec2> path_m;                 // FollowPath: from the robot to the target
  std::optional<double> final_heading_rad;  // align (either way: the robot is symmetric)
  double speed_mps = 0.0;                   // cruising speed; 0 = control's maximum
  double spin_radps = 0.0;                  // Spin: positive counter-clockwise
  double v_mps = 0.0, w_radps = 0.0;        // Drive
  bool allow_reverse = true;                // drive backwards when the target is behind
  // Approach: arrive at target_m moving along approach_rad, keeping clear of the obstacles;
  // the robot's own velocity places the field where the robot will be when the command acts.
  double approach_rad = 0.0;
  std::vector<UnivectorObstacle> obstacles;
  std::optional<KeepOutBox> keep_out;
  // The robot's velocity (field frame). Approach: see above; Approach, GoTo and FollowPath: a
  // robot moving one way keeps that way (DriveSettings::reverse_hysteresis_rad). Zero: none.
  Vec2 velocity_mps;

  static MotionRequest stop() { return {}; }
  static MotionRequest go_to(Vec2 target, double speed_mps = 0.0) {
    MotionRequest m;
    m.kind = Kind::GoTo;
    m.target_m = target;
    m.speed_mps = speed_mps;
    return m;
  }
  static MotionRequest approach(Vec2 target, double approach_rad, double speed_mps) {
    MotionRequest m;
    m.kind = Kind::Approach;
    m.target_m = target;
    m.approach_rad = approach_rad;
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

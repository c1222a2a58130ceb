// Differential-drive control: from a motion request to the two wheel speeds in rad/s. Path
// following by pure pursuit, approaches by the univector field (core/control/univector_field.h),
// driving backwards when the target is behind (VSSS robots are symmetric), saturation that scales
// both wheels alike so the curvature is kept.
#pragma once
#include "core/control/motion_request.h"
#include "core/control/wheel_command.h"
#include "core/geometry/pose.h"

namespace vsss {

struct DriveSettings {
  double wheel_radius_m = 0.020;  // the FIRASim robot
  double half_track_m = 0.040;    // wheel to centre
  double max_wheel_radps = 40.0;  // saturation of each wheel
  double max_speed_mps = 0.80;    // cruising speed when a request names none
  double heading_gain = 8.0;      // angular speed per radian of heading error, 1/s
  double max_turn_radps = 12.0;
  double lookahead_m = 0.10;       // pure pursuit look-ahead along a path
  double arrive_radius_m = 0.015;  // within this, a target is reached
  double slow_radius_m = 0.12;     // decelerate inside this distance of the final target
  double align_tolerance_rad = 0.08;
  // Approach requests: the univector field, read where the robot will be this long ahead (the
  // camera's and the radio's delays); its curvature, measured over a step along it, is fed
  // forward into the turn rate, at most that of a circle of min_turn_radius_m.
  UnivectorParams field{};
  double field_lookahead_s = 0.05;
  double curvature_step_m = 0.01;
  double min_turn_radius_m = 0.04;
  // A robot moving faster than moving_mps one way (the request's velocity_mps) keeps that way
  // until the field, the path or the target is reverse_hysteresis_rad past its side.
  double moving_mps = 0.05;
  double reverse_hysteresis_rad = 0.35;
};

// v (m/s, forward positive) and w (rad/s, counter-clockwise positive) to wheel rad/s.
WheelCommand wheels_from_twist(double v_mps, double w_radps, const DriveSettings& s);

// The wheel speeds that carry out `request` for a robot at `pose`; `aim_m` receives the point
// actually steered at this tick (for the trace).
WheelCommand follow(const Pose& pose, const MotionRequest& request, const DriveSettings& s,
                    Vec2* aim_m = nullptr);

}  // namespace vsss

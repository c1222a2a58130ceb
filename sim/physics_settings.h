// The numbers of the simulated world: robot drive model, ball, contact materials, stepping.
// Defaults reproduce FIRASim's measured behaviour (docs/protocols.md): 10 rad/s on both
// wheels settles near 0.20 m/s, 30 rad/s near 0.50 m/s, -10/+10 rad/s turns at about 4.7 rad/s.
// SI units at this interface; the Box2D world inside works in decimetres.
#pragma once

#include "core/clock/match_timing.h"

namespace vsss::sim {

// One differential-drive robot. Each wheel pushes the floor with
//   F = clamp(drive_stiffness * (commanded surface speed - ground speed), +-max wheel force)
//       - wheel_loss * ground speed * |ground speed|
// where max wheel force = min(max_wheel_torque / wheel_radius, traction * m * g / 2).
// The stiffness is a voltage-driven DC motor's back-EMF slope; the speed-squared loss stands for
// wheel slip and scrub, the reason FIRASim's robots settle below the commanded wheel speed, and
// with one ratio (loss / stiffness = 0.35 s/m) it gives all three measured figures at once:
// 0.188 m/s, 0.509 m/s and 4.69 rad/s (tests/sim/physics/robot_drive_test.cpp). Sideways the
// wheels never slide: each substep drops the lateral velocity.
struct RobotModel {
  double size_m = 0.075;              // side of the square body
  double wheel_radius_m = 0.020;      // converts commanded rad/s to surface m/s
  double half_track_m = 0.040;        // each wheel's contact point from the centre
  double mass_kg = 0.20;              // VSSS robots weigh 150 to 250 g; FIRASim's mass is not known
  double max_wheel_torque_nm = 0.11;  // FIRASim's motor limit: 5.5 N at the rim
  // Effective wheel-floor friction coefficient (dimensionless). The traction limit it gives,
  // 0.39 N per wheel, binds long before the torque limit and sets the acceleration (about
  // 4 m/s^2, 0 to 0.5 m/s in 0.15 s) and the top speed (0.86 m/s, from about 55 rad/s up).
  double traction_coefficient = 0.40;
  double drive_stiffness_n_per_mps = 1.5;  // per wheel
  double wheel_loss_n_per_mps2 = 0.525;    // per wheel; 0.35 s/m x drive stiffness
  double gravity_mps2 = 9.80665;           // only for the wheels' normal force
};

struct PhysicsSettings {
  int substeps = 4;                    // Box2D steps per camera frame
  double frame_dt_s = kCameraPeriodS;  // one camera frame
  int velocity_iterations = 8;         // Box2D solver iterations per step: fixed, for determinism
  int position_iterations = 3;
  int robots_per_team = 3;
  RobotModel robot;

  double ball_radius_m = 0.0215;  // golf ball
  double ball_mass_kg = 0.046;    // rules: about 0.046; FIRASim uses 0.043
  // Rolling resistance as a constant deceleration (m/s^2), so a free ball comes to rest: a
  // 1 m/s pass rolls about 1.7 m.
  double ball_rolling_decel_mps2 = 0.30;

  // Contact materials per pair, dimensionless coefficients (Box2D's mixing rules cannot give
  // these pairs at once).
  double ball_wall_restitution = 0.60;  // golf ball on a wooden wall
  double ball_robot_restitution = 0.40;
  double robot_wall_restitution = 0.10;
  double robot_robot_restitution = 0.10;
  double ball_friction = 0.20;  // ball against walls and robots
  double robot_wall_friction = 0.20;
  double robot_robot_friction = 0.30;
  // Impacts slower than this (m/s) do not bounce. Box2D's default (1 m/s at its own scale) would
  // stop slow bounces off the walls.
  double restitution_threshold_mps = 0.05;

  double substep_dt_s() const { return frame_dt_s / substeps; }
};

}  // namespace vsss::sim

// The numbers of the simulated world: robot drive model, ball, contact materials, stepping.
// The defaults are the "firasim" profile, fitted to recordings of FIRASim (VSSSLeague/FIRASim
// 8955749c, tests/data/firasim-calibration/, docs/physics.md); every value's comment names the
// trials it comes from. sim/physics_profile.h names them and the "legacy" profile, the model and
// numbers the simulator had before the calibration. SI units at this interface; the Box2D world
// inside works in decimetres.
#pragma once

#include "core/clock/match_timing.h"

namespace vsss::sim {

enum class DriveModel {
  // Each wheel is a velocity servo with a traction limit, the casters drag against straight-line
  // motion, and a wheel meets the floor at one edge of its width (sim/wheel_drive.h). FIRASim.
  kWheelServo,
  // Each wheel pushes with a stiffness times its speed error, less a speed-squared loss (the
  // model before the calibration, kept as the "legacy" profile).
  kStiffnessAndLoss,
};

// One differential-drive robot.
struct RobotModel {
  double size_m = 0.075;          // side of the square body
  double wheel_radius_m = 0.020;  // converts commanded rad/s to surface m/s (FIRASim's robot)
  double half_track_m = 0.040;    // each wheel's centre from the robot's centre (FIRASim's robot)
  // How far the wheels' outer faces stand out of the body's sides (m): FIRASim's at |y| =
  // 0.0425 beside a 0.075 m body. They collide (a ball beside the robot meets them first, D4).
  double wheels_stick_out_m = 0.005;
  // Effective mass in collisions (kg). The wheel servo's forces scale with it (they are set by
  // the measured accelerations below), so it only decides how the robot trades momentum with
  // the ball and the walls: FIRASim's robot does not slow when it hits the ball (D1..D7), and a
  // robot spinning against the ball keeps its pace and flings it as fast as FIRASim's (D5).
  double mass_kg = 2.0;
  DriveModel drive = DriveModel::kWheelServo;
  // The most the wheels' sideways grip can change the body's sideways speed (m/s^2); infinite
  // drops it every substep. FIRASim's slide a little when a wall turns the robot (E2: 1 cm while
  // it turns flush in 0.13 s) and never in a turn (A13: 5 m/s^2 of centripetal acceleration).
  double sideways_grip_mps2 = 10.0;

  // --- kWheelServo. These measured accelerations fix the wheels' traction force, the casters'
  // drag force and the moment of inertia, driving and braking (docs/physics.md).
  double drive_accel_mps2 = 1.26;  // speeding up, any command 5..70 rad/s (A01..A08)
  // The casters' drag while driving, as a deceleration: what the wheels' traction loses to it
  // when speeding up. It sets how fast an arc starts turning once its slower wheel is up to
  // speed (A12..A14: 18 rad/s^2).
  double caster_drag_mps2 = 4.2;
  double spin_accel_radps2 = 157.0;  // turning in place from rest (A10)
  // Braking (the commanded forward speed below the actual one), the body tips onto its casters:
  // they stop it hard (A01..A08: the braking distances) while its unloaded wheels hardly slow its
  // turn (A12..A14: it turns on while it stops).
  double brake_decel_mps2 = 5.8;
  // What the unloaded wheels can still do to the turn (rad/s^2), and how long the body stays
  // tipped once it has braked to a stop (s): together they give the turn an arc still makes
  // while it stops (A12..A14: 0.59, 1.32 rad; FIRASim's turn slows by 8..10 rad/s^2 and goes on
  // for about 0.05 s after the robot stops, until it rocks back onto its wheels).
  double braking_turn_decel_radps2 = 20.0;
  double braking_tip_s = 0.04;
  // A wheel touches the floor at one edge of its 5 mm width (m off its centre line): on the
  // outside of a turn in an arc (A12..A14: turn rate exactly ideal, speed 3 % under), on the
  // outer edges when turning in place slowly (A09, A10: 0.94 x ideal), on the inner edges fast
  // (A11: 1.06 x ideal).
  double wheel_edge_offset_m = 0.0025;
  double spin_outer_edges_below_radps = 14.5;  // A10 turns at 14.12 rad/s on its outer edges
  double spin_inner_edges_above_radps = 26.5;  // A11 turns at 26.57 rad/s on its inner edges
  // Lateral acceleration (m/s^2) from which an arc has both wheels on their outer edges; A12's
  // 1.9 m/s^2 is well past it. Below it the edges shift gradually, so straight runs stay straight.
  double arc_full_edge_shift_mps2 = 0.5;

  // --- kStiffnessAndLoss (legacy): per wheel
  //   F = clamp(drive_stiffness * (commanded surface speed - ground speed), +-max wheel force)
  //       - wheel_loss * ground speed * |ground speed|
  // where max wheel force = min(max_wheel_torque / wheel_radius, traction * m * g / 2).
  double max_wheel_torque_nm = 0.11;       // FIRASim's motor limit: 5.5 N at the rim
  double traction_coefficient = 0.40;      // wheel-floor friction coefficient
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
  // Frames between set_command() and the wheels' first response: 1 makes a command set before
  // step() k first move the robot in step k + 1, as a command sent after FIRASim's frame k first
  // moves its robot in frame k + 2 (it copies commands into the motors at the end of a step).
  int command_delay_frames = 1;
  RobotModel robot;

  double ball_radius_m = 0.0215;  // golf ball
  double ball_mass_kg = 0.043;    // FIRASim's ball (the rules say about 0.046)
  // Rolling resistance as a constant deceleration (m/s^2), the same at every speed from 1.41 down
  // to 0.03 m/s (C1..C11).
  double ball_rolling_decel_mps2 = 0.0756;
  double ball_stop_speed_mps = 0.01;  // slower than this the ball stops at once, as in FIRASim
  // Moment of inertia about the vertical axis over m r^2. A ball sticking to a wall keeps
  // 1 / (1 + this) of its speed along the wall: 0.30 gives FIRASim's 0.77 (C6, C7).
  double ball_spin_inertia_factor = 0.30;

  // Contact materials per pair, dimensionless coefficients (Box2D's mixing rules cannot give
  // these pairs at once).
  // A ball's wall bounce in two stages. It leaves the wall with this restitution (C3..C9: 0.50
  // in the first frame) and, hit faster than ball_wall_hop_above_mps, hops for
  // ball_wall_hop_s_per_mps x the excess; when it lands its rolling spin, which still points at
  // the wall, takes the rebound down to the rolling restitution x the normal speed it came in
  // with (C3..C11: 0.25..0.35 0.128 s after the hit) and keeps ball_wall_landing_tangential_keep
  // of its speed along the wall (C6, C7: 0.77 -> 0.75). A slow ball lands at once (C6, C10, C11
  // show the rolling restitution in the first frame).
  double ball_wall_restitution = 0.50;
  double ball_wall_rolling_restitution = 0.29;
  double ball_wall_hop_above_mps = 0.30;   // C6 (0.28 m/s) does not hop, C7 (0.55) does
  double ball_wall_hop_s_per_mps = 0.075;  // C7, C8: 2 frames in the air; C4: 4; C5, C9: 5
  double ball_wall_landing_tangential_keep = 0.97;
  double ball_robot_restitution = 0.10;  // D1..D7: the ball leaves at 1.05..1.11 x robot speed
  double robot_wall_restitution = 0.0;   // E1: stops dead at 0.6 m/s
  double robot_robot_restitution = 0.0;  // not measured; as a robot on a wall
  double ball_wall_friction = 0.5;       // enough to stick (C6, C7)
  double ball_robot_friction = 0.25;     // D5: which way a spinning robot's front flings the ball
  double ball_wheel_friction = 0.30;     // D4: which way a spinning robot's wheel flings it
  // E2 turns flush with 0.05..0.35; with none it slides along the wall at 45 degrees, from 0.4
  // the corner sticks and it stays at about 60.
  double robot_wall_friction = 0.20;
  double robot_robot_friction = 0.30;  // not measured
  // Impacts slower than this (m/s) do not bounce. Box2D's default (1 m/s at its own scale) would
  // stop slow bounces off the walls.
  double restitution_threshold_mps = 0.05;

  double substep_dt_s() const { return frame_dt_s / substeps; }
};

}  // namespace vsss::sim

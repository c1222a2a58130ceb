#include "sim/wheel_drive.h"

#include <algorithm>
#include <cmath>

namespace vsss::sim {
namespace {

constexpr double kBrakingAboveMps = 0.01;

double sign(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

WheelDrive::WheelDrive(const RobotModel& model) : m_(model) {
  const double m = m_.mass_kg;
  if (m_.drive == DriveModel::kWheelServo) {
    // Speeding up, both wheels' traction fights the casters' drag: 2 T - C = m a.
    driving_.caster_drag_n = m * m_.caster_drag_mps2;
    driving_.wheel_traction_n = (m * m_.drive_accel_mps2 + driving_.caster_drag_n) / 2.0;
    // Turning in place from rest the casters roll (their axles point at the centre), so the two
    // traction forces alone turn the body: I = 2 T h / alpha.
    inertia_kgm2_ = 2.0 * driving_.wheel_traction_n * m_.half_track_m / m_.spin_accel_radps2;
    // Braking, what is left to the wheels turns the body as they slow it; the casters do the rest.
    braking_.wheel_traction_n =
        inertia_kgm2_ * m_.braking_turn_decel_radps2 / (2.0 * m_.half_track_m);
    braking_.caster_drag_n =
        std::max(0.0, m * m_.brake_decel_mps2 - 2.0 * braking_.wheel_traction_n);
  } else {
    inertia_kgm2_ = m * (2.0 * m_.size_m * m_.size_m) / 12.0;  // uniform square
    legacy_force_limit_n_ = std::min(m_.max_wheel_torque_nm / m_.wheel_radius_m,
                                     m_.traction_coefficient * m * m_.gravity_mps2 / 2.0);
  }
}

DriveState WheelDrive::step(DriveState state, WheelCommand cmd, double dt_s) const {
  return m_.drive == DriveModel::kWheelServo ? servo_step(state, cmd, dt_s)
                                             : stiffness_step(state, cmd, dt_s);
}

DriveState WheelDrive::servo_step(DriveState s, WheelCommand cmd, double dt_s) const {
  const double m = m_.mass_kg, inertia = inertia_kgm2_, h = m_.half_track_m;
  const double v = s.forward_mps, w = s.turn_radps;

  // Where each wheel meets the floor, as an outward shift from its centre line (m). Turning in
  // place both sit on their outer edges when slow, on their inner edges when fast; in an arc the
  // body leans out of the turn and both sit on the side away from the turn's centre.
  const double delta = m_.wheel_edge_offset_m;
  const double lo = m_.spin_outer_edges_below_radps, hi = m_.spin_inner_edges_above_radps;
  const double spin = std::abs(w);
  const double spin_shift =
      spin <= lo
          ? delta
          : (spin >= hi || hi <= lo ? -delta : delta * (1.0 - 2.0 * (spin - lo) / (hi - lo)));
  // 0 turning in place, 1 once the turn's centre lies outside the track (both wheels one way).
  const double arc = spin * h > 0.0 ? std::min(1.0, std::abs(v) / (spin * h)) : 1.0;
  const double lean = std::clamp(v * w / m_.arc_full_edge_shift_mps2, -1.0, 1.0);
  const double left_shift = (1.0 - arc) * spin_shift - arc * delta * lean;
  const double right_shift = (1.0 - arc) * spin_shift + arc * delta * lean;
  const double y_left = h + left_shift, y_right = -(h + right_shift);  // contact, robot frame

  // Braking when the commanded forward speed is below the actual one, in the direction of travel;
  // not for the millimetres per second a contact gives a standing robot.
  const double commanded_mps = (cmd.left_radps + cmd.right_radps) / 2.0 * m_.wheel_radius_m;
  const bool brakes =
      std::abs(v) > kBrakingAboveMps && sign(v) * (v - commanded_mps) > kBrakingAboveMps;
  // Stopped, it rocks back onto its wheels after a while; driven off again, at once.
  const bool tipped = brakes || (s.tipped_s > 0.0 && std::abs(commanded_mps) <= kBrakingAboveMps);
  const Forces& f = tipped ? braking_ : driving_;
  // The casters slide only when the body moves along its heading, and then drag against it.
  const double drag_n = std::abs(v) > 1e-9 ? -f.caster_drag_n * sign(v) : 0.0;

  // Forces that bring both contact speeds (v - w y) to the commanded surface speeds in this
  // substep; they act at the wheels' centres (+-h): row i = d(contact speed i)/dt per newton.
  const double a = 1.0 / m, b = h / inertia;
  const double k[2][2] = {{a + b * y_left, a - b * y_left}, {a + b * y_right, a - b * y_right}};
  const double rhs[2] = {
      (cmd.left_radps * m_.wheel_radius_m - (v - w * y_left)) / dt_s - drag_n / m,
      (cmd.right_radps * m_.wheel_radius_m - (v - w * y_right)) / dt_s - drag_n / m};
  const double det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
  double force[2] = {(rhs[0] * k[1][1] - k[0][1] * rhs[1]) / det,
                     (k[0][0] * rhs[1] - k[1][0] * rhs[0]) / det};
  // Each wheel pushes at most its traction; when one is held there the other is solved again
  // with it fixed, so that the one that can still reach its speed does.
  const double limit = f.wheel_traction_n;
  const bool over[2] = {std::abs(force[0]) > limit, std::abs(force[1]) > limit};
  if (over[0] != over[1]) {
    const int held = over[0] ? 0 : 1, free = 1 - held;
    force[held] = std::clamp(force[held], -limit, limit);
    force[free] = (rhs[free] - k[free][held] * force[held]) / k[free][free];
  }
  for (double& force_n : force) force_n = std::clamp(force_n, -limit, limit);

  DriveState out;
  const double pushed_mps = v + (force[0] + force[1]) / m * dt_s;
  // Coulomb drag: it slows the body and never reverses it, so a robot at rest stays at rest;
  // braking, it stops at the commanded speed, where the wheels take over again.
  const double drag_mps = f.caster_drag_n / m * dt_s;
  const double floor_mps = brakes && commanded_mps * v > 0.0 ? commanded_mps : 0.0;
  const double excess_mps = sign(v) * (pushed_mps - floor_mps);
  if (std::abs(v) <= 1e-9) {
    out.forward_mps =
        std::abs(pushed_mps) <= drag_mps ? 0.0 : pushed_mps - sign(pushed_mps) * drag_mps;
  } else {
    out.forward_mps = excess_mps > drag_mps ? pushed_mps - sign(v) * drag_mps
                      : excess_mps > 0.0    ? floor_mps
                                            : pushed_mps;
  }
  out.turn_radps = w + (force[1] - force[0]) * h / inertia * dt_s;
  out.tipped_s = brakes ? m_.braking_tip_s : std::max(0.0, s.tipped_s - dt_s);
  return out;
}

DriveState WheelDrive::stiffness_step(DriveState s, WheelCommand cmd, double dt_s) const {
  const RobotModel& r = m_;
  const auto wheel_force_n = [&](double wheel_radps, double ground_mps) {
    const double drive =
        std::clamp(r.drive_stiffness_n_per_mps * (wheel_radps * r.wheel_radius_m - ground_mps),
                   -legacy_force_limit_n_, legacy_force_limit_n_);
    return drive - r.wheel_loss_n_per_mps2 * ground_mps * std::abs(ground_mps);
  };
  const double left_n =
      wheel_force_n(cmd.left_radps, s.forward_mps - s.turn_radps * r.half_track_m);
  const double right_n =
      wheel_force_n(cmd.right_radps, s.forward_mps + s.turn_radps * r.half_track_m);
  DriveState out;
  out.forward_mps = s.forward_mps + (left_n + right_n) / r.mass_kg * dt_s;
  out.turn_radps = s.turn_radps + (right_n - left_n) * r.half_track_m / inertia_kgm2_ * dt_s;
  return out;
}

}  // namespace vsss::sim

#include "sim/physics_profile.h"

#include <limits>
#include <stdexcept>

namespace vsss::sim {
namespace {

// The simulator before the FIRASim calibration (commit d932346 and earlier): a stiffness-and-loss
// drive tuned to three rough figures of FIRASim (10 rad/s -> 0.20 m/s, 30 rad/s -> "about
// 0.50 m/s", -10/+10 rad/s -> 4.7 rad/s), a ball rolling to a stop at
// 0.30 m/s^2 and a lively golf ball on wooden walls; commands act in the step they are set in.
PhysicsSettings legacy() {
  PhysicsSettings s;
  s.command_delay_frames = 0;
  RobotModel& r = s.robot;
  r.mass_kg = 0.20;
  r.drive = DriveModel::kStiffnessAndLoss;
  r.wheels_stick_out_m = 0.0;                                      // the body alone collides
  r.sideways_grip_mps2 = std::numeric_limits<double>::infinity();  // never slides sideways
  s.ball_mass_kg = 0.046;
  s.ball_rolling_decel_mps2 = 0.30;
  s.ball_stop_speed_mps = 0.0;
  s.ball_spin_inertia_factor = 0.4;  // a solid sphere
  s.ball_wall_restitution = 0.60;
  s.ball_wall_rolling_restitution = 0.60;  // no landing: the bounce is all there is
  s.ball_wall_landing_tangential_keep = 1.0;
  s.ball_robot_restitution = 0.40;
  s.robot_wall_restitution = 0.10;
  s.robot_robot_restitution = 0.10;
  s.ball_wall_friction = 0.20;
  s.ball_robot_friction = 0.20;
  s.ball_wheel_friction = 0.20;  // no wheel fixtures anyway
  s.robot_wall_friction = 0.20;
  s.robot_robot_friction = 0.30;
  return s;
}

}  // namespace

std::vector<std::string> physics_profile_names() {
  return {"firasim", "legacy"};
}

PhysicsSettings physics_profile(std::string_view name) {
  if (name == "firasim") return PhysicsSettings{};
  if (name == "legacy") return legacy();
  std::string known;
  for (const std::string& n : physics_profile_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown physics profile '" + std::string(name) +
                              "' (known: " + known + ")");
}

}  // namespace vsss::sim

#include "sim/physics_jitter.h"

#include <fmt/core.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace vsss::sim {

PhysicsJitter PhysicsJitter::draw(double scale, std::uint64_t match_seed) {
  if (!(scale >= 0.0 && scale <= kMaxScale))
    throw std::invalid_argument(
        fmt::format("physics jitter scale {} is not within 0..{}", scale, kMaxScale));
  PhysicsJitter j;
  if (scale == 0.0) return j;
  // A stream of its own (the vision noise mixes the match seed differently), and raw 64-bit draws
  // turned into doubles by hand: std::mt19937_64 is exactly specified by the standard, its
  // distributions are not.
  std::mt19937_64 rng(match_seed ^ 0x7068797369637321ull);  // "physics!"
  const auto symmetric = [&] {                              // uniform in [-1, 1)
    return 2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1.0;
  };
  j.motor = 1.0 + kMotorRange * scale * symmetric();
  j.braking = 1.0 + kBrakingRange * scale * symmetric();
  j.robot_mass = 1.0 + kRobotMassRange * scale * symmetric();
  j.ball_rolling = 1.0 + kBallRollingRange * scale * symmetric();
  j.ball_restitution = kBallRestitutionRange * scale * symmetric();
  return j;
}

PhysicsSettings PhysicsJitter::applied_to(PhysicsSettings s) const {
  RobotModel& r = s.robot;
  r.drive_accel_mps2 *= motor;
  r.spin_accel_radps2 *= motor;
  r.drive_stiffness_n_per_mps *= motor;
  r.traction_coefficient *= motor;
  r.brake_decel_mps2 *= braking;
  r.mass_kg *= robot_mass;
  s.ball_rolling_decel_mps2 *= ball_rolling;
  s.ball_wall_restitution = std::clamp(s.ball_wall_restitution + ball_restitution, 0.0, 1.0);
  s.ball_wall_rolling_restitution =
      std::clamp(s.ball_wall_rolling_restitution + ball_restitution, 0.0, 1.0);
  return s;
}

std::string PhysicsJitter::to_string() const {
  return fmt::format(
      "motor={:.4f} braking={:.4f} robot_mass={:.4f} ball_rolling={:.4f} "
      "ball_restitution={:+.4f}",
      motor, braking, robot_mass, ball_rolling, ball_restitution);
}

}  // namespace vsss::sim

// Per-match variation of the physics, so that a strategy is not tuned to one exact simulator: the
// robots' motors and braking, their mass, the ball's rolling resistance and bounce, each drawn
// once per match from its seed (the same seed, the same draw, on every platform). Scale 0 is no
// variation; scale 1 draws each within the ranges below; the draw is recorded in the match log.
#pragma once
#include <cstdint>
#include <string>

#include "sim/physics_settings.h"

namespace vsss::sim {

struct PhysicsJitter {
  // At scale 1, each factor is uniform within 1 +- its range, the restitution shift within +-it.
  // Motor: FIRASim's acceleration is one number, a real robot's varies with battery and wear.
  static constexpr double kMotorRange = 0.15;
  static constexpr double kBrakingRange = 0.20;  // floors differ in grip
  static constexpr double kRobotMassRange = 0.15;
  static constexpr double kBallRollingRange = 0.15;  // carpets differ
  static constexpr double kBallRestitutionRange = 0.10;
  static constexpr double kMaxScale = 4.0;  // beyond it a factor could reach zero

  // Factors on the profile's values (1 = unchanged) and a shift of the wall restitutions.
  double motor = 1.0;         // drive_accel_mps2, spin_accel_radps2 (legacy: stiffness, traction)
  double braking = 1.0;       // brake_decel_mps2 (the legacy drive has no braking of its own)
  double robot_mass = 1.0;    // mass_kg
  double ball_rolling = 1.0;  // ball_rolling_decel_mps2
  double ball_restitution = 0.0;  // added to both ball-wall restitutions, kept within [0, 1]

  // The draw for a match. `scale` in [0, kMaxScale], else std::invalid_argument.
  static PhysicsJitter draw(double scale, std::uint64_t match_seed);
  PhysicsSettings applied_to(PhysicsSettings settings) const;
  // "motor=1.0312 braking=0.9127 robot_mass=1.0455 ball_rolling=0.8893 ball_restitution=+0.0412"
  std::string to_string() const;
};

}  // namespace vsss::sim

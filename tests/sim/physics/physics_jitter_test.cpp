// The per-match physics jitter: none at scale 0, the same draw for the same seed, within the
// documented ranges, and applied to the fields it names (sim/match/ checks that the log records
// it).
#include "sim/physics_jitter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/physics_profile.h"

namespace vsss::sim {
namespace {

TEST(PhysicsJitter, ScaleZeroChangesNothing) {
  const PhysicsJitter j = PhysicsJitter::draw(0.0, 42);
  EXPECT_EQ(j.motor, 1.0);
  EXPECT_EQ(j.ball_restitution, 0.0);
  const PhysicsSettings s = j.applied_to(PhysicsSettings{});
  EXPECT_EQ(s.robot.drive_accel_mps2, PhysicsSettings{}.robot.drive_accel_mps2);
  EXPECT_EQ(s.ball_wall_restitution, PhysicsSettings{}.ball_wall_restitution);
}

TEST(PhysicsJitter, TheSameSeedDrawsTheSameAndAnotherSeedAnother) {
  const PhysicsJitter a = PhysicsJitter::draw(1.0, 7), b = PhysicsJitter::draw(1.0, 7);
  EXPECT_EQ(a.to_string(), b.to_string());
  EXPECT_NE(a.to_string(), PhysicsJitter::draw(1.0, 8).to_string());
  // Pinned: match logs record these, and the same seed must draw them on every platform
  // (std::mt19937_64 is specified exactly, and the doubles are made from its raw bits).
  EXPECT_EQ(PhysicsJitter::draw(1.0, 1).to_string(),
            "motor=1.0869 braking=1.0637 robot_mass=0.8588 ball_rolling=1.0300 "
            "ball_restitution=-0.0977");
}

TEST(PhysicsJitter, DrawsStayWithinTheirRangesAndUseThem) {
  double widest_motor = 0.0, widest_restitution = 0.0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const PhysicsJitter j = PhysicsJitter::draw(1.0, seed);
    ASSERT_LE(std::abs(j.motor - 1.0), PhysicsJitter::kMotorRange);
    ASSERT_LE(std::abs(j.braking - 1.0), PhysicsJitter::kBrakingRange);
    ASSERT_LE(std::abs(j.robot_mass - 1.0), PhysicsJitter::kRobotMassRange);
    ASSERT_LE(std::abs(j.ball_rolling - 1.0), PhysicsJitter::kBallRollingRange);
    ASSERT_LE(std::abs(j.ball_restitution), PhysicsJitter::kBallRestitutionRange);
    widest_motor = std::max(widest_motor, std::abs(j.motor - 1.0));
    widest_restitution = std::max(widest_restitution, std::abs(j.ball_restitution));
  }
  EXPECT_GT(widest_motor, 0.14);
  EXPECT_GT(widest_restitution, 0.09);
  // Half the scale, half the spread.
  for (std::uint64_t seed = 0; seed < 200; ++seed)
    ASSERT_LE(std::abs(PhysicsJitter::draw(0.5, seed).braking - 1.0),
              0.5 * PhysicsJitter::kBrakingRange);
}

TEST(PhysicsJitter, AppliesToTheFieldsItNames) {
  PhysicsJitter j;
  j.motor = 1.1;
  j.braking = 0.8;
  j.robot_mass = 1.05;
  j.ball_rolling = 0.9;
  j.ball_restitution = -0.6;  // clamped at 0
  const PhysicsSettings base, s = j.applied_to(base);
  EXPECT_DOUBLE_EQ(s.robot.drive_accel_mps2, 1.1 * base.robot.drive_accel_mps2);
  EXPECT_DOUBLE_EQ(s.robot.spin_accel_radps2, 1.1 * base.robot.spin_accel_radps2);
  EXPECT_DOUBLE_EQ(s.robot.brake_decel_mps2, 0.8 * base.robot.brake_decel_mps2);
  EXPECT_DOUBLE_EQ(s.robot.mass_kg, 1.05 * base.robot.mass_kg);
  EXPECT_DOUBLE_EQ(s.ball_rolling_decel_mps2, 0.9 * base.ball_rolling_decel_mps2);
  EXPECT_EQ(s.ball_wall_restitution, 0.0);
  EXPECT_EQ(s.ball_wall_rolling_restitution, 0.0);
  // The legacy drive's motor is its stiffness and traction.
  const PhysicsSettings legacy = j.applied_to(physics_profile("legacy"));
  EXPECT_DOUBLE_EQ(legacy.robot.drive_stiffness_n_per_mps,
                   1.1 * physics_profile("legacy").robot.drive_stiffness_n_per_mps);
}

TEST(PhysicsJitter, AScaleOutOfRangeIsAnError) {
  EXPECT_THROW(PhysicsJitter::draw(-0.1, 1), std::invalid_argument);
  EXPECT_THROW(PhysicsJitter::draw(PhysicsJitter::kMaxScale + 0.5, 1), std::invalid_argument);
  EXPECT_THROW(PhysicsJitter::draw(std::nan(""), 1), std::invalid_argument);
}

}  // namespace
}  // namespace vsss::sim

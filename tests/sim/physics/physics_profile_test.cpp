// The named physics profiles: "firasim" is the default PhysicsSettings, "legacy" the model before
// the calibration, anything else an error that names them.
#include "sim/physics_profile.h"

#include <gtest/gtest.h>

namespace vsss::sim {
namespace {

TEST(PhysicsProfile, FirasimIsTheDefault) {
  const PhysicsSettings firasim = physics_profile("firasim"), plain;
  EXPECT_EQ(firasim.robot.drive, plain.robot.drive);
  EXPECT_EQ(firasim.robot.drive, DriveModel::kWheelServo);
  EXPECT_EQ(firasim.command_delay_frames, 1);
  EXPECT_EQ(firasim.ball_rolling_decel_mps2, plain.ball_rolling_decel_mps2);
}

TEST(PhysicsProfile, LegacyIsTheModelBeforeTheCalibration) {
  const PhysicsSettings legacy = physics_profile("legacy");
  EXPECT_EQ(legacy.robot.drive, DriveModel::kStiffnessAndLoss);
  EXPECT_EQ(legacy.command_delay_frames, 0);
  EXPECT_EQ(legacy.ball_rolling_decel_mps2, 0.30);
  EXPECT_EQ(legacy.ball_wall_restitution, 0.60);
  EXPECT_EQ(legacy.robot.mass_kg, 0.20);
}

TEST(PhysicsProfile, UnknownNameNamesTheKnownOnes) {
  EXPECT_EQ(physics_profile_names(), (std::vector<std::string>{"firasim", "legacy"}));
  try {
    physics_profile("FIRASim");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown physics profile 'FIRASim' (known: firasim, legacy)");
  }
}

}  // namespace
}  // namespace vsss::sim

// strategy.json's "world" section: the shipped numbers reach the world model, and every bad value
// is refused with its key named, all of them at once (like the other sections).
#include <gtest/gtest.h>

#include <string>

#include "core/config_error.h"
#include "core/team/team_config.h"
#include "tests/support/config_overrides.h"

namespace vsss {
namespace {

using test::config_error_of;
using test::shipped_config_files;

TEST(WorldConfig, TheShippedNumbersReachTheWorldModel) {
  const TeamConfig c = team_config_from_files(shipped_config_files(), "config");
  const WorldModelSettings defaults;
  EXPECT_EQ(c.world.ball_decel_mps2, 0.0756);  // FIRASim's rolling deceleration
  EXPECT_EQ(c.world.ball_wall_restitution, 0.3);
  EXPECT_EQ(c.world.filter_memory_frames, defaults.filter_memory_frames);
  EXPECT_EQ(c.world.confirm_frames, defaults.confirm_frames);
  EXPECT_EQ(c.world.ball_gate_chi2, defaults.ball_gate_chi2);
  EXPECT_EQ(c.world.robot_position_sigma_m, defaults.robot_position_sigma_m);
  // The drive geometry comes from the control section.
  EXPECT_EQ(c.world.wheel_radius_m, c.control.wheel_radius_m);
  EXPECT_EQ(c.world.half_track_m, c.control.half_track_m);
  const TeamConfig later = team_config_from_files(
      [] {
        ConfigFiles f = shipped_config_files();
        apply_override(f, "world.vision_latency_frames=2");
        apply_override(f, "world.command_delay_frames=2");
        apply_override(f, "world.estimate_delay=false");
        return f;
      }(),
      "config");
  EXPECT_EQ(later.world.horizon_frames(), 4);
  EXPECT_EQ(later.world.memory_frames(), 64);
  // The shipped configuration measures the delay: its memory is the estimate's window and runs
  // (core/world/delay_estimator.h), longer than a filter's.
  EXPECT_TRUE(c.world.delay.estimate);
  EXPECT_EQ(c.world.delay.lead_frames, 1);
  EXPECT_EQ(c.world.memory_frames(), DelayEstimator::memory_frames(c.world.delay));
  EXPECT_GT(c.world.memory_frames(), c.world.filter_memory_frames + c.world.horizon_frames());
}

TEST(WorldConfig, EveryBadValueIsNamed) {
  const std::string e = config_error_of(
      {"world.ball_position_sigma_m=-0.002", "world.robot_gate_chi2=0", "world.confirm_frames=0",
       "world.vision_latency_frames=40", "world.ball_wall_restitution=1.5",
       "world.ball_decel_mps2=-1", "world.filter_memory_frames=\"sixty\"", "world.ball_gate=3"});
  for (const char* key :
       {"world.ball_position_sigma_m must be a number > 0 and <= 1 m (is -0.002)",
        "world.robot_gate_chi2 must be a number > 0", "world.confirm_frames must be an integer",
        "world.vision_latency_frames must be an integer from 0 to 15 frames (is 40)",
        "world.ball_wall_restitution must be a number from 0 to 1",
        "world.ball_decel_mps2 must be a number from 0 to 10 m/s^2 (is -1)",
        "world.filter_memory_frames must be an integer from 10 to 3600 frames (expected an "
        "integer)",
        "unknown key \"world.ball_gate\""})
    EXPECT_NE(e.find(key), std::string::npos) << key << "\nin:\n" << e;
  EXPECT_NE(config_error_of({"world.vision_latency_frames=10", "world.command_delay_frames=10"})
                .find("must be at most 15"),
            std::string::npos);
  // The key of the filter these replaced still loads (older logs carry it).
  EXPECT_EQ(config_error_of({"world.velocity_smoothing=0.5"}), "");
}

}  // namespace
}  // namespace vsss

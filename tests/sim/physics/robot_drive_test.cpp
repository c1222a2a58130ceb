// The differential drive of the default ("firasim") profile against FIRASim's measured figures
// (tests/data/firasim-calibration/README.md), at our own 60 Hz frames: exact steady speeds, the
// constant 1.26 m/s^2 acceleration, braking much harder than that, FIRASim's turn rates in place
// and in arcs, the command's one-frame delay, no sideways sliding in a turn, and walls.
// tests/sim/calibration/ replays the recorded trials themselves at FIRASim's 16 ms frames.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"
#include "tests/sim/physics/physics_scenarios.h"

namespace vsss::sim {
namespace {

using test::kFrameS;
using test::run_frames;

class RobotDrive : public ::testing::Test {
 protected:
  RobotDrive() : world_(FieldGeometry::division_b(), PhysicsSettings{}) {
    test::park_other_robots(world_);
  }
  BodyState blue0() const { return world_.robot(TeamColor::Blue, 0); }
  double forward_speed() const {
    const BodyState s = blue0();
    return s.velocity_mps.dot(s.pose.forward());
  }
  // The turn rate over `frames` more frames, from the wrapped headings.
  double mean_turn_rate(int frames) {
    double turned = 0.0, previous = blue0().pose.heading_rad;
    for (int i = 0; i < frames; ++i) {
      world_.step();
      turned += angle_difference_rad(blue0().pose.heading_rad, previous);
      previous = blue0().pose.heading_rad;
    }
    return turned / (frames * kFrameS);
  }
  PhysicsWorld world_;
};

TEST_F(RobotDrive, SettlesAtExactlyTheWheelSpeed) {
  for (const double wheel_radps : {10.0, 30.0, 50.0}) {
    world_.place_robot(TeamColor::Blue, 0, Pose{{-0.79, 0.0}, 0.0});
    world_.set_command(TeamColor::Blue, 0, {wheel_radps, wheel_radps});
    run_frames(world_, 60);  // 1 s: at 1.26 m/s^2 even 1 m/s is reached in 0.8 s
    const double x0 = blue0().pose.position_m.x;
    run_frames(world_, 15);
    const double mean_speed = (blue0().pose.position_m.x - x0) / (15 * kFrameS);
    // FIRASim: exactly wheel speed x 0.020 m, no loss (A02, A04, A06).
    EXPECT_NEAR(mean_speed, wheel_radps * 0.020, 1e-3) << wheel_radps;
    EXPECT_NEAR(forward_speed(), wheel_radps * 0.020, 1e-6) << wheel_radps;  // steady
    EXPECT_NEAR(blue0().pose.position_m.y, 0.0, 1e-6);
    EXPECT_NEAR(blue0().pose.heading_rad, 0.0, 1e-6);
    world_.set_command(TeamColor::Blue, 0, {0.0, 0.0});
    run_frames(world_, 60);
  }
}

TEST_F(RobotDrive, BackwardsIsTheMirrorOfForwards) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.65, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {-30.0, -30.0});
  run_frames(world_, 60);
  EXPECT_NEAR(forward_speed(), -0.600, 1e-6);
}

// The same acceleration whatever the command and whatever the frame length: the model is forces,
// not frames (FIRASim steps 16 ms frames, we 1/60 s).
TEST_F(RobotDrive, AcceleratesAtTheSameRateWhateverTheCommandAndFrame) {
  for (const double frame_s : {1.0 / 60.0, 0.016}) {
    for (const double wheel_radps : {20.0, 50.0, 70.0}) {
      PhysicsSettings s;
      s.frame_dt_s = frame_s;
      PhysicsWorld world(FieldGeometry::division_b(), s);
      test::park_other_robots(world);
      world.place_robot(TeamColor::Blue, 0, Pose{{-0.79, 0.0}, 0.0});
      world.set_command(TeamColor::Blue, 0, {wheel_radps, wheel_radps});
      run_frames(world, 3);
      const double v3 = world.robot(TeamColor::Blue, 0).velocity_mps.x;
      run_frames(world, 10);
      const double v13 = world.robot(TeamColor::Blue, 0).velocity_mps.x;
      EXPECT_NEAR((v13 - v3) / (10 * frame_s), 1.26, 0.01) << wheel_radps << " at " << frame_s;
    }
  }
}

TEST_F(RobotDrive, ACommandFirstMovesTheWheelsOneFrameLater) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.6, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  world_.step();
  EXPECT_EQ(forward_speed(), 0.0);  // still the command before
  world_.step();
  EXPECT_NEAR(forward_speed(), 1.26 * kFrameS, 1e-3);
  // Without the delay it moves in the step it was set before.
  PhysicsSettings s;
  s.command_delay_frames = 0;
  PhysicsWorld world(FieldGeometry::division_b(), s);
  world.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  world.step();
  EXPECT_GT(world.robot(TeamColor::Blue, 0).velocity_mps.norm(), 0.01);
}

TEST_F(RobotDrive, BrakesFarHarderThanItAcceleratesAndStays) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.6, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 60);
  world_.set_command(TeamColor::Blue, 0, {0.0, 0.0});
  const double x0 = blue0().pose.position_m.x;
  run_frames(world_, 2);  // one frame still driven, one braking
  EXPECT_NEAR(forward_speed(), 0.6 - world_.settings().robot.brake_decel_mps2 * kFrameS, 0.01);
  run_frames(world_, 10);
  EXPECT_EQ(forward_speed(), 0.0);
  // FIRASim brakes from 0.6 m/s in 0.028 m once its motors switch (A04).
  const double braked = blue0().pose.position_m.x - x0 - 0.6 * kFrameS;
  EXPECT_NEAR(braked, 0.031, 0.004);
  const Vec2 stopped = blue0().pose.position_m;
  run_frames(world_, 60);
  EXPECT_EQ(blue0().pose.position_m, stopped);
}

TEST_F(RobotDrive, TurnsInPlaceAtFirasimsRates) {
  // FIRASim: 4.71, 14.12 and 26.57 rad/s (A09..A11), where kinematics says 5, 15 and 25.
  const std::pair<double, double> cases[] = {{10.0, 4.71}, {30.0, 14.12}, {50.0, 26.57}};
  for (const auto& [wheel_radps, rate] : cases) {
    world_.place_robot(TeamColor::Blue, 0, Pose{{0.0, 0.0}, 0.3});
    world_.set_command(TeamColor::Blue, 0, {-wheel_radps, wheel_radps});
    run_frames(world_, 30);
    EXPECT_NEAR(mean_turn_rate(30), rate, 0.02 * rate) << wheel_radps;
    EXPECT_LT(distance(blue0().pose.position_m, {0.0, 0.0}), 1e-6);       // in place
    world_.set_command(TeamColor::Blue, 0, {wheel_radps, -wheel_radps});  // the mirror
    run_frames(world_, 40);
    EXPECT_NEAR(blue0().angular_velocity_radps, -rate, 0.02 * rate) << wheel_radps;
    world_.set_command(TeamColor::Blue, 0, {0.0, 0.0});
    run_frames(world_, 30);
  }
}

TEST_F(RobotDrive, ArcsTurnAtTheIdealRateThreePercentSlowAndNeverSlide) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.0, -0.2}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, 30.0});
  run_frames(world_, 45);
  // FIRASim (A12): 5.00 rad/s, 0.388 m/s where kinematics says 0.400.
  EXPECT_NEAR(blue0().angular_velocity_radps, 5.00, 0.02);
  EXPECT_NEAR(forward_speed(), 0.388, 0.003);
  // It moves along its heading: no sideways slide at 1.9 m/s^2 centripetal.
  double sideways = 0.0;
  for (int i = 0; i < 30; ++i) {
    const Pose before = blue0().pose;
    world_.step();
    const Pose after = blue0().pose;
    const double mid_heading =
        before.heading_rad + angle_difference_rad(after.heading_rad, before.heading_rad) / 2.0;
    sideways += (after.position_m - before.position_m)
                    .dot(Vec2::from_polar(1.0, mid_heading).perpendicular());
  }
  EXPECT_LT(std::abs(sideways), 1e-4);
}

TEST_F(RobotDrive, AnArcKeepsTurningWhileItBrakes) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.0, -0.2}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, 30.0});
  run_frames(world_, 60);
  world_.set_command(TeamColor::Blue, 0, {0.0, 0.0});
  const double turned = mean_turn_rate(30) * 30 * kFrameS;
  EXPECT_NEAR(turned, 0.59, 0.08);  // FIRASim A12: 0.589 rad
  EXPECT_EQ(forward_speed(), 0.0);
  EXPECT_EQ(blue0().angular_velocity_radps, 0.0);
}

TEST_F(RobotDrive, CommandPersistsUntilChanged) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.6, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, 10.0});
  run_frames(world_, 120);
  EXPECT_EQ(world_.command(TeamColor::Blue, 0), (WheelCommand{10.0, 10.0}));
  EXPECT_NEAR(forward_speed(), 0.2, 1e-6);
}

// A ball hitting a standing robot's side at 2 m/s, aimed at its centre: the robot stays on its
// heading line (its wheels' sideways grip stops the little the ball gives it at once).
TEST_F(RobotDrive, SideImpactDoesNotPushTheRobotOffItsHeadingLine) {
  const test::SideImpact r = test::side_impact_on_a_standing_robot(world_);
  EXPECT_TRUE(r.hit) << "the ball never bounced off the robot";
  EXPECT_LT(r.worst_off_line_m, 0.001);
  EXPECT_NEAR(r.heading_rad, r.start_heading_rad, 1e-3);
  std::printf("side impact on a standing robot: %.2e m off the heading line\n", r.worst_off_line_m);
}

// Driving, and hit off-centre so that it also turns: whatever the heading becomes, the robot
// moves along it, but for the millimetre its grip lets it slide.
TEST_F(RobotDrive, HitWhileDrivingTurnsTheRobotButHardlySlidesIt) {
  const test::DrivingHit r = test::hit_while_driving(world_);
  EXPECT_GT(std::abs(r.turned_rad), 0.01) << "the hit was meant to turn the robot";
  EXPECT_LT(r.sideways_m, 0.002);
  EXPECT_NEAR(r.forward_mps, 0.2, 0.005);  // and drives on at its steady speed
  std::printf("hit while driving: turned %.3f rad, slid %.2e m sideways in all\n", r.turned_rad,
              r.sideways_m);
}

TEST_F(RobotDrive, WallStopsTheRobotDeadAtItsFace) {
  const double face_gap = test::face_gap_pushing_a_wall(world_);
  EXPECT_LT(std::abs(face_gap), 0.001);  // within a millimetre of the wall, either way
  EXPECT_LT(blue0().velocity_mps.norm(), 1e-3);
  std::printf("robot face to wall while pushing: %.2e m\n", face_gap);
}

// FIRASim (E2): into the wall at 45 degrees, the robot turns flush within about 0.13 s and stays
// there, pushing, without sliding along the wall.
TEST_F(RobotDrive, AngledIntoAWallTurnsFlushAndStays) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.3, 0.3}, std::numbers::pi / 4.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 90);
  EXPECT_NEAR(blue0().pose.heading_rad, std::numbers::pi / 2.0, 0.01);
  const Vec2 flush = blue0().pose.position_m;
  run_frames(world_, 30);
  EXPECT_LT(distance(blue0().pose.position_m, flush), 1e-4);
  EXPECT_NEAR(flush.x, 0.01, 0.005);
}

TEST_F(RobotDrive, UnknownRobotIsRejected) {
  EXPECT_THROW(world_.set_command(TeamColor::Blue, 3, {}), std::out_of_range);
  EXPECT_THROW(world_.robot(TeamColor::None, 0), std::out_of_range);
  EXPECT_THROW(world_.place_robot(TeamColor::Yellow, -1, Pose{}), std::out_of_range);
}

TEST_F(RobotDrive, NonFiniteCommandCountsAsZero) {
  world_.set_command(TeamColor::Blue, 0, {std::nan(""), 10.0});
  EXPECT_EQ(world_.command(TeamColor::Blue, 0), (WheelCommand{0.0, 10.0}));
}

TEST(PhysicsSettingsCheck, NegativeCommandDelayIsRejected) {
  PhysicsSettings s;
  s.command_delay_frames = -1;
  EXPECT_THROW(PhysicsWorld(FieldGeometry::division_b(), s), std::invalid_argument);
}

}  // namespace
}  // namespace vsss::sim

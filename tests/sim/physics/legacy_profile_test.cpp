// The "legacy" physics profile: the simulator as it was before the FIRASim calibration, with the
// figures its tests pinned then (its drive was tuned to rough FIRASim figures: 10 rad/s on both
// wheels settles at 0.20 m/s, 30 rad/s at about 0.50 m/s, -10/+10 rad/s turns in place at about
// 4.7 rad/s; the ball rolls to a stop at 0.30 m/s^2 and bounces off walls with 0.6), and its
// whole state, bit for bit. Kept so that older results can be reproduced.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"
#include "sim/physics_profile.h"
#include "tests/sim/physics/physics_scenarios.h"

namespace vsss::sim {
namespace {

using test::kFrameS;
using test::run_frames;

class LegacyDrive : public ::testing::Test {
 protected:
  LegacyDrive() : world_(FieldGeometry::division_b(), physics_profile("legacy")) {
    test::park_other_robots(world_);
  }
  BodyState blue0() const { return world_.robot(TeamColor::Blue, 0); }
  double forward_speed() const {
    const BodyState s = blue0();
    return s.velocity_mps.dot(s.pose.forward());
  }
  PhysicsWorld world_;
};

TEST_F(LegacyDrive, TenRadPerSecondSettlesAtTwentyCentimetresPerSecond) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.65, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, 10.0});
  run_frames(world_, 60);  // 1 s: long settled
  const double x0 = blue0().pose.position_m.x;
  run_frames(world_, 60);
  const double mean_speed = (blue0().pose.position_m.x - x0) / (60 * kFrameS);
  EXPECT_NEAR(mean_speed, 0.20, 0.02);
  EXPECT_NEAR(forward_speed(), mean_speed, 1e-3);  // steady, not oscillating
  EXPECT_NEAR(blue0().pose.position_m.y, 0.0, 1e-4);
  EXPECT_NEAR(blue0().pose.heading_rad, 0.0, 1e-4);
  std::printf("10 rad/s both wheels: %.4f m/s\n", mean_speed);
}

TEST_F(LegacyDrive, ThirtyRadPerSecondSettlesNearHalfAMetrePerSecond) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.7, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 90);
  const double x0 = blue0().pose.position_m.x;
  run_frames(world_, 30);
  const double mean_speed = (blue0().pose.position_m.x - x0) / (30 * kFrameS);
  EXPECT_NEAR(mean_speed, 0.50, 0.05);
  std::printf("30 rad/s both wheels: %.4f m/s\n", mean_speed);
}

TEST_F(LegacyDrive, BackwardsIsTheMirrorOfForwards) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.65, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {-10.0, -10.0});
  run_frames(world_, 90);
  EXPECT_NEAR(forward_speed(), -0.1877, 0.005);
}

TEST_F(LegacyDrive, OpposedTenRadPerSecondTurnsInPlaceAtAboutFourPointSeven) {
  const Vec2 start{0.0, 0.0};
  world_.place_robot(TeamColor::Blue, 0, Pose{start, 0.3});
  world_.set_command(TeamColor::Blue, 0, {-10.0, 10.0});  // right wheel forward: counter-clockwise
  run_frames(world_, 60);
  // Integrate the turned angle over one more second from the wrapped headings.
  double turned = 0.0, previous = blue0().pose.heading_rad;
  for (int i = 0; i < 60; ++i) {
    world_.step();
    turned += angle_difference_rad(blue0().pose.heading_rad, previous);
    previous = blue0().pose.heading_rad;
  }
  const double rate = turned / (60 * kFrameS);
  EXPECT_NEAR(rate, 4.7, 0.2);
  EXPECT_NEAR(blue0().angular_velocity_radps, rate, 0.01);
  EXPECT_LT(distance(blue0().pose.position_m, start), 1e-4);  // turned in place: < 0.1 mm drift
  std::printf("-10/+10 rad/s: %.4f rad/s, drift %.2e m\n", rate,
              distance(blue0().pose.position_m, start));
}

TEST_F(LegacyDrive, ClockwiseTurnIsTheMirror) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.0, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, -10.0});
  run_frames(world_, 60);
  EXPECT_NEAR(blue0().angular_velocity_radps, -4.69, 0.05);
}

TEST_F(LegacyDrive, ReachesHalfAMetrePerSecondInATenthToAThirdOfASecond) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.7, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {60.0, 60.0});
  int frames = 0;
  while (forward_speed() < 0.5 && frames < 120) {
    world_.step();
    ++frames;
  }
  const double t = frames * kFrameS;
  EXPECT_GE(t, 0.1);
  EXPECT_LE(t, 0.3);
  std::printf("0 to 0.5 m/s at 60 rad/s: %.3f s\n", t);
}

TEST_F(LegacyDrive, BrakesToAStandstillAndStays) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.6, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 60);
  world_.set_command(TeamColor::Blue, 0, {0.0, 0.0});
  run_frames(world_, 30);  // traction-limited braking from 0.5 m/s takes about 0.15 s
  EXPECT_LT(std::abs(forward_speed()), 1e-3);
  const Vec2 stopped = blue0().pose.position_m;
  run_frames(world_, 60);
  EXPECT_LT(distance(blue0().pose.position_m, stopped), 1e-4);
}

// A ball hitting a standing robot's side at 2 m/s, aimed at its centre: the robot stays on its
// heading line. Only the substep of the impact moves it (Box2D integrates that substep with the
// contact's velocity); the next one drops the sideways velocity.
TEST_F(LegacyDrive, SideImpactDoesNotPushTheRobotOffItsHeadingLine) {
  const test::SideImpact r = test::side_impact_on_a_standing_robot(world_);
  EXPECT_TRUE(r.hit) << "the ball never bounced off the robot";
  EXPECT_LT(r.worst_off_line_m, 0.0025);
  EXPECT_NEAR(r.heading_rad, r.start_heading_rad, 1e-3);
  std::printf("side impact on a standing robot: %.2e m off the heading line\n", r.worst_off_line_m);
}

// Driving, and hit off-centre so that it also turns: whatever the heading becomes, the robot
// moves along it, never sideways (summed frame by frame across its own heading).
TEST_F(LegacyDrive, HitWhileDrivingTurnsTheRobotButNeverSlidesIt) {
  const test::DrivingHit r = test::hit_while_driving(world_);
  EXPECT_GT(std::abs(r.turned_rad), 0.05) << "the hit was meant to turn the robot";
  EXPECT_LT(r.sideways_m, 0.003);
  EXPECT_NEAR(r.forward_mps, 0.1877, 0.005);  // and drives on at its steady speed
  std::printf("hit while driving: turned %.3f rad, slid %.2e m sideways in all\n", r.turned_rad,
              r.sideways_m);
}

TEST_F(LegacyDrive, WallStopsTheRobotAtItsFace) {
  const double face_gap = test::face_gap_pushing_a_wall(world_);
  EXPECT_LT(std::abs(face_gap), 0.001);  // within a millimetre of the wall, either way
  std::printf("robot face to wall while pushing: %.2e m\n", face_gap);
}

class LegacyBall : public ::testing::Test {
 protected:
  LegacyBall() : world_(FieldGeometry::division_b(), physics_profile("legacy")) {
    test::park_other_robots(world_);
    world_.place_robot(TeamColor::Blue, 0, Pose{{-0.3, 0.45}, 0.0});
  }
  PhysicsWorld world_;
};

using test::shoot;

// The goal pockets under this profile: ball_test.cpp (Pockets, both profiles).

TEST_F(LegacyBall, GentleShotStaysInThePocket) {
  EXPECT_EQ(shoot(world_, {0.65, 0.1}, {0.4, 0.0}).first, 1);
  run_frames(world_, 240);
  EXPECT_EQ(world_.ball_in_goal(), 1);  // bounced off the back, rolled to a stop inside
  EXPECT_EQ(world_.ball().velocity_mps, (Vec2{}));
}

TEST_F(LegacyBall, ShotBesideTheGoalBouncesOffTheEndWall) {
  const test::EndWallBounce r = test::bounce_off_the_end_wall(world_);
  EXPECT_FALSE(r.goal);
  ASSERT_LT(r.after_mps, 0.0) << "never bounced";
  // The wall's restitution, less one frame of rolling resistance.
  EXPECT_NEAR(-r.after_mps / r.before_mps, world_.settings().ball_wall_restitution, 0.03);
  EXPECT_NEAR(world_.ball().velocity_mps.y, 0.0, 1e-3);
}

TEST_F(LegacyBall, SlowBallStillBounces) {
  // Meets the top wall at 0.08 m/s: above the 0.05 m/s restitution threshold, below the 0.1 m/s
  // that Box2D's default would give at this scale.
  world_.place_ball({0.0, 0.65 - 0.0215 - 0.001}, {0.0, 0.085});
  run_frames(world_, 3);
  EXPECT_LT(world_.ball().velocity_mps.y, -0.03);
}

TEST_F(LegacyBall, RollsToAStopAtTheConfiguredDeceleration) {
  const double v0 = 0.5, decel = world_.settings().ball_rolling_decel_mps2;
  world_.place_ball({-0.4, 0.2}, {v0, 0.0});
  run_frames(world_, 30);  // 0.5 s
  EXPECT_NEAR(world_.ball().velocity_mps.x, v0 - decel * 0.5, 0.005);
  run_frames(world_, 120);
  EXPECT_EQ(world_.ball().velocity_mps.x, 0.0);  // exactly at rest, not creeping
  const double rolled = world_.ball().pose.position_m.x + 0.4;
  EXPECT_NEAR(rolled, v0 * v0 / (2.0 * decel), 0.01);
  EXPECT_NEAR(world_.ball().pose.position_m.y, 0.2, 1e-6);
}

TEST_F(LegacyBall, BouncesOffARobotAndPushesIt) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.2, 0.2}, 0.0});  // facing the ball's path
  world_.place_ball({-0.1, 0.2}, {1.5, 0.0});
  run_frames(world_, 30);
  EXPECT_LT(world_.ball().velocity_mps.x, -0.1);                       // came back
  EXPECT_GT(world_.robot(TeamColor::Blue, 0).pose.position_m.x, 0.2);  // took some momentum
}

// The determinism test's scenario (seed 7, 3000 frames, tests/sim/physics/determinism_test.cpp)
// with the legacy profile hashes to what the simulator before the calibration printed for it
// (commit d932346, g++ 12 on Debian 12, x86-64): the profile is that simulator, bit for bit.
// Another compiler or maths library may round differently; then re-pin from that commit's
// build on the new platform, and say so in the commit message.
TEST(LegacyProfile, IsTheSimulatorBeforeTheCalibrationBitForBit) {
  PhysicsWorld world(FieldGeometry::division_b(), physics_profile("legacy"));
  std::uint64_t mixed = 0;
  test::random_scenario(world, 7, 3000, [&](int frame) {
    if (frame % 500 == 0) mixed = mixed * 31 + world.state_hash();
  });
  EXPECT_EQ(mixed * 31 + world.state_hash(), 0xf96ed60ea8901d67ull);
}

}  // namespace
}  // namespace vsss::sim

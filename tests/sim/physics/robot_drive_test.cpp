// The differential drive against FIRASim's measured figures (docs/protocols.md):
// 10 rad/s on both wheels settles at 0.20 m/s, 30 rad/s at about 0.50 m/s, -10/+10 rad/s turns in
// place at about 4.7 rad/s; plus the acceleration and the absence of sideways sliding.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"
#include "tests/sim/physics/physics_test_support.h"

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
  PhysicsWorld world_;
};

TEST_F(RobotDrive, TenRadPerSecondSettlesAtTwentyCentimetresPerSecond) {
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

TEST_F(RobotDrive, ThirtyRadPerSecondSettlesNearHalfAMetrePerSecond) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.7, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 90);
  const double x0 = blue0().pose.position_m.x;
  run_frames(world_, 30);
  const double mean_speed = (blue0().pose.position_m.x - x0) / (30 * kFrameS);
  EXPECT_NEAR(mean_speed, 0.50, 0.05);
  std::printf("30 rad/s both wheels: %.4f m/s\n", mean_speed);
}

TEST_F(RobotDrive, BackwardsIsTheMirrorOfForwards) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.65, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {-10.0, -10.0});
  run_frames(world_, 90);
  EXPECT_NEAR(forward_speed(), -0.1877, 0.005);
}

TEST_F(RobotDrive, OpposedTenRadPerSecondTurnsInPlaceAtAboutFourPointSeven) {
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

TEST_F(RobotDrive, ClockwiseTurnIsTheMirror) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.0, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, -10.0});
  run_frames(world_, 60);
  EXPECT_NEAR(blue0().angular_velocity_radps, -4.69, 0.05);
}

TEST_F(RobotDrive, ReachesHalfAMetrePerSecondInATenthToAThirdOfASecond) {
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

TEST_F(RobotDrive, BrakesToAStandstillAndStays) {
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

TEST_F(RobotDrive, CommandPersistsUntilChanged) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.6, 0.0}, 0.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, 10.0});
  run_frames(world_, 120);
  EXPECT_EQ(world_.command(TeamColor::Blue, 0), (WheelCommand{10.0, 10.0}));
  EXPECT_GT(forward_speed(), 0.18);
}

// A ball hitting a standing robot's side at 2 m/s, aimed at its centre: the robot stays on its
// heading line. Only the substep of the impact moves it (Box2D integrates that substep with the
// contact's velocity); the next one drops the sideways velocity.
TEST_F(RobotDrive, SideImpactDoesNotPushTheRobotOffItsHeadingLine) {
  const double heading = std::numbers::pi / 4.0;
  const Vec2 start{-0.2, -0.2};
  world_.place_robot(TeamColor::Blue, 0, Pose{start, heading});
  const Vec2 left = Pose{start, heading}.forward().perpendicular();
  world_.place_ball(start + left * 0.2, left * -2.0);
  double worst_off_line = 0.0;
  bool hit = false;
  for (int i = 0; i < 40; ++i) {
    world_.step();
    worst_off_line =
        std::max(worst_off_line, std::abs((blue0().pose.position_m - start).dot(left)));
    hit = hit || world_.ball().velocity_mps.dot(left) > 0.0;
  }
  EXPECT_TRUE(hit) << "the ball never bounced off the robot";
  EXPECT_LT(worst_off_line, 0.0025);
  EXPECT_NEAR(blue0().pose.heading_rad, heading, 1e-3);
  std::printf("side impact on a standing robot: %.2e m off the heading line\n", worst_off_line);
}

// Driving, and hit off-centre so that it also turns: whatever the heading becomes, the robot
// moves along it, never sideways (summed frame by frame across its own heading).
TEST_F(RobotDrive, HitWhileDrivingTurnsTheRobotButNeverSlidesIt) {
  const Vec2 start{-0.2, -0.2};
  world_.place_robot(TeamColor::Blue, 0, Pose{start, std::numbers::pi / 4.0});
  world_.set_command(TeamColor::Blue, 0, {10.0, 10.0});
  const Pose p0 = blue0().pose;
  const Vec2 left = p0.forward().perpendicular();
  world_.place_ball(start + p0.forward() * 0.02 + left * 0.2, left * -2.0);
  double sideways = 0.0;
  for (int i = 0; i < 40; ++i) {
    const Pose before = blue0().pose;
    world_.step();
    const Pose after = blue0().pose;
    const double mid_heading =
        before.heading_rad + angle_difference_rad(after.heading_rad, before.heading_rad) / 2.0;
    sideways += std::abs((after.position_m - before.position_m)
                             .dot(Vec2::from_polar(1.0, mid_heading).perpendicular()));
  }
  EXPECT_GT(std::abs(angle_difference_rad(blue0().pose.heading_rad, p0.heading_rad)), 0.05)
      << "the hit was meant to turn the robot";
  EXPECT_LT(sideways, 0.003);
  EXPECT_NEAR(forward_speed(), 0.1877, 0.005);  // and drives on at its steady speed
  std::printf("hit while driving: turned %.3f rad, slid %.2e m sideways in all\n",
              angle_difference_rad(blue0().pose.heading_rad, p0.heading_rad), sideways);
}

TEST_F(RobotDrive, WallStopsTheRobotAtItsFace) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.0, 0.3}, std::numbers::pi / 2.0});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 120);
  const double face_gap = world_.field().half_width_m() -
                          (blue0().pose.position_m.y + world_.settings().robot.size_m / 2);
  EXPECT_LT(std::abs(face_gap), 0.001);  // within a millimetre of the wall, either way
  std::printf("robot face to wall while pushing: %.2e m\n", face_gap);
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

}  // namespace
}  // namespace vsss::sim

// The ball of the default ("firasim") profile: goals, FIRASim's rolling resistance and stop,
// its two-stage wall bounce (slow ones too) and bounces off robots. legacy_profile_test.cpp has
// the figures of the model before the calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "sim/physics_profile.h"
#include "tests/sim/physics/physics_scenarios.h"

namespace vsss::sim {
namespace {

using test::run_frames;

class Ball : public ::testing::Test {
 protected:
  Ball() : world_(FieldGeometry::division_b(), PhysicsSettings{}) {
    test::park_other_robots(world_);
    world_.place_robot(TeamColor::Blue, 0, Pose{{-0.3, 0.45}, 0.0});
  }
  PhysicsWorld world_;
};

using test::shoot;

// The goal pockets, under each profile: a shot ends in the pocket it was aimed at; the pocket's
// back wall returns a hard one, so that it is in for a few frames only and a referee must look at
// every frame.
class Pockets : public ::testing::TestWithParam<std::string> {
 protected:
  Pockets() : world_(FieldGeometry::division_b(), physics_profile(GetParam())) {
    test::park_other_robots(world_);
    world_.place_robot(TeamColor::Blue, 0, Pose{{-0.3, 0.45}, 0.0});
  }
  PhysicsWorld world_;
};

TEST_P(Pockets, ShotAtTheRightGoalEndsInTheRightPocket) {
  const auto [goal, frames] = shoot(world_, {0.3, 0.05}, {2.0, -0.1});
  EXPECT_EQ(goal, 1);
  EXPECT_GT(world_.ball().pose.position_m.x, 0.75 + 0.0215);
  // 0.47 m to cross at about 2 m/s: a quarter of a second.
  EXPECT_NEAR(frames / 60.0, 0.24, 0.03);
  int frames_inside = 1;
  while (world_.ball_in_goal() == 1 && frames_inside < 60) {
    world_.step();
    ++frames_inside;
  }
  EXPECT_GE(frames_inside, 3);
  EXPECT_LT(world_.ball().velocity_mps.x, 0.0);
}

TEST_P(Pockets, ShotAtTheLeftGoalEndsInTheLeftPocket) {
  EXPECT_EQ(shoot(world_, {-0.3, -0.05}, {-2.0, 0.0}).first, -1);
  EXPECT_LT(world_.ball().pose.position_m.x, -0.75 - 0.0215);
}

INSTANTIATE_TEST_SUITE_P(Profiles, Pockets, ::testing::Values("firasim", "legacy"));

TEST_F(Ball, GentleShotStaysInThePocket) {
  EXPECT_EQ(shoot(world_, {0.65, 0.1}, {0.3, 0.0}).first, 1);
  run_frames(world_, 240);
  EXPECT_EQ(world_.ball_in_goal(), 1);  // bounced off the back, rolled to a stop inside
  EXPECT_EQ(world_.ball().velocity_mps, (Vec2{}));
}

TEST_F(Ball, ShotBesideTheGoalBouncesOffTheEndWall) {
  const test::EndWallBounce r = test::bounce_off_the_end_wall(world_);
  EXPECT_FALSE(r.goal);
  ASSERT_LT(r.after_mps, 0.0) << "never bounced";
  // The wall's restitution, less one frame of rolling resistance: in the air after a hit at
  // 1 m/s, it does not feel its spin yet.
  EXPECT_NEAR(-r.after_mps / r.before_mps, world_.settings().ball_wall_restitution, 0.03);
  EXPECT_NEAR(world_.ball().velocity_mps.y, 0.0, 1e-3);
  // Landed 0.06 s later, its spin has taken the rebound down (FIRASim C8: 0.28 x the speed in).
  run_frames(world_, 8);
  EXPECT_NEAR(-world_.ball().velocity_mps.x / r.before_mps,
              world_.settings().ball_wall_rolling_restitution, 0.02);
}

TEST_F(Ball, SlowBallStillBouncesAndLandsAtOnce) {
  // Meets the top wall at 0.08 m/s: above the 0.05 m/s restitution threshold, below the 0.1 m/s
  // that Box2D's default would give at this scale; too slow to hop, so it comes back at the
  // rolling restitution from the first frame (FIRASim C11).
  world_.place_ball({0.0, 0.65 - 0.0215 - 0.001}, {0.0, 0.085});
  for (int i = 0; i < 3 && world_.ball().velocity_mps.y > 0.0; ++i) world_.step();
  // Less up to a frame of rolling resistance either side of the bounce.
  EXPECT_NEAR(-world_.ball().velocity_mps.y / 0.085,
              world_.settings().ball_wall_rolling_restitution, 0.03);
}

TEST_F(Ball, RollsToAStopAtTheConfiguredDeceleration) {
  const double v0 = 0.3, decel = world_.settings().ball_rolling_decel_mps2;
  ASSERT_NEAR(decel, 0.0756, 1e-9);  // FIRASim, C1..C11
  world_.place_ball({-0.4, 0.2}, {v0, 0.0});
  run_frames(world_, 30);  // 0.5 s
  EXPECT_NEAR(world_.ball().velocity_mps.x, v0 - decel * 0.5, 0.001);
  run_frames(world_, 240);                       // 4.5 s in all; it stops after 3.9 s
  EXPECT_EQ(world_.ball().velocity_mps.x, 0.0);  // exactly at rest, not creeping
  const double rolled = world_.ball().pose.position_m.x + 0.4;
  EXPECT_NEAR(rolled, v0 * v0 / (2.0 * decel), 0.01);
  EXPECT_NEAR(world_.ball().pose.position_m.y, 0.2, 1e-6);
}

TEST_F(Ball, StopsAtOnceBelowOneCentimetrePerSecond) {
  world_.place_ball({-0.4, 0.2}, {0.0105, 0.0});
  world_.step();
  EXPECT_EQ(world_.ball().velocity_mps, (Vec2{}));  // FIRASim zeroes it below 0.01 m/s
}

// FIRASim's robot is much heavier than the ball: a ball fired at a standing robot comes back
// slowly and the robot hardly moves.
TEST_F(Ball, BouncesOffAHeavyRobot) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{0.2, 0.2}, 0.0});  // facing the ball's path
  world_.place_ball({-0.1, 0.2}, {1.5, 0.0});
  run_frames(world_, 30);
  EXPECT_LT(world_.ball().velocity_mps.x, -0.05);  // came back
  EXPECT_GT(world_.ball().velocity_mps.x, -0.3);   // slowly
  EXPECT_LT(std::abs(world_.robot(TeamColor::Blue, 0).pose.position_m.x - 0.2), 0.002);
}

// A driving robot catches the ball it hit and pushes it at its own speed (FIRASim D2).
TEST_F(Ball, ADrivingRobotPushesTheBallAtItsOwnSpeed) {
  world_.place_robot(TeamColor::Blue, 0, Pose{{-0.6, 0.2}, 0.0});
  world_.place_ball({-0.4, 0.2});
  world_.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world_, 60);
  EXPECT_NEAR(world_.ball().velocity_mps.x, 0.6, 0.03);
  EXPECT_LT(world_.ball().pose.position_m.x - world_.robot(TeamColor::Blue, 0).pose.position_m.x,
            0.1);
}

TEST_F(Ball, InFieldIsNoGoal) {
  world_.place_ball({0.74, 0.0});
  EXPECT_EQ(world_.ball_in_goal(), 0);  // on the line is not over it
  world_.place_ball({0.79, 0.0});
  EXPECT_EQ(world_.ball_in_goal(), 1);
}

TEST(PhysicsWorldKickoff, PlacesFirasimDefaultPoses) {
  PhysicsWorld world(FieldGeometry::division_b(), PhysicsSettings{});
  world.set_kickoff_positions(false);  // blue on the right, as FIRASim's default frame
  const double xs[] = {0.25, 0.50, 0.70};
  for (int id = 0; id < 3; ++id) {
    EXPECT_EQ(world.robot(TeamColor::Blue, id).pose.position_m.x, xs[id]) << id;
    EXPECT_EQ(world.robot(TeamColor::Yellow, id).pose.position_m.x, -xs[id]) << id;
    EXPECT_EQ(world.robot(TeamColor::Blue, id).pose.position_m.y, 0.0);
    EXPECT_NEAR(std::abs(world.robot(TeamColor::Blue, id).pose.heading_rad), 3.14159265, 1e-6);
    EXPECT_NEAR(world.robot(TeamColor::Yellow, id).pose.heading_rad, 0.0, 1e-9);
  }
  EXPECT_EQ(world.ball().pose.position_m, (Vec2{0.0, 0.0}));
  world.set_kickoff_positions(true);
  EXPECT_EQ(world.robot(TeamColor::Blue, 2).pose.position_m.x, -0.70);
  // Nothing moves at rest.
  const std::uint64_t before = world.state_hash();
  run_frames(world, 60);
  EXPECT_EQ(world.state_hash(), before);
}

TEST(PhysicsWorldObserve, PerfectVisionSeesEverythingWithVelocities) {
  PhysicsWorld world(FieldGeometry::division_b(), PhysicsSettings{});
  world.place_ball({0.1, 0.2}, {0.3, -0.4});
  world.set_command(TeamColor::Yellow, 1, {10.0, 10.0});
  run_frames(world, 10);
  const Frame f = world.observe(10, 10.0 / 60.0);
  EXPECT_EQ(f.number, 10);
  EXPECT_DOUBLE_EQ(f.time_s, 10.0 / 60.0);
  ASSERT_EQ(f.blue.size(), 3u);
  ASSERT_EQ(f.yellow.size(), 3u);
  EXPECT_TRUE(f.ball.seen);
  EXPECT_TRUE(f.ball.has_velocity);
  EXPECT_EQ(f.ball.position_m, world.ball().pose.position_m);
  EXPECT_EQ(f.ball.velocity_mps, world.ball().velocity_mps);
  for (int id = 0; id < 3; ++id) {
    const RobotObservation& r = f.yellow[static_cast<std::size_t>(id)];
    EXPECT_EQ(r.id, id);
    EXPECT_TRUE(r.seen);
    EXPECT_TRUE(r.has_velocity);
    EXPECT_EQ(r.pose, world.robot(TeamColor::Yellow, id).pose);
  }
  EXPECT_GT(f.yellow[1].velocity_mps.norm(), 0.1);
}

TEST(PhysicsWorldFieldA, FiveAsideFieldWorks) {
  PhysicsSettings s;
  s.robots_per_team = 5;
  PhysicsWorld world(FieldGeometry::division_a(), s);
  EXPECT_EQ(shoot(world, {0.8, 0.0}, {2.0, 0.0}).first, 1);
  EXPECT_GT(world.ball().pose.position_m.x, 1.10 + 0.0215);
}

}  // namespace
}  // namespace vsss::sim

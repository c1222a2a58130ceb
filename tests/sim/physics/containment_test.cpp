// Nothing ever leaves the field: a long seeded rough match (random wheel speeds up to +-60 rad/s,
// the ball kicked around at up to 3 m/s) in which every corner of every robot and the whole ball
// stay inside the walls or a goal pocket, frame after frame.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tests/sim/physics/physics_test_support.h"

namespace vsss::sim {
namespace {

// Box2D lets bodies overlap by its linear slop (0.5 mm at the decimetre scale) and a little more
// while robots push each other into a wall; an escape would be centimetres.
constexpr double kToleranceM = 0.004;

void expect_contained(const PhysicsWorld& world, int frame, int& failures) {
  const FieldGeometry& f = world.field();
  const double half = world.settings().robot.size_m / 2.0;
  for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
    for (int id = 0; id < world.settings().robots_per_team; ++id) {
      const Pose p = world.robot(team, id).pose;
      for (const Vec2 corner :
           std::array<Vec2, 4>{{{half, half}, {-half, half}, {-half, -half}, {half, -half}}}) {
        const Vec2 c = p.position_m + corner.rotated(p.heading_rad);
        if (!test::inside_walls_or_pocket(f, c, kToleranceM) && failures++ < 5) {
          ADD_FAILURE() << "frame " << frame << ": " << to_string(team) << " " << id
                        << " corner at (" << c.x << ", " << c.y << ")";
        }
      }
    }
  }
  const Vec2 b = world.ball().pose.position_m;
  const double r = world.settings().ball_radius_m;
  for (const Vec2 edge : std::array<Vec2, 8>{{{r, 0},
                                              {-r, 0},
                                              {0, r},
                                              {0, -r},
                                              {0.7 * r, 0.7 * r},
                                              {-0.7 * r, 0.7 * r},
                                              {0.7 * r, -0.7 * r},
                                              {-0.7 * r, -0.7 * r}}}) {
    if (!test::inside_walls_or_pocket(f, b + edge, kToleranceM) && failures++ < 5) {
      ADD_FAILURE() << "frame " << frame << ": ball at (" << b.x << ", " << b.y << ")";
    }
  }
}

TEST(PhysicsContainment, TwentyThousandRandomFramesNothingEscapes) {
  PhysicsWorld world(FieldGeometry::division_b(), PhysicsSettings{});
  int failures = 0, goals = 0, max_ball_speed_frames = 0;
  double fastest_robot_mps = 0.0;
  test::random_scenario(world, 20240607, 20000, [&](int frame) {
    expect_contained(world, frame, failures);
    if (world.ball_in_goal() != 0) ++goals;
    if (world.ball().velocity_mps.norm() > 1.0) ++max_ball_speed_frames;
    for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
      for (int id = 0; id < 3; ++id) {
        const BodyState s = world.robot(team, id);
        ASSERT_TRUE(s.pose.position_m.is_finite() && s.velocity_mps.is_finite());
        fastest_robot_mps = std::max(fastest_robot_mps, s.velocity_mps.norm());
      }
    }
  });
  EXPECT_EQ(failures, 0);
  // The scenario really was rough: goals were scored and the ball flew fast.
  EXPECT_GT(goals, 0);
  EXPECT_GT(max_ball_speed_frames, 100);
  std::printf("20000 frames: %d goals, fastest robot %.2f m/s\n", goals, fastest_robot_mps);
}

// Robots driven at full speed straight into each wall, corner triangle and goal post.
TEST(PhysicsContainment, FullSpeedIntoEveryWall) {
  PhysicsWorld world(FieldGeometry::division_b(), PhysicsSettings{});
  int failures = 0;
  for (int k = 0; k < 16; ++k) {
    const double heading = k * 2.0 * 3.14159265358979 / 16.0;
    world.set_kickoff_positions(true);
    world.place_ball({0.0, 0.3}, Vec2::from_polar(3.0, heading + 0.5));
    for (int id = 0; id < 3; ++id) {
      world.place_robot(TeamColor::Blue, id, Pose{{-0.4 + 0.4 * id, -0.2}, heading + 0.1 * id});
      world.set_command(TeamColor::Blue, id, {100.0, 100.0});
      world.place_robot(TeamColor::Yellow, id, Pose{{-0.4 + 0.4 * id, 0.2}, heading - 0.1 * id});
      world.set_command(TeamColor::Yellow, id, {100.0, 100.0});
    }
    for (int frame = 0; frame < 240; ++frame) {
      world.step();
      expect_contained(world, frame, failures);
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace vsss::sim

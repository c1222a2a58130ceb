// The shipped calibrations: they load, cover the whole field, and keep their promises (the main
// stays out of its goal area; the assistant stays out of the goalkeeper's way).
#include <gtest/gtest.h>

#include "tests/core/positioning/positioning_test_support.h"

#include <cmath>
#include <numbers>

#include "core/geometry/field_geometry.h"
#include "core/positioning/positioning.h"

namespace vsss {
namespace {

const FieldGeometry kField = FieldGeometry::division_b();
const double kRobotHalf_m = kField.robot_size_m / 2.0;

// The 2 cm grid over the field (corner triangles excluded).
std::vector<Vec2> field_grid() {
  std::vector<Vec2> grid;
  for (int i = 0; i <= 75; ++i)
    for (int j = 0; j <= 65; ++j) {
      const Vec2 p{-0.75 + 0.02 * i, -0.65 + 0.02 * j};
      if (kField.contains(p)) grid.push_back(p);
    }
  return grid;
}

// Some part of a robot centred at p is inside the own goal area or its arc (0.20 along the
// line, 0.05 deep, taken as its bounding box).
bool robot_touches_own_goal_area(Vec2 p) {
  if (kField.in_own_goal_area(p, kRobotHalf_m)) return true;
  const double arc_front_x_m = -kField.half_length_m() + kField.goal_area_depth_m + 0.05;
  return p.x < arc_front_x_m + kRobotHalf_m && std::abs(p.y) < 0.10 + kRobotHalf_m;
}

class ShippedPositioning : public testing::TestWithParam<const char*> {};

TEST_P(ShippedPositioning, LoadsAndCoversTheWholeField) {
  const auto p = DelaunayPositioning::load(GetParam());
  EXPECT_GE(p.samples().size(), 25u);
  const auto grid = field_grid();
  ASSERT_GT(grid.size(), 4000u);
  for (const Vec2 q : grid) {
    positioning_test::expect_barycentric(p, q);
    const Pose pose = p.query(q);
    ASSERT_TRUE(kField.contains(pose.position_m, kRobotHalf_m))
        << "ball " << q.x << ", " << q.y << " -> " << pose.position_m.x << ", "
        << pose.position_m.y;
    ASSERT_TRUE(std::isfinite(pose.heading_rad));
  }
}

TEST_P(ShippedPositioning, EverySampleIsReturnedExactly) {
  const auto p = DelaunayPositioning::load(GetParam());
  for (const auto& s : p.samples()) EXPECT_EQ(p.query(s.ball_m), s.robot) << "line " << s.line;
}

// Neighbouring headings within a quarter turn: the heading blend never nears cancellation.
TEST_P(ShippedPositioning, TrianglesHaveCompatibleHeadings) {
  const auto p = DelaunayPositioning::load(GetParam());
  for (const auto& t : p.triangles())
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        const double d = std::remainder(
            p.samples()[t[a]].robot.heading_rad - p.samples()[t[b]].robot.heading_rad,
            2.0 * std::numbers::pi);
        EXPECT_LT(std::abs(d), std::numbers::pi / 2.0)
            << "lines " << p.samples()[t[a]].line << " and " << p.samples()[t[b]].line;
      }
}

// Both files say `mirror y`: the bottom half is the top half's mirror image.
TEST_P(ShippedPositioning, HalvesAreMirrorImages) {
  const auto p = DelaunayPositioning::load(GetParam());
  for (const Vec2 q : field_grid()) {
    const Pose a = p.query(q), b = p.query({q.x, -q.y});
    ASSERT_EQ(a.position_m.x, b.position_m.x);
    ASSERT_EQ(a.position_m.y, -b.position_m.y);
    ASSERT_NEAR(a.heading_rad, -b.heading_rad, 1e-12);
  }
}

TEST_P(ShippedPositioning, LoadingIsDeterministic) {
  const auto a = DelaunayPositioning::load(GetParam());
  const auto b = DelaunayPositioning::load(GetParam());
  EXPECT_EQ(a.triangles(), b.triangles());
  EXPECT_EQ(a.samples(), b.samples());
  for (const Vec2 q : field_grid()) ASSERT_EQ(a.query(q), b.query(q));
}

INSTANTIATE_TEST_SUITE_P(Config, ShippedPositioning,
                         testing::Values("config/positioning/assistant.txt",
                                         "config/positioning/main_wait.txt"));

TEST(MainWaitPositioning, NeverInsideTheOwnGoalAreaAndFacesForward) {
  const auto p = DelaunayPositioning::load("config/positioning/main_wait.txt");
  for (const Vec2 q : field_grid()) {
    const Pose pose = p.query(q);
    ASSERT_FALSE(robot_touches_own_goal_area(pose.position_m))
        << "ball " << q.x << ", " << q.y << " -> " << pose.position_m.x << ", "
        << pose.position_m.y;
    ASSERT_EQ(pose.heading_rad, 0.0);
  }
}

TEST(MainWaitPositioning, ShadowsTheBallInFrontOfTheArea) {
  const auto p = DelaunayPositioning::load("config/positioning/main_wait.txt");
  for (const Vec2 q : field_grid()) {
    if (!kField.in_own_goal_area(q)) continue;
    const Pose pose = p.query(q);
    // Within the area's front part the main is at x = -0.50, level with the ball.
    if (q.x >= -0.68 && std::abs(q.y) <= 0.30) {
      EXPECT_NEAR(pose.position_m.x, -0.50, 1e-9);
      EXPECT_NEAR(pose.position_m.y, q.y, 1e-9);
    }
    // Everywhere in the area, on the ball's side and close to its y.
    EXPECT_LE(std::abs(pose.position_m.y - q.y), 0.15) << q.x << ", " << q.y;
    EXPECT_GE(pose.position_m.y * q.y, 0.0);
  }
}

TEST(AssistantPositioning, StaysOutOfTheGoalkeepersWayAndFacesForward) {
  const auto p = DelaunayPositioning::load("config/positioning/assistant.txt");
  for (const Vec2 q : field_grid()) {
    const Pose pose = p.query(q);
    ASSERT_GT(pose.position_m.x, -kField.half_length_m() + kField.goal_area_depth_m + 0.05);
    ASSERT_FALSE(robot_touches_own_goal_area(pose.position_m));
    ASSERT_FALSE(kField.in_enemy_goal_area(pose.position_m, kRobotHalf_m));
    ASSERT_LT(std::abs(pose.heading_rad), std::numbers::pi / 2.0);
  }
}

TEST(AssistantPositioning, BehindTheBallInAttackBetweenBallAndGoalInDefence) {
  const auto p = DelaunayPositioning::load("config/positioning/assistant.txt");
  for (const Vec2 q : field_grid()) {
    const Pose pose = p.query(q);
    if (q.x >= 0.0) {
      EXPECT_LT(pose.position_m.x, q.x - 0.2) << q.x << ", " << q.y;
      EXPECT_LE(std::abs(pose.position_m.y), std::abs(q.y) + 1e-9) << q.x << ", " << q.y;
    } else if (q.x >= -0.40) {
      // Goal side of the ball, and inside the wedge from the ball to the goal mouth.
      EXPECT_LT(pose.position_m.x, q.x) << q.x << ", " << q.y;
      EXPECT_LE(std::abs(pose.position_m.y), std::abs(q.y) + 1e-9) << q.x << ", " << q.y;
    }
  }
}

}  // namespace
}  // namespace vsss

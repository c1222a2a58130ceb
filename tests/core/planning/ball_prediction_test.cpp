// Linear ball prediction against values worked out by hand on the 3 vs 3 field: L = 1.5,
// W = 1.3, ball radius 0.0215, so the ball's centre reflects at y = +-0.6285 and x = +-0.7285,
// and the goal mouth lets it through for |y| <= 0.2 - 0.0215 = 0.1785.
#include <gtest/gtest.h>

#include <cmath>

#include "core/planning/planning.h"

namespace vsss {
namespace {

constexpr double kEps = 1e-12;

class BallPredictionTest : public ::testing::Test {
 protected:
  FieldGeometry field_;
};

TEST_F(BallPredictionTest, ConstantSpeedWithoutFriction) {
  const auto p = predict_ball(field_, {0.1, -0.2}, {0.3, 0.4}, 0.5, 0.0, true);
  EXPECT_NEAR(p.position_m.x, 0.25, kEps);
  EXPECT_NEAR(p.position_m.y, 0.0, kEps);
  EXPECT_NEAR(p.velocity_mps.x, 0.3, kEps);
  EXPECT_NEAR(p.velocity_mps.y, 0.4, kEps);
}

TEST_F(BallPredictionTest, FrictionSlowsTheBall) {
  // 1 m/s along x, 1 m/s^2: after 0.5 s it has rolled 0.5 - 0.125 = 0.375 m at 0.5 m/s.
  const auto p = predict_ball(field_, {0.0, 0.0}, {1.0, 0.0}, 0.5, 1.0, true);
  EXPECT_NEAR(p.position_m.x, 0.375, kEps);
  EXPECT_NEAR(p.position_m.y, 0.0, kEps);
  EXPECT_NEAR(p.velocity_mps.x, 0.5, kEps);
}

TEST_F(BallPredictionTest, FrictionStopsTheBallBeforeTheHorizon) {
  // 0.6 m/s along (3, 4) / 5, 2 m/s^2: stops after 0.3 s, 0.36 / 4 = 0.09 m away.
  const auto p = predict_ball(field_, {-0.2, 0.1}, {0.36, 0.48}, 1.0, 2.0, true);
  EXPECT_NEAR(p.position_m.x, -0.2 + 0.09 * 0.6, kEps);
  EXPECT_NEAR(p.position_m.y, 0.1 + 0.09 * 0.8, kEps);
  EXPECT_EQ(p.velocity_mps.x, 0.0);
  EXPECT_EQ(p.velocity_mps.y, 0.0);
}

TEST_F(BallPredictionTest, BouncesOffTheSideWall) {
  // Unreflected y would be 0.5 + 0.25 = 0.75; mirrored in y = 0.6285: 1.257 - 0.75 = 0.507.
  const auto p = predict_ball(field_, {0.0, 0.5}, {0.2, 0.5}, 0.5, 0.0, true);
  EXPECT_NEAR(p.position_m.x, 0.1, kEps);
  EXPECT_NEAR(p.position_m.y, 0.507, kEps);
  EXPECT_NEAR(p.velocity_mps.x, 0.2, kEps);
  EXPECT_NEAR(p.velocity_mps.y, -0.5, kEps);
}

TEST_F(BallPredictionTest, BouncesOffTheLowerSideWallWithFriction) {
  // 0.5 m/s straight down, 0.5 m/s^2, 0.8 s: rolls 0.4 - 0.16 = 0.24 m at 0.1 m/s; from
  // y = -0.5 it reaches -0.6285 after 0.1285 m and comes back 0.1115 m: y = -0.517.
  const auto p = predict_ball(field_, {0.3, -0.5}, {0.0, -0.5}, 0.8, 0.5, true);
  EXPECT_NEAR(p.position_m.x, 0.3, kEps);
  EXPECT_NEAR(p.position_m.y, -0.517, kEps);
  EXPECT_NEAR(p.velocity_mps.x, 0.0, kEps);
  EXPECT_NEAR(p.velocity_mps.y, 0.1, kEps);
}

TEST_F(BallPredictionTest, BouncesOffTheEndWallBesideTheGoal) {
  // y = 0.4 is beside the mouth: x would be 0.8, mirrored in 0.7285: 1.457 - 0.8 = 0.657.
  const auto p = predict_ball(field_, {0.6, 0.4}, {1.0, 0.0}, 0.2, 0.0, true);
  EXPECT_NEAR(p.position_m.x, 0.657, kEps);
  EXPECT_NEAR(p.position_m.y, 0.4, kEps);
  EXPECT_NEAR(p.velocity_mps.x, -1.0, kEps);
}

TEST_F(BallPredictionTest, GoesIntoTheGoalThroughTheMouth) {
  const auto p = predict_ball(field_, {0.6, 0.1}, {1.0, 0.0}, 0.2, 0.0, true);
  EXPECT_NEAR(p.position_m.x, 0.8, kEps);
  EXPECT_NEAR(p.position_m.y, 0.1, kEps);
  EXPECT_NEAR(p.velocity_mps.x, 1.0, kEps);
  const auto own = predict_ball(field_, {-0.6, -0.1}, {-1.0, 0.0}, 0.2, 0.0, true);
  EXPECT_NEAR(own.position_m.x, -0.8, kEps);
}

TEST_F(BallPredictionTest, BouncesOffACornerTriangle) {
  // The hypotenuse for the ball's centre: x + y = 0.75 + 0.65 - 0.07 - 0.0215 sqrt(2).
  // From (0.6, 0.6) at 0.2 m/s along x it meets it at x = 0.6996, turns to -y (the normal is
  // (1, 1) / sqrt(2)) and rolls the remaining 0.2 - 0.0996 m down.
  const double x_hit = 1.33 - 0.0215 * std::sqrt(2.0) - 0.6;
  const auto p = predict_ball(field_, {0.6, 0.6}, {0.2, 0.0}, 1.0, 0.0, true);
  EXPECT_NEAR(p.position_m.x, x_hit, 1e-12);
  EXPECT_NEAR(p.position_m.y, 0.6 - (0.2 - (x_hit - 0.6)), 1e-12);
  EXPECT_NEAR(p.velocity_mps.x, 0.0, 1e-12);
  EXPECT_NEAR(p.velocity_mps.y, -0.2, 1e-12);
}

TEST_F(BallPredictionTest, WithoutBouncesTheBallLeavesTheField) {
  const auto p = predict_ball(field_, {0.0, 0.5}, {0.2, 0.5}, 0.5, 0.0, false);
  EXPECT_NEAR(p.position_m.y, 0.75, kEps);
  EXPECT_NEAR(p.velocity_mps.y, 0.5, kEps);
}

TEST_F(BallPredictionTest, StillOrNoHorizonStaysPut) {
  const auto still = predict_ball(field_, {0.1, 0.2}, {0.0, 0.0}, 1.0, 0.3, true);
  EXPECT_EQ(still.position_m, (Vec2{0.1, 0.2}));
  const auto now = predict_ball(field_, {0.1, 0.2}, {1.0, 0.0}, 0.0, 0.3, true);
  EXPECT_EQ(now.position_m, (Vec2{0.1, 0.2}));
  EXPECT_EQ(now.velocity_mps, (Vec2{1.0, 0.0}));
}

TEST(BallLineCrossing, CrossesTheOwnGoalLineWhenMovingTowardIt) {
  // From (0, 0.1) at (-1, 0.2) m/s: x = -0.75 after 0.75 s, at y = 0.1 + 0.15 = 0.25.
  const auto c = ball_line_crossing({0.0, 0.1}, {-1.0, 0.2}, -0.75);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->first, 0.25, kEps);
  EXPECT_NEAR(c->second, 0.75, kEps);
}

TEST(BallLineCrossing, NoneWhenMovingAwayOrAlongTheLine) {
  EXPECT_FALSE(ball_line_crossing({0.0, 0.1}, {1.0, 0.2}, -0.75).has_value());
  EXPECT_FALSE(ball_line_crossing({0.0, 0.1}, {0.0, 0.5}, -0.75).has_value());
  const auto on_line = ball_line_crossing({-0.75, 0.1}, {-1.0, 0.0}, -0.75);
  ASSERT_TRUE(on_line.has_value());
  EXPECT_EQ(on_line->second, 0.0);
}

}  // namespace
}  // namespace vsss

// The univector field's properties (Lim et al. 2008, core/control/univector_field.h): at the target
// it points along the approach, a point that follows it from anywhere arrives at the target along
// the approach, and it turns away from an obstacle near it while ignoring one far away.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "core/control/univector_field.h"
#include "core/geometry/angle.h"

namespace vsss {
namespace {

const UnivectorParams kParams{};  // Lim et al.'s own values

TEST(HyperbolicSpiral, InwardsFromFarAwayTangentOnItsCircleOutwardsAtTheCentre) {
  const UnivectorParams p = kParams;
  // On the circle of radius de: tangent, counter-clockwise or clockwise.
  EXPECT_NEAR(hyperbolic_spiral_rad({p.de_m, 0.0}, true, p), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(hyperbolic_spiral_rad({p.de_m, 0.0}, false, p), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(hyperbolic_spiral_rad({0.0, p.de_m}, true, p), std::numbers::pi, 1e-12);
  // Far away: almost straight at the centre, and more so the further.
  const double near =
      angle_difference_rad(hyperbolic_spiral_rad({0.5, 0.0}, true, p), std::numbers::pi);
  const double far =
      angle_difference_rad(hyperbolic_spiral_rad({5.0, 0.0}, true, p), std::numbers::pi);
  EXPECT_LT(std::abs(far), std::abs(near));
  EXPECT_LT(std::abs(far), 0.05);
  // Inside, near the centre: outwards.
  EXPECT_NEAR(hyperbolic_spiral_rad({1e-6, 0.0}, true, p), 0.0, 0.01);
}

TEST(MoveToGoal, AtTheTargetAndBehindItPointsAlongTheApproach) {
  const Vec2 target{0.2, -0.1};
  for (const double approach : {0.0, 0.7, -2.0, std::numbers::pi}) {
    EXPECT_NEAR(angle_difference_rad(move_to_goal_rad(target, target, approach, kParams), approach),
                0.0, 1e-9)
        << approach;
    // On the approach line behind the target, at any distance.
    for (const double back_m : {0.01, 0.1, 0.5, 1.0}) {
      const Vec2 behind = target - Vec2::from_polar(back_m, approach);
      EXPECT_NEAR(
          angle_difference_rad(move_to_goal_rad(behind, target, approach, kParams), approach), 0.0,
          1e-9)
          << approach << " " << back_m;
    }
  }
}

TEST(MoveToGoal, IsTheMirrorImageAcrossTheApproachLine) {
  for (const Vec2 p : {Vec2{-0.3, 0.02}, Vec2{0.4, 0.3}, Vec2{0.05, 0.06}, Vec2{-0.6, 0.5}}) {
    const double above = move_to_goal_rad(p, {}, 0.0, kParams);
    const double below = move_to_goal_rad({p.x, -p.y}, {}, 0.0, kParams);
    EXPECT_NEAR(above, -below, 1e-9) << p.x << " " << p.y;
  }
}

// Follows `field` from `start` in small steps, as a robot would, until the point is within 5 mm
// of `target` or has passed it (it then moves away again); the path up to its closest approach.
template <typename Field>
std::vector<Vec2> trace_path(Vec2 start, Vec2 target, Field field) {
  constexpr double kStepM = 0.002;
  std::vector<Vec2> path{start};
  std::size_t closest = 0;
  for (int i = 0; i < 5000; ++i) {
    const double d = distance(path.back(), target);
    if (d < distance(path[closest], target)) closest = path.size() - 1;
    if (d < 0.005 || (distance(path[closest], target) < 0.03 && d > 0.03)) break;
    path.push_back(path.back() + Vec2::from_polar(kStepM, field(path.back())));
  }
  path.resize(closest + 1);
  return path;
}

// Within a robot's reach of the target: it passes the ball inside the robot's front.
constexpr double kReachM = 0.015;

// Far from the target the field leads onto the approach: a point following it from anywhere
// around (in front of the target, beside it, behind it) reaches the target moving along the
// approach, having come round the target rather than through it. (It reaches it to within a few
// millimetres, not exactly: the spirals converge on their circles from outside.)
TEST(MoveToGoal, FromAnywhereItArrivesAtTheTargetAlongTheApproach) {
  const Vec2 target{0.1, 0.05};
  for (const double approach : {0.0, 0.9, -2.5}) {
    for (const Vec2 start : {Vec2{0.8, 0.05}, Vec2{0.7, 0.4}, Vec2{0.1, -0.5}, Vec2{-0.6, 0.6},
                             Vec2{-0.5, -0.2}, Vec2{0.4, -0.45}}) {
      const std::vector<Vec2> path = trace_path(
          start, target, [&](Vec2 p) { return move_to_goal_rad(p, target, approach, kParams); });
      ASSERT_LT(distance(path.back(), target), kReachM)
          << approach << " " << start.x << " " << start.y;
      ASSERT_GE(path.size(), 10u);
      const Vec2 arrival = path.back() - path[path.size() - 10];
      EXPECT_NEAR(angle_difference_rad(arrival.angle_rad(), approach), 0.0, 0.2)
          << approach << " " << start.x << " " << start.y;
      // Never round the ball's far side: near the target the path is behind it (to within a
      // step or two where it passes it).
      for (const Vec2 p : path) {
        if (distance(p, target) < 0.05) {
          EXPECT_LE((p - target).dot(Vec2::from_polar(1.0, approach)), 0.005)
              << approach << " " << start.x << " " << start.y;
        }
      }
    }
  }
}

TEST(AvoidObstacle, NearAnObstacleTheFieldPointsAwayFromIt) {
  const Vec2 target{0.5, 0.0};
  const UnivectorObstacle still{{0.0, 0.0}, {}};
  const std::vector<UnivectorObstacle> obstacles{still};
  // Within dmin: straight away, whatever the goal wants.
  for (const Vec2 p : {Vec2{-0.02, 0.0}, Vec2{0.0, 0.03}, Vec2{0.02, -0.02}})
    EXPECT_NEAR(univector_rad(p, {}, target, 0.0, obstacles, kParams),
                (p - still.position_m).angle_rad(), 1e-9);
  // Just beyond it: turned from the move-to-goal direction toward straight away.
  const Vec2 p{-0.06, 0.01};
  const double to_goal = move_to_goal_rad(p, target, 0.0, kParams);
  const double composed = univector_rad(p, {}, target, 0.0, obstacles, kParams);
  const double away = (p - still.position_m).angle_rad();
  EXPECT_LT(std::abs(angle_difference_rad(away, composed)),
            std::abs(angle_difference_rad(away, to_goal)) - 0.1);
  // Far away the obstacle changes nothing.
  const Vec2 q{-0.5, 0.4};
  EXPECT_NEAR(univector_rad(q, {}, target, 0.0, obstacles, kParams),
              move_to_goal_rad(q, target, 0.0, kParams), 1e-6);
  EXPECT_DOUBLE_EQ(avoidance_weight(kParams.dmin_m, kParams), 1.0);
  EXPECT_LT(avoidance_weight(0.3, kParams), 1e-6);
}

TEST(AvoidObstacle, AMovingObstacleIsMetWhereItWillBe) {
  const UnivectorObstacle coming{{0.3, 0.0}, {-1.0, 0.0}};
  // Shifted by K0 times the relative velocity ...
  const Vec2 v = virtual_obstacle_m(coming, {-0.5, 0.0}, {0.5, 0.0}, kParams);
  EXPECT_NEAR(v.x, 0.3 - kParams.k0_s * 1.5, 1e-12);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
  // ... but never further than the robot is.
  const Vec2 w = virtual_obstacle_m(coming, {0.25, 0.0}, {0.5, 0.0}, kParams);
  EXPECT_NEAR(w.x, 0.25, 1e-12);
}

// A point following the composed field past an obstacle on the straight line to the target
// keeps clear of it and still arrives.
TEST(AvoidObstacle, APathPastAnObstacleKeepsClearOfItAndArrives) {
  const Vec2 target{0.5, 0.0};
  const std::vector<UnivectorObstacle> obstacles{{{0.0, 0.0}, {}}};
  const std::vector<Vec2> path = trace_path({-0.5, 0.001}, target, [&](Vec2 p) {
    return univector_rad(p, {}, target, 0.0, obstacles, kParams);
  });
  EXPECT_LT(distance(path.back(), target), kReachM);
  double closest = 1e9;
  for (const Vec2 p : path) closest = std::min(closest, distance(p, {0.0, 0.0}));
  EXPECT_GT(closest, kParams.dmin_m);
  // Without the obstacle the same start drives straight through where it was.
  const std::vector<Vec2> straight = trace_path(
      {-0.5, 0.001}, target, [&](Vec2 p) { return move_to_goal_rad(p, target, 0.0, kParams); });
  double straight_closest = 1e9;
  for (const Vec2 p : straight)
    straight_closest = std::min(straight_closest, distance(p, {0.0, 0.0}));
  EXPECT_LT(straight_closest, 0.01);
}

TEST(UnivectorField, AnObstacleWithARadiusIsKeptThatMuchFurther) {
  // The same path round a point obstacle and round one of radius 0.05 m: the second keeps
  // clear of its edge as the first of its centre.
  const Vec2 target{0.5, 0.0};
  double closest[2] = {1e9, 1e9};
  for (const int i : {0, 1}) {
    const std::vector<UnivectorObstacle> obstacles{{{0.0, 0.0}, {}, i == 0 ? 0.0 : 0.05}};
    const std::vector<Vec2> path = trace_path({-0.5, 0.001}, target, [&](Vec2 p) {
      return univector_rad(p, {}, target, 0.0, obstacles, kParams);
    });
    EXPECT_LT(distance(path.back(), target), kReachM);
    for (const Vec2 p : path) closest[i] = std::min(closest[i], distance(p, {0.0, 0.0}));
  }
  EXPECT_GT(closest[0], kParams.dmin_m);
  EXPECT_GT(closest[1], 0.05 + kParams.dmin_m);
  // Far from both, the field is the same.
  const UnivectorObstacle point{{0.0, 0.0}, {}}, round{{0.0, 0.0}, {}, 0.05};
  EXPECT_NEAR(univector_rad({-0.4, 0.4}, {}, target, 0.0, std::span(&point, 1), kParams),
              univector_rad({-0.4, 0.4}, {}, target, 0.0, std::span(&round, 1), kParams), 1e-9);
  EXPECT_NE(univector_rad({-0.08, 0.02}, {}, target, 0.0, std::span(&point, 1), kParams),
            univector_rad({-0.08, 0.02}, {}, target, 0.0, std::span(&round, 1), kParams));
}

}  // namespace
}  // namespace vsss

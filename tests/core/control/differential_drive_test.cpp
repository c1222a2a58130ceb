// Differential-drive control: twist to wheels with curvature-keeping saturation, driving
// backwards to a target behind, spinning in place, arriving and aligning with a final heading,
// approaching a target along a direction by the univector field.
#include "core/control/differential_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"
#include "tests/support/observations.h"

namespace vsss {
namespace {

const DriveSettings kDrive;  // the FIRASim robot: r = 0.02 m, half track 0.04 m, 40 rad/s

double forward_mps(const WheelCommand& c, const DriveSettings& s = kDrive) {
  return (c.left_radps + c.right_radps) / 2.0 * s.wheel_radius_m;
}
double turn_radps(const WheelCommand& c, const DriveSettings& s = kDrive) {
  return (c.right_radps - c.left_radps) * s.wheel_radius_m / (2.0 * s.half_track_m);
}

// Unicycle kinematics over one camera frame.
Pose step(Pose p, const WheelCommand& c) {
  const double v = forward_mps(c), w = turn_radps(c);
  p.position_m +=
      Vec2::from_polar(v * test::kFramePeriodS, p.heading_rad + w * test::kFramePeriodS / 2);
  p.heading_rad = wrap_angle_rad(p.heading_rad + w * test::kFramePeriodS);
  return p;
}

TEST(WheelsFromTwist, UnsaturatedIsExact) {
  const WheelCommand c = wheels_from_twist(0.3, 2.0, kDrive);
  EXPECT_DOUBLE_EQ(c.left_radps, (0.3 - 2.0 * 0.04) / 0.02);
  EXPECT_DOUBLE_EQ(c.right_radps, (0.3 + 2.0 * 0.04) / 0.02);
  EXPECT_NEAR(forward_mps(c), 0.3, 1e-12);
  EXPECT_NEAR(turn_radps(c), 2.0, 1e-12);
}

TEST(WheelsFromTwist, SaturationKeepsTheCurvature) {
  struct Twist {
    double v, w;
  };
  for (const Twist t : {Twist{2.0, 10.0}, Twist{-2.0, 10.0}, Twist{1.5, -30.0}, Twist{0.0, 50.0},
                        Twist{3.0, 0.0}}) {
    const double left = (t.v - t.w * kDrive.half_track_m) / kDrive.wheel_radius_m;
    const double right = (t.v + t.w * kDrive.half_track_m) / kDrive.wheel_radius_m;
    ASSERT_GT(std::max(std::abs(left), std::abs(right)), kDrive.max_wheel_radps);
    const WheelCommand c = wheels_from_twist(t.v, t.w, kDrive);
    EXPECT_NEAR(std::max(std::abs(c.left_radps), std::abs(c.right_radps)), kDrive.max_wheel_radps,
                1e-9);
    // The same ratio of wheels: the same arc, only slower.
    EXPECT_NEAR(c.left_radps * right, c.right_radps * left, 1e-9) << t.v << ", " << t.w;
    EXPECT_GT(c.left_radps * left, -1e-12);  // same signs
    EXPECT_GT(c.right_radps * right, -1e-12);
    if (t.v != 0.0) {
      EXPECT_NEAR(turn_radps(c) / forward_mps(c), t.w / t.v, 1e-9);
    }
  }
}

TEST(Follow, TargetAheadDrivesForwardTurningTowardIt) {
  const Pose p{{0.0, 0.0}, 0.0};
  const WheelCommand c = follow(p, MotionRequest::go_to({0.5, 0.1}), kDrive);
  EXPECT_GT(c.left_radps, 0.0);
  EXPECT_GT(c.right_radps, c.left_radps);  // left of the heading: turn counter-clockwise
  EXPECT_GT(forward_mps(c), 0.5);
}

TEST(Follow, TargetBehindDrivesBackwards) {
  for (const double side : {0.0, 0.1, -0.1}) {
    const Pose p{{0.0, 0.0}, 0.0};
    const WheelCommand c = follow(p, MotionRequest::go_to({-0.5, side}), kDrive);
    EXPECT_LT(c.left_radps, 0.0) << side;
    EXPECT_LT(c.right_radps, 0.0) << side;
    EXPECT_LT(forward_mps(c), -0.5) << side;
    // Backing toward the target: the rear swings toward it.
    Pose q = p;
    for (int i = 0; i < 30; ++i) q = step(q, follow(q, MotionRequest::go_to({-0.5, side}), kDrive));
    EXPECT_LT(distance(q.position_m, {-0.5, side}), 0.5 - 0.2) << side;
  }
}

// A target a little behind the robot's side: standing, it backs toward it; moving forward (the
// request's velocity), it keeps forward and turns, until the target is reverse_hysteresis_rad past
// the side; moving backward, it keeps backing.
TEST(Follow, AMovingRobotKeepsItsWayToATargetNearItsSide) {
  const Pose p{{0.0, 0.0}, 0.0};
  const double past_side = std::numbers::pi / 2 + 0.2;  // inside the 0.35 rad hysteresis
  for (const auto kind : {MotionRequest::Kind::GoTo, MotionRequest::Kind::FollowPath}) {
    SCOPED_TRACE(kind == MotionRequest::Kind::GoTo ? "GoTo" : "FollowPath");
    MotionRequest m = MotionRequest::go_to(Vec2::from_polar(0.3, past_side));
    if (kind == MotionRequest::Kind::FollowPath) {
      m.kind = kind;
      m.path_m = {p.position_m, m.target_m};
    }
    EXPECT_LT(forward_mps(follow(p, m, kDrive)), -0.01) << "standing: backs";
    m.velocity_mps = {0.3, 0.0};
    const WheelCommand ahead = follow(p, m, kDrive);
    EXPECT_GE(forward_mps(ahead), 0.0) << "moving forward: keeps forward";
    EXPECT_GT(turn_radps(ahead), 5.0) << "and turns toward the target";
    m.velocity_mps = {-0.3, 0.0};
    EXPECT_LT(forward_mps(follow(p, m, kDrive)), -0.01) << "moving backward: keeps backing";
    // Beyond the hysteresis it reverses though moving forward.
    m.velocity_mps = {0.3, 0.0};
    m.target_m = Vec2::from_polar(0.3, std::numbers::pi / 2 + 0.5);
    if (kind == MotionRequest::Kind::FollowPath) m.path_m = {p.position_m, m.target_m};
    EXPECT_LT(forward_mps(follow(p, m, kDrive)), -0.01) << "far past the side";
  }
}

TEST(Follow, NoReverseWhenForbidden) {
  MotionRequest m = MotionRequest::go_to({-0.5, 0.0});
  m.allow_reverse = false;
  const WheelCommand c = follow({{0.0, 0.0}, 0.0}, m, kDrive);
  EXPECT_GE(forward_mps(c), -1e-9);  // turns around first
  EXPECT_GT(std::abs(turn_radps(c)), 5.0);
}

TEST(Follow, SpinIsInPlace) {
  for (const double w : {25.0, -25.0, 5.0}) {
    const WheelCommand c = follow({{0.1, 0.2}, 1.0}, MotionRequest::spin(w), kDrive);
    EXPECT_DOUBLE_EQ(c.left_radps, -c.right_radps);
    EXPECT_GT(c.right_radps * w, 0.0);  // counter-clockwise: right wheel forward
    EXPECT_LE(std::abs(c.left_radps), kDrive.max_wheel_radps + 1e-9);
  }
  const WheelCommand slow = follow({{0, 0}, 0}, MotionRequest::spin(5.0), kDrive);
  EXPECT_NEAR(turn_radps(slow), 5.0, 1e-12);
}

TEST(Follow, StopIsZero) {
  EXPECT_EQ(follow({{0.1, 0.2}, 1.0}, MotionRequest::stop(), kDrive), WheelCommand{});
}

TEST(Follow, ArrivedWithAFinalHeadingTurnsInPlaceTheShortWay) {
  MotionRequest m = MotionRequest::go_to({0.2, 0.1});
  m.final_heading_rad = std::numbers::pi / 2;
  // At the target, heading 0.5 rad short of it: turn counter-clockwise, in place.
  const WheelCommand c = follow({{0.2, 0.1}, std::numbers::pi / 2 - 0.5}, m, kDrive);
  EXPECT_DOUBLE_EQ(c.left_radps, -c.right_radps);
  EXPECT_GT(turn_radps(c), 0.0);
  // Either end may face the heading: 0.3 rad past the opposite direction, turn back clockwise.
  const WheelCommand d = follow({{0.2, 0.1}, -std::numbers::pi / 2 + 0.3}, m, kDrive);
  EXPECT_LT(turn_radps(d), 0.0);
  EXPECT_NEAR(forward_mps(d), 0.0, 1e-12);
  // Within the tolerance: still.
  EXPECT_EQ(follow({{0.2, 0.1}, std::numbers::pi / 2 + 0.05}, m, kDrive), WheelCommand{});
  EXPECT_EQ(follow({{0.2, 0.1}, -std::numbers::pi / 2 - 0.05}, m, kDrive), WheelCommand{});
}

TEST(Follow, ArrivesAndAligns) {
  struct Case {
    Pose start;
    Vec2 target;
    double heading;
  };
  const Case cases[] = {{{{-0.4, -0.3}, 0.0}, {0.2, 0.1}, std::numbers::pi / 2},
                        {{{0.3, 0.3}, 2.5}, {-0.2, 0.0}, 0.0},
                        {{{0.0, 0.0}, std::numbers::pi}, {0.3, -0.2}, -0.7}};
  for (const Case& k : cases) {
    MotionRequest m = MotionRequest::go_to(k.target);
    m.final_heading_rad = k.heading;
    Pose p = k.start;
    for (int i = 0; i < 240; ++i) p = step(p, follow(p, m, kDrive));
    EXPECT_LT(distance(p.position_m, k.target), 0.03) << k.target.x << ", " << k.target.y;
    double err = std::abs(angle_difference_rad(k.heading, p.heading_rad));
    err = std::min(err, std::numbers::pi - err);  // either end
    EXPECT_LT(err, kDrive.align_tolerance_rad + 0.02) << k.target.x << ", " << k.target.y;
    EXPECT_EQ(follow(p, m, kDrive), WheelCommand{}) << "settled";
  }
}

TEST(Follow, PathIsFollowedThroughItsCorner) {
  MotionRequest m;
  m.kind = MotionRequest::Kind::FollowPath;
  m.path_m = {{-0.5, 0.0}, {0.0, 0.0}, {0.0, 0.4}};
  m.target_m = m.path_m.back();
  Pose p{{-0.5, 0.0}, 0.0};
  Vec2 aim;
  follow(p, m, kDrive, &aim);
  EXPECT_NEAR(aim.x, -0.5 + kDrive.lookahead_m, 1e-12);  // the look-ahead point on the path
  EXPECT_NEAR(aim.y, 0.0, 1e-12);
  double worst = 0.0;
  for (int i = 0; i < 240; ++i) {
    p = step(p, follow(p, m, kDrive));
    // Distance from the path (the two segments).
    const Vec2 q = p.position_m;
    const double d1 = q.x <= 0 ? std::abs(q.y) : q.norm();
    const double d2 = q.y >= 0 && q.y <= 0.4 ? std::abs(q.x) : 1.0;
    worst = std::max(worst, std::min(d1, d2));
  }
  EXPECT_LT(distance(p.position_m, {0.0, 0.4}), 0.03);
  EXPECT_LT(worst, 0.06);  // cuts the corner by less than the look-ahead
}

TEST(Follow, SlowsDownNearTheTarget) {
  const Pose p{{0.0, 0.0}, 0.0};
  const double far = forward_mps(follow(p, MotionRequest::go_to({0.5, 0.0}), kDrive));
  const double near = forward_mps(follow(p, MotionRequest::go_to({0.04, 0.0}), kDrive));
  EXPECT_GT(far, 0.7);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, far / 2);
  // A requested speed is honoured.
  EXPECT_NEAR(forward_mps(follow(p, MotionRequest::go_to({0.5, 0.0}, 0.4), kDrive)), 0.4, 1e-9);
}

// Runs an Approach request on the unicycle until the robot passes the target (or 4 s): where it
// passed nearest, and the direction it was moving there.
struct Passage {
  double miss_m = 1e9;
  double travel_rad = 0.0;
  double nearest_obstacle_m = 1e9;
};
Passage run_approach(Pose p, MotionRequest m) {
  Passage out;
  Vec2 velocity;
  for (int i = 0; i < 240; ++i) {
    m.velocity_mps = velocity;
    const Pose before = p;
    p = step(p, follow(p, m, kDrive));
    velocity = (p.position_m - before.position_m) * (1.0 / test::kFramePeriodS);
    for (const UnivectorObstacle& o : m.obstacles)
      out.nearest_obstacle_m =
          std::min(out.nearest_obstacle_m, distance(p.position_m, o.position_m));
    const double d = distance(p.position_m, m.target_m);
    if (d < out.miss_m && velocity.norm() > 1e-6) {
      out.miss_m = d;
      out.travel_rad = velocity.angle_rad();
    }
    if (out.miss_m < 0.01) break;
  }
  return out;
}

TEST(Approach, ArrivesAtTheTargetMovingAlongTheApproachFromEverySide) {
  // From ahead of the target, beside it and behind it, facing every way: the robot reaches the
  // target moving along +x (either end first: the robot is symmetric).
  for (const Vec2 start : {Vec2{-0.4, 0.0}, Vec2{-0.3, 0.25}, Vec2{0.0, -0.3}, Vec2{0.3, 0.2},
                           Vec2{0.35, -0.05}, Vec2{0.25, 0.0}}) {
    for (const double heading : {0.0, std::numbers::pi / 2, 2.5, -2.0}) {
      const Passage r = run_approach({start, heading}, MotionRequest::approach({0, 0}, 0.0, 0.6));
      EXPECT_LT(r.miss_m, 0.02) << start.x << "," << start.y << " heading " << heading;
      const double along = std::abs(angle_difference_rad(r.travel_rad, 0.0));
      // Within the field's turn limits (the bend fed forward is at most a 4 cm circle).
      EXPECT_LT(std::min(along, std::numbers::pi - along), 0.4)
          << start.x << "," << start.y << " heading " << heading << ": travel " << r.travel_rad;
    }
  }
}

TEST(Approach, StraightBehindTheTargetItDrivesStraightAtFullSpeed) {
  const WheelCommand c =
      follow({{-0.3, 0.0}, 0.0}, MotionRequest::approach({0.0, 0.0}, 0.0, 0.6), kDrive);
  EXPECT_NEAR(forward_mps(c), 0.6, 1e-9);
  EXPECT_NEAR(turn_radps(c), 0.0, 1e-9);
}

TEST(Approach, GoesRoundAnObstacleOnTheWay) {
  MotionRequest m = MotionRequest::approach({0.0, 0.0}, 0.0, 0.6);
  m.obstacles.push_back({{-0.2, 0.01}, {}});
  const Passage r = run_approach({{-0.45, 0.0}, 0.0}, m);
  EXPECT_GT(r.nearest_obstacle_m, 0.03);  // never drives through it
  EXPECT_LT(r.miss_m, 0.03);              // and still arrives
  // Without the obstacle the same run goes straight through where it stood.
  EXPECT_LT(run_approach({{-0.45, 0.0}, 0.0}, MotionRequest::approach({0.0, 0.0}, 0.0, 0.6)).miss_m,
            0.01);
}

}  // namespace
}  // namespace vsss

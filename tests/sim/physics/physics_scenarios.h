// Scenarios the physics tests play under more than one profile (the default "firasim" one and
// "legacy"): each sets blue robot 0 and the ball up, runs, and returns what it measured; each
// profile's test checks the figures it expects.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/geometry/angle.h"
#include "tests/sim/physics/physics_test_support.h"

namespace vsss::sim::test {

// A ball at 2 m/s hits a standing robot's side, aimed at its centre.
struct SideImpact {
  bool hit = false;               // the ball bounced off the robot
  double worst_off_line_m = 0.0;  // how far the robot was pushed off its heading line
  double heading_rad = 0.0;       // its heading afterwards
  double start_heading_rad = 0.0;
};
inline SideImpact side_impact_on_a_standing_robot(PhysicsWorld& world) {
  SideImpact r;
  r.start_heading_rad = std::numbers::pi / 4.0;
  const Vec2 start{-0.2, -0.2};
  world.place_robot(TeamColor::Blue, 0, Pose{start, r.start_heading_rad});
  const Vec2 left = Pose{start, r.start_heading_rad}.forward().perpendicular();
  world.place_ball(start + left * 0.2, left * -2.0);
  for (int i = 0; i < 40; ++i) {
    world.step();
    const Vec2 p = world.robot(TeamColor::Blue, 0).pose.position_m;
    r.worst_off_line_m = std::max(r.worst_off_line_m, std::abs((p - start).dot(left)));
    r.hit = r.hit || world.ball().velocity_mps.dot(left) > 0.0;
  }
  r.heading_rad = world.robot(TeamColor::Blue, 0).pose.heading_rad;
  return r;
}

// A robot driving at 10 rad/s is hit off-centre by a ball, so that it also turns.
struct DrivingHit {
  double turned_rad = 0.0;   // heading change
  double sideways_m = 0.0;   // summed frame by frame across its own heading
  double forward_mps = 0.0;  // its speed along its heading afterwards
};
inline DrivingHit hit_while_driving(PhysicsWorld& world) {
  const Vec2 start{-0.2, -0.2};
  world.place_robot(TeamColor::Blue, 0, Pose{start, std::numbers::pi / 4.0});
  world.set_command(TeamColor::Blue, 0, {10.0, 10.0});
  const Pose p0 = world.robot(TeamColor::Blue, 0).pose;
  const Vec2 left = p0.forward().perpendicular();
  world.place_ball(start + p0.forward() * 0.02 + left * 0.2, left * -2.0);
  DrivingHit r;
  for (int i = 0; i < 40; ++i) {
    const Pose before = world.robot(TeamColor::Blue, 0).pose;
    world.step();
    const Pose after = world.robot(TeamColor::Blue, 0).pose;
    const double mid_heading =
        before.heading_rad + angle_difference_rad(after.heading_rad, before.heading_rad) / 2.0;
    r.sideways_m += std::abs((after.position_m - before.position_m)
                                 .dot(Vec2::from_polar(1.0, mid_heading).perpendicular()));
  }
  const BodyState s = world.robot(TeamColor::Blue, 0);
  r.turned_rad = angle_difference_rad(s.pose.heading_rad, p0.heading_rad);
  r.forward_mps = s.velocity_mps.dot(s.pose.forward());
  return r;
}

// A robot driven at 30 rad/s straight into the top wall for 2 s: the gap between its face and
// the wall (negative: inside it).
inline double face_gap_pushing_a_wall(PhysicsWorld& world) {
  world.place_robot(TeamColor::Blue, 0, Pose{{0.0, 0.3}, std::numbers::pi / 2.0});
  world.set_command(TeamColor::Blue, 0, {30.0, 30.0});
  run_frames(world, 120);
  return world.field().half_width_m() -
         (world.robot(TeamColor::Blue, 0).pose.position_m.y + world.settings().robot.size_m / 2);
}

// The ball placed at `from` with `velocity_mps`: the first ball_in_goal() that is not 0, and
// the frames it took (0 and 90 when none within 1.5 s).
inline std::pair<int, int> shoot(PhysicsWorld& world, Vec2 from, Vec2 velocity_mps) {
  world.place_ball(from, velocity_mps);
  for (int frames = 1; frames <= 90; ++frames) {
    world.step();
    if (world.ball_in_goal() != 0) return {world.ball_in_goal(), frames};
  }
  return {0, 90};
}

// A ball at 1 m/s toward the right end wall beside the goal: its x speed just before and just
// after the bounce (after = 0 when it never bounced), and whether it ever counted as a goal.
struct EndWallBounce {
  double before_mps = 0.0, after_mps = 0.0;
  bool goal = false;
};
inline EndWallBounce bounce_off_the_end_wall(PhysicsWorld& world) {
  world.place_ball({0.4, 0.35}, {1.0, 0.0});
  EndWallBounce r;
  for (int i = 0; i < 40 && r.after_mps == 0.0; ++i) {
    const double vx = world.ball().velocity_mps.x;
    world.step();
    r.goal = r.goal || world.ball_in_goal() != 0;
    if (vx > 0.0 && world.ball().velocity_mps.x < 0.0) {
      r.before_mps = vx;
      r.after_mps = world.ball().velocity_mps.x;
    }
  }
  return r;
}

}  // namespace vsss::sim::test

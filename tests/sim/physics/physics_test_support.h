// Shared helpers of the physics tests: a world on the 3 vs 3 field, frame stepping, the region a
// body may occupy, and a seeded random scenario.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/physics_world.h"

namespace vsss::sim::test {

inline constexpr double kFrameS = 1.0 / 60.0;

inline void run_frames(PhysicsWorld& world, int frames) {
  for (int i = 0; i < frames; ++i) world.step();
}

// Moves every robot but blue 0 next to the top and bottom walls (clear of x = -0.2 to 0.2 where
// the tests drive), and the ball aside, out of a test's way.
inline void park_other_robots(PhysicsWorld& world) {
  const double xs[] = {-0.6, 0.3, 0.6};
  for (int id = 0; id < 3 && id < world.settings().robots_per_team; ++id) {
    world.place_robot(TeamColor::Yellow, id, Pose{{xs[id], -0.58}, 0.0});
    if (id > 0) world.place_robot(TeamColor::Blue, id, Pose{{xs[id], 0.58}, 0.0});
  }
  world.place_ball({0.45, -0.4});
}

// Inside the walls (corner triangles excluded) or inside a goal pocket, with `tolerance_m` of
// slack for Box2D's allowed penetration.
inline bool inside_walls_or_pocket(const FieldGeometry& f, Vec2 p, double tolerance_m) {
  const double ax = std::abs(p.x), ay = std::abs(p.y);
  const double hx = f.half_length_m(), hy = f.half_width_m();
  const bool in_field = ax <= hx + tolerance_m && ay <= hy + tolerance_m &&
                        (hx - ax) + (hy - ay) >= f.corner_triangle_m - tolerance_m * std::sqrt(2.0);
  const bool in_pocket = ax >= hx - tolerance_m && ax <= hx + f.goal_depth_m + tolerance_m &&
                         ay <= f.goal_width_m / 2.0 + tolerance_m;
  return in_field || in_pocket;
}

// A uniform double in [lo, hi) from raw 64-bit draws (std distributions differ between
// standard libraries; these tests want the same scenario everywhere).
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// A seeded rough match: random wheel speeds up to +-60 rad/s held for random spells, the ball
// kicked at random now and then and put back at the centre after a goal. Calls `each_frame`
// after every step.
template <typename EachFrame>
void random_scenario(PhysicsWorld& world, std::uint64_t seed, int frames, EachFrame each_frame) {
  std::mt19937_64 rng(seed);
  const int n = world.settings().robots_per_team;
  std::vector<int> hold(2 * n, 0);
  int next_kick = 60;
  for (int frame = 0; frame < frames; ++frame) {
    for (int i = 0; i < 2 * n; ++i) {
      if (--hold[i] > 0) continue;
      hold[i] = static_cast<int>(uniform(rng, 10, 120));
      const TeamColor team = i < n ? TeamColor::Blue : TeamColor::Yellow;
      world.set_command(team, i % n, {uniform(rng, -60, 60), uniform(rng, -60, 60)});
    }
    if (--next_kick <= 0) {
      next_kick = static_cast<int>(uniform(rng, 30, 240));
      const double speed = uniform(rng, 0.2, 3.0), dir = uniform(rng, -3.14159, 3.14159);
      world.place_ball(world.ball().pose.position_m, Vec2::from_polar(speed, dir));
    }
    if (world.ball_in_goal() != 0) {
      world.place_ball({0.0, 0.0},
                       Vec2::from_polar(uniform(rng, 0.0, 1.5), uniform(rng, -3.14159, 3.14159)));
    }
    world.step();
    each_frame(frame);
  }
}

}  // namespace vsss::sim::test

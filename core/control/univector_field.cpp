#include "core/control/univector_field.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/geometry/angle.h"

namespace vsss {

namespace {
constexpr double kHalfPi = std::numbers::pi / 2.0;
}  // namespace

double hyperbolic_spiral_rad(Vec2 offset_m, bool counter_clockwise, const UnivectorParams& p) {
  const double theta = offset_m.angle_rad();
  const double rho = offset_m.norm();
  const double turn = rho > p.de_m ? kHalfPi * (2.0 - (p.de_m + p.kr_m) / (rho + p.kr_m))
                                   : kHalfPi * std::sqrt(rho / p.de_m);
  return wrap_angle_rad(counter_clockwise ? theta + turn : theta - turn);
}

double move_to_goal_rad(Vec2 position_m, Vec2 target_m, double approach_rad,
                        const UnivectorParams& p) {
  // In the target's frame, x along the approach: the spiral above the approach line turns
  // counter-clockwise (its circle's lowest point, the target, is crossed moving +x), the one
  // below clockwise.
  const Vec2 q = (position_m - target_m).rotated(-approach_rad);
  const Vec2 above = q - Vec2{0.0, p.de_m}, below = q + Vec2{0.0, p.de_m};
  double local = 0.0;
  // Beside the band, or in it in front of the target (the change to Lim et al., header): the
  // spiral of that side.
  if (q.y >= p.de_m || (q.x > 0.0 && q.y >= 0.0)) {
    local = hyperbolic_spiral_rad(above, true, p);
  } else if (q.y < -p.de_m || q.x > 0.0) {
    local = hyperbolic_spiral_rad(below, false, p);
  } else {
    const double w_above = (q.y + p.de_m) / (2.0 * p.de_m);
    const Vec2 blend = Vec2::from_polar(w_above, hyperbolic_spiral_rad(above, true, p)) +
                       Vec2::from_polar(1.0 - w_above, hyperbolic_spiral_rad(below, false, p));
    local = blend.angle_rad();
  }
  return wrap_angle_rad(local + approach_rad);
}

Vec2 virtual_obstacle_m(const UnivectorObstacle& obstacle, Vec2 robot_position_m,
                        Vec2 robot_velocity_mps, const UnivectorParams& p) {
  const Vec2 shift = (obstacle.velocity_mps - robot_velocity_mps) * p.k0_s;
  const double shift_m = shift.norm();
  const double d = distance(obstacle.position_m, robot_position_m);
  // Never moved past the robot itself: a closing obstacle is met where the robot is, at worst.
  if (shift_m <= d) return obstacle.position_m + shift;
  return obstacle.position_m + shift * (d / shift_m);
}

double avoid_obstacle_rad(Vec2 position_m, Vec2 obstacle_m) {
  return (position_m - obstacle_m).angle_rad();
}

double avoidance_weight(double distance_m, const UnivectorParams& p) {
  if (distance_m <= p.dmin_m) return 1.0;
  const double excess = distance_m - p.dmin_m;
  return std::exp(-excess * excess / (2.0 * p.delta_m * p.delta_m));
}

double univector_rad(Vec2 position_m, Vec2 velocity_mps, Vec2 target_m, double approach_rad,
                     std::span<const UnivectorObstacle> obstacles, const UnivectorParams& p) {
  const double to_goal = move_to_goal_rad(position_m, target_m, approach_rad, p);
  double nearest_m = std::numeric_limits<double>::infinity();
  Vec2 nearest;
  for (const UnivectorObstacle& o : obstacles) {
    const Vec2 v = virtual_obstacle_m(o, position_m, velocity_mps, p);
    const double d = std::max(0.0, distance(v, position_m) - o.radius_m);
    if (d < nearest_m) nearest_m = d, nearest = v;
  }
  if (!std::isfinite(nearest_m)) return to_goal;
  const double away = avoid_obstacle_rad(position_m, nearest);
  const double g = avoidance_weight(nearest_m, p);
  return wrap_angle_rad(to_goal + g * angle_difference_rad(away, to_goal));
}

void append_wall_obstacles(Vec2 position_m, Vec2 target_m, const FieldGeometry& field,
                           double keep_m, std::vector<UnivectorObstacle>& out) {
  const double hx = field.half_length_m(), hy = field.half_width_m();
  const Vec2 p = position_m;
  if (hy - target_m.y > keep_m) out.push_back({{p.x, hy}, {}});
  if (hy + target_m.y > keep_m) out.push_back({{p.x, -hy}, {}});
  if (std::abs(p.y) > field.goal_width_m / 2.0) {
    if (hx - target_m.x > keep_m) out.push_back({{hx, p.y}, {}});
    if (hx + target_m.x > keep_m) out.push_back({{-hx, p.y}, {}});
  }
}

}  // namespace vsss

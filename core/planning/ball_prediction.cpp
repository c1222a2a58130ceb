#include "core/planning/ball_prediction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsss {
namespace {

// More reflections than a ball makes in one prediction horizon; a guard against a degenerate
// corner, never reached on a real field.
constexpr int kMaxBounces = 16;

// The walls as half-planes n . p <= c (n unit, pointing out of the field) for the ball's centre.
struct Wall {
  Vec2 n;
  double c = 0.0;
  bool end_wall = false;  // x = +-L/2: open where the goal mouth is
};

}  // namespace

BallPrediction predict_ball(const FieldGeometry& field, Vec2 position_m, Vec2 velocity_mps,
                            double horizon_s, double friction_mps2, bool wall_bounces) {
  const double speed_mps = velocity_mps.norm();
  if (!(horizon_s > 0.0) || !(speed_mps > 0.0)) return {position_m, velocity_mps};

  // Constant deceleration until the ball stops; negative friction is read as none.
  const double decel_mps2 = std::max(0.0, friction_mps2);
  double travel_m = speed_mps * horizon_s;
  double final_speed_mps = speed_mps;
  if (decel_mps2 > 0.0) {
    const double stop_s = speed_mps / decel_mps2;
    if (horizon_s >= stop_s) {
      travel_m = speed_mps * speed_mps / (2.0 * decel_mps2);
      final_speed_mps = 0.0;
    } else {
      travel_m = speed_mps * horizon_s - 0.5 * decel_mps2 * horizon_s * horizon_s;
      final_speed_mps = speed_mps - decel_mps2 * horizon_s;
    }
  }

  Vec2 p = position_m;
  Vec2 u = velocity_mps / speed_mps;
  if (wall_bounces) {
    const double r = field.ball_radius_m;
    const double hx = field.half_length_m(), hy = field.half_width_m();
    const double diagonal = (hx + hy - field.corner_triangle_m) / std::numbers::sqrt2 - r;
    const double inv_sqrt2 = 1.0 / std::numbers::sqrt2;
    const Wall walls[] = {
        {{0, 1}, hy - r, false},
        {{0, -1}, hy - r, false},
        {{1, 0}, hx - r, true},
        {{-1, 0}, hx - r, true},
        {{inv_sqrt2, inv_sqrt2}, diagonal, false},
        {{-inv_sqrt2, inv_sqrt2}, diagonal, false},
        {{inv_sqrt2, -inv_sqrt2}, diagonal, false},
        {{-inv_sqrt2, -inv_sqrt2}, diagonal, false},
    };
    const double mouth_half_m = field.goal_width_m / 2.0 - r;
    double remaining_m = travel_m;
    // Past an end line the ball is in the goal: play stops, nothing deflects it any more.
    bool in_goal = std::abs(p.x) > hx;
    for (int bounce = 0; bounce < kMaxBounces && remaining_m > 0.0 && !in_goal; ++bounce) {
      const Wall* hit = nullptr;
      double hit_m = remaining_m;
      for (const Wall& w : walls) {
        const double closing = w.n.dot(u);
        if (closing <= 0.0) continue;
        const double s = std::max(0.0, (w.c - w.n.dot(p)) / closing);
        if (s < hit_m) {
          hit_m = s;
          hit = &w;
        }
      }
      if (hit == nullptr) break;
      p += u * hit_m;
      remaining_m -= hit_m;
      if (hit->end_wall && std::abs(p.y) <= mouth_half_m) {
        in_goal = true;
        break;
      }
      u -= hit->n * (2.0 * hit->n.dot(u));  // elastic: friction alone takes speed away
    }
    travel_m = remaining_m;
  }
  return {p + u * travel_m, u * final_speed_mps};
}

std::optional<std::pair<double, double>> ball_line_crossing(Vec2 position_m, Vec2 velocity_mps,
                                                            double line_x_m) {
  if (velocity_mps.x == 0.0) return std::nullopt;
  const double t_s = (line_x_m - position_m.x) / velocity_mps.x;
  if (!(t_s >= 0.0)) return std::nullopt;  // moving away (or not a number)
  return std::make_pair(position_m.y + velocity_mps.y * t_s, t_s);
}

}  // namespace vsss

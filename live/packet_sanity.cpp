#include "live/packet_sanity.h"

#include <fmt/core.h>

#include <cmath>
#include <set>

namespace vsss::live {

namespace {

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

std::optional<std::string> check_position(const char* what, Vec2 p, const FieldGeometry& field,
                                          const SanityLimits& limits) {
  if (!finite(p)) return fmt::format("{}: position not finite", what);
  // The goals reach past the walls: the margin counts from the back of the goal.
  const double max_x = field.half_length_m() + field.goal_depth_m + limits.outside_field_m;
  const double max_y = field.half_width_m() + limits.outside_field_m;
  if (std::abs(p.x) > max_x || std::abs(p.y) > max_y)
    return fmt::format("{}: position ({:.3f}, {:.3f}) m far outside the field", what, p.x, p.y);
  return std::nullopt;
}

std::optional<std::string> check_velocity(const char* what, Vec2 v, const SanityLimits& limits) {
  if (!finite(v)) return fmt::format("{}: velocity not finite", what);
  if (std::hypot(v.x, v.y) > limits.max_speed_mps)
    return fmt::format("{}: speed {:.1f} m/s", what, std::hypot(v.x, v.y));
  return std::nullopt;
}

}  // namespace

std::optional<std::string> absurd_vision(const VisionPacket& packet, const FieldGeometry& field,
                                         const SanityLimits& limits) {
  const Frame& f = packet.frame;
  if (auto e = check_position("ball", f.ball.position_m, field, limits)) return e;
  if (auto e = check_velocity("ball", f.ball.velocity_mps, limits)) return e;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    const auto& robots = f.team(team);
    if (robots.size() > limits.max_robots_per_team)
      return fmt::format("{} robots for {}", robots.size(), to_string(team));
    std::set<int> ids;
    for (const RobotObservation& r : robots) {
      const std::string what = fmt::format("{} robot {}", to_string(team), r.id);
      if (r.id < 0 || r.id > limits.max_robot_id) return fmt::format("{}: bad id", what);
      if (!ids.insert(r.id).second) return fmt::format("{}: listed twice", what);
      if (auto e = check_position(what.c_str(), r.pose.position_m, field, limits)) return e;
      if (!std::isfinite(r.pose.heading_rad) ||
          std::abs(r.pose.heading_rad) > limits.max_abs_angle_rad)
        return fmt::format("{}: orientation {}", what, r.pose.heading_rad);
      if (auto e = check_velocity(what.c_str(), r.velocity_mps, limits)) return e;
      if (!std::isfinite(r.angular_velocity_radps) ||
          std::abs(r.angular_velocity_radps) > limits.max_angular_radps)
        return fmt::format("{}: angular speed {}", what, r.angular_velocity_radps);
    }
  }
  if (packet.field) {
    const FiraField& g = *packet.field;
    for (double v : {g.width_m, g.length_m, g.goal_width_m, g.goal_depth_m, g.center_radius_m,
                     g.penalty_width_m, g.penalty_depth_m, g.penalty_point_m})
      if (!std::isfinite(v) || v < 0.0 || v > 100.0)
        return fmt::format("field geometry value {}", v);
  }
  return std::nullopt;
}

std::optional<std::string> absurd_referee(const RefereeCommand& c) {
  const int foul = static_cast<int>(c.foul), team = static_cast<int>(c.team),
            quadrant = static_cast<int>(c.quadrant), half = static_cast<int>(c.half);
  // proto3 enums are open: a wire value outside the enum arrives as a plain number.
  if (foul < 0 || foul > 7) return fmt::format("foul {}", foul);
  if (team < 0 || team > 2) return fmt::format("team colour {}", team);
  if (quadrant < 0 || quadrant > 4) return fmt::format("quadrant {}", quadrant);
  if (half < 0 || half > 5) return fmt::format("half {}", half);
  if (!std::isfinite(c.timestamp_s)) return std::string("timestamp not finite");
  return std::nullopt;
}

}  // namespace vsss::live

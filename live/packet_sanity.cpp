#include "live/packet_sanity.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace vsss::live {

namespace {

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

struct Problem {
  DropReason reason;
  std::string detail;
};

std::optional<Problem> check_position(Vec2 p, const FieldGeometry& field,
                                      const SanityLimits& limits) {
  if (!finite(p)) return Problem{DropReason::NotFinite, "position not finite"};
  // The goals reach past the walls: the margin counts from the back of the goal.
  const double max_x = field.half_length_m() + field.goal_depth_m + limits.outside_field_m;
  const double max_y = field.half_width_m() + limits.outside_field_m;
  if (std::abs(p.x) > max_x || std::abs(p.y) > max_y)
    return Problem{DropReason::FarOutside,
                   fmt::format("position ({:.3f}, {:.3f}) m far outside the field", p.x, p.y)};
  return std::nullopt;
}

std::optional<Problem> check_velocity(Vec2 v, const SanityLimits& limits) {
  if (!finite(v)) return Problem{DropReason::NotFinite, "velocity not finite"};
  if (std::hypot(v.x, v.y) > limits.max_speed_mps)
    return Problem{DropReason::TooFast, fmt::format("speed {:.1f} m/s", std::hypot(v.x, v.y))};
  return std::nullopt;
}

std::optional<Problem> check_robot(const RobotObservation& r, const FieldGeometry& field,
                                   const SanityLimits& limits) {
  if (r.id < 0 || r.id > limits.max_robot_id) return Problem{DropReason::BadId, "bad id"};
  if (auto e = check_position(r.pose.position_m, field, limits)) return e;
  if (!std::isfinite(r.pose.heading_rad))
    return Problem{DropReason::NotFinite, "orientation not finite"};
  if (std::abs(r.pose.heading_rad) > limits.max_abs_angle_rad)
    return Problem{DropReason::BadAngle, fmt::format("orientation {}", r.pose.heading_rad)};
  if (auto e = check_velocity(r.velocity_mps, limits)) return e;
  if (!std::isfinite(r.angular_velocity_radps))
    return Problem{DropReason::NotFinite, "angular speed not finite"};
  if (std::abs(r.angular_velocity_radps) > limits.max_angular_radps)
    return Problem{DropReason::TooFast, fmt::format("angular speed {}", r.angular_velocity_radps)};
  return std::nullopt;
}

}  // namespace

const char* to_string(DropReason r) {
  switch (r) {
    case DropReason::NotFinite: return "not_finite";
    case DropReason::FarOutside: return "far_outside";
    case DropReason::TooFast: return "too_fast";
    case DropReason::BadAngle: return "bad_angle";
    case DropReason::BadId: return "bad_id";
    case DropReason::ListedTwice: return "listed_twice";
  }
  return "?";
}

std::string DroppedDetection::key() const {
  return fmt::format("{}.{}", ball ? "ball" : "robot", to_string(reason));
}

std::vector<DroppedDetection> drop_absurd_detections(VisionPacket& packet,
                                                     const FieldGeometry& field,
                                                     const SanityLimits& limits) {
  std::vector<DroppedDetection> dropped;
  Frame& f = packet.frame;
  if (f.ball.seen) {
    auto e = check_position(f.ball.position_m, field, limits);
    if (!e && f.ball.has_velocity) e = check_velocity(f.ball.velocity_mps, limits);
    if (e) {
      dropped.push_back({true, TeamColor::None, -1, e->reason, "ball: " + e->detail});
      f.ball = BallObservation{};
    }
  }
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    std::vector<RobotObservation>& robots = f.team(team);
    std::map<int, int> listed;  // id -> detections (ordered: deterministic)
    for (const RobotObservation& r : robots) ++listed[r.id];
    std::vector<RobotObservation> kept;
    kept.reserve(robots.size());
    for (const RobotObservation& r : robots) {
      const std::string what = fmt::format("{} robot {}", to_string(team), r.id);
      std::optional<Problem> e = check_robot(r, field, limits);
      if (!e && listed[r.id] > 1) e = Problem{DropReason::ListedTwice, "listed twice"};
      if (e)
        dropped.push_back({false, team, r.id, e->reason, what + ": " + e->detail});
      else
        kept.push_back(r);
    }
    robots = std::move(kept);
  }
  return dropped;
}

std::optional<std::string> absurd_vision(const VisionPacket& packet, const SanityLimits& limits) {
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
    if (packet.frame.team(team).size() > limits.max_robots_per_team)
      return fmt::format("{} robots for {}", packet.frame.team(team).size(), to_string(team));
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

#include "core/control/differential_drive.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/geometry/angle.h"

namespace vsss {

WheelCommand wheels_from_twist(double v_mps, double w_radps, const DriveSettings& s) {
  double left = (v_mps - w_radps * s.half_track_m) / s.wheel_radius_m;
  double right = (v_mps + w_radps * s.half_track_m) / s.wheel_radius_m;
  const double biggest = std::max(std::abs(left), std::abs(right));
  if (biggest > s.max_wheel_radps) {
    const double k = s.max_wheel_radps / biggest;
    left *= k;
    right *= k;
  }
  return {left, right};
}

namespace {

// The point `lookahead` ahead along the path from the point of the path closest to the robot.
Vec2 pursuit_point(const std::vector<Vec2>& path, Vec2 robot, double lookahead) {
  if (path.size() < 2) return path.empty() ? robot : path.back();
  std::size_t best_seg = 0;
  double best_t = 0, best_d = 1e300;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], ab = path[i + 1] - path[i];
    const double len2 = ab.squared_norm();
    const double t = len2 > 0 ? std::clamp((robot - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + ab * t - robot).squared_norm();
    if (d < best_d) best_d = d, best_seg = i, best_t = t;
  }
  double remaining = lookahead;
  Vec2 p = path[best_seg] + (path[best_seg + 1] - path[best_seg]) * best_t;
  for (std::size_t i = best_seg; i + 1 < path.size(); ++i) {
    const Vec2 to_end = path[i + 1] - p;
    const double len = to_end.norm();
    if (len >= remaining) return p + to_end * (remaining / len);
    remaining -= len;
    p = path[i + 1];
  }
  return path.back();
}

// Drives along `direction_rad`, forwards or backwards, turning by `curvature_radpm` (the path's
// own bend, fed forward) and correcting the heading error. A robot already moving one way
// (`moving_sign`: +1 forwards, -1 backwards, 0 barely moving) keeps that way until the direction
// is reverse_hysteresis_rad past the side: at a right angle to the field the choice would
// otherwise flip every frame and the robot rock on the spot.
WheelCommand steer(const Pose& pose, double direction_rad, double speed_mps, double curvature_radpm,
                   bool allow_reverse, double moving_sign, const DriveSettings& s) {
  double error = angle_difference_rad(direction_rad, pose.heading_rad);
  double sign = 1.0;
  const double side = std::numbers::pi / 2 + moving_sign * s.reverse_hysteresis_rad;
  if (allow_reverse && std::abs(error) > side) {
    sign = -1.0;
    error = wrap_angle_rad(error + std::numbers::pi);
  }
  // Turn first when the heading is far off; full speed when aligned.
  const double v = sign * speed_mps * std::max(0.0, std::cos(error));
  const double w = std::clamp(curvature_radpm * std::abs(v) + s.heading_gain * error,
                              -s.max_turn_radps, s.max_turn_radps);
  return wheels_from_twist(v, w, s);
}

// Which way the robot is moving along its heading (steer's moving_sign), from the velocity the
// request carries (zero when the requester gave none: no hysteresis then).
double moving_sign(const Pose& pose, const MotionRequest& r, const DriveSettings& s) {
  const double along = r.velocity_mps.dot(pose.forward());
  return along > s.moving_mps ? 1.0 : along < -s.moving_mps ? -1.0 : 0.0;
}

// Drives toward `aim`, forwards or backwards, slowing near `final_target`.
WheelCommand drive_to(const Pose& pose, Vec2 aim, Vec2 final_target, double cruise_mps,
                      bool allow_reverse, double moving_sign, const DriveSettings& s) {
  const double remaining = distance(pose.position_m, final_target);
  const double speed = cruise_mps * std::min(1.0, remaining / s.slow_radius_m + 0.15);
  return steer(pose, (aim - pose.position_m).angle_rad(), speed, 0.0, allow_reverse, moving_sign,
               s);
}

// Near the keep-out box (outside it), the part of `direction` into the box is taken away: the
// robot slides along it, toward the side of `target_m`.
std::optional<double> along_box(Vec2 p, double direction_rad, Vec2 target_m,
                                const KeepOutBox& box) {
  const Vec2 nearest{std::clamp(p.x, box.min_m.x, box.max_m.x),
                     std::clamp(p.y, box.min_m.y, box.max_m.y)};
  const Vec2 out = p - nearest;
  const double gap = out.norm();
  if (gap <= 0.0 || gap >= box.margin_m) return std::nullopt;  // inside (it leaves) or clear
  const Vec2 n = out * (1.0 / gap);
  Vec2 d = Vec2::from_polar(1.0, direction_rad);
  const double into = d.dot(n);
  if (into >= 0.0) return std::nullopt;
  d = d - n * into;
  if (d.squared_norm() < 1e-12) {
    const Vec2 t = n.perpendicular();
    d = t.dot(target_m - p) >= 0.0 ? t : t * -1.0;
  }
  return d.angle_rad();
}

WheelCommand approach(const Pose& pose, const MotionRequest& r, double cruise_mps,
                      const DriveSettings& s, Vec2* aim_m) {
  const Vec2 at = pose.position_m + r.velocity_mps * s.field_lookahead_s;
  auto field = [&](Vec2 p) {
    return univector_rad(p, r.velocity_mps, r.target_m, r.approach_rad, r.obstacles, s.field);
  };
  double direction = field(at);
  const Vec2 further = at + Vec2::from_polar(s.curvature_step_m, direction);
  const double most = 1.0 / s.min_turn_radius_m;
  double curvature =
      std::clamp(angle_difference_rad(field(further), direction) / s.curvature_step_m, -most, most);
  if (r.keep_out) {
    if (const auto slid = along_box(pose.position_m, direction, r.target_m, *r.keep_out)) {
      direction = *slid;
      curvature = 0.0;  // the field's bend would turn it back in
    }
  }
  if (aim_m) *aim_m = pose.position_m + Vec2::from_polar(s.lookahead_m, direction);
  return steer(pose, direction, cruise_mps, curvature, r.allow_reverse, moving_sign(pose, r, s), s);
}

WheelCommand align(const Pose& pose, double heading, const DriveSettings& s) {
  // Symmetric robot: either end may face `heading`.
  double error = angle_difference_rad(heading, pose.heading_rad);
  if (std::abs(error) > std::numbers::pi / 2) error = wrap_angle_rad(error + std::numbers::pi);
  if (std::abs(error) < s.align_tolerance_rad) return {};
  const double w = std::clamp(s.heading_gain * error, -s.max_turn_radps, s.max_turn_radps);
  return wheels_from_twist(0.0, w, s);
}

}  // namespace

WheelCommand follow(const Pose& pose, const MotionRequest& r, const DriveSettings& s, Vec2* aim_m) {
  const double cruise = r.speed_mps > 0 ? r.speed_mps : s.max_speed_mps;
  auto report = [&](Vec2 p) {
    if (aim_m) *aim_m = p;
  };
  switch (r.kind) {
    case MotionRequest::Kind::Stop: report(pose.position_m); return {};
    case MotionRequest::Kind::Spin:
      report(pose.position_m);
      return wheels_from_twist(0.0, r.spin_radps, s);
    case MotionRequest::Kind::Approach: return approach(pose, r, cruise, s, aim_m);
    case MotionRequest::Kind::Drive:
      report(pose.position_m + pose.forward() * r.v_mps);
      return wheels_from_twist(r.v_mps, r.w_radps, s);
    case MotionRequest::Kind::GoTo:
    case MotionRequest::Kind::FollowPath: {
      const Vec2 end =
          r.kind == MotionRequest::Kind::GoTo || r.path_m.empty() ? r.target_m : r.path_m.back();
      if (distance(pose.position_m, end) < s.arrive_radius_m) {
        report(end);
        return r.final_heading_rad ? align(pose, *r.final_heading_rad, s) : WheelCommand{};
      }
      const Vec2 aim = r.kind == MotionRequest::Kind::GoTo
                           ? end
                           : pursuit_point(r.path_m, pose.position_m, s.lookahead_m);
      report(aim);
      return drive_to(pose, aim, end, cruise, r.allow_reverse, moving_sign(pose, r, s), s);
    }
  }
  return {};
}

}  // namespace vsss

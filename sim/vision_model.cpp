#include "sim/vision_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"

namespace vsss::sim {
namespace {

// A frame in which no detection arrived: ids kept, nothing seen, nothing known.
Frame nothing_seen(const Frame& like) {
  Frame out;
  out.number = like.number;
  out.time_s = like.time_s;
  for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
    for (const RobotObservation& r : like.team(team)) {
      RobotObservation blank;
      blank.id = r.id;
      out.team(team).push_back(blank);
    }
  }
  return out;
}

}  // namespace

VisionModel::VisionModel(VisionNoise noise)
    : noise_(noise),
      rng_(noise.seed),
      delay_line_(static_cast<std::size_t>(std::max(noise.latency_frames, 0)) + 1) {}

double VisionModel::uniform() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;
}

double VisionModel::gaussian() {
  // Box-Muller; 1 - u keeps the logarithm's argument in (0, 1].
  const double u1 = 1.0 - uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Frame VisionModel::corrupt(const Frame& perfect) {
  Frame out = perfect;
  // Every detection takes the same number of draws whatever happens to it, so one dropped
  // detection does not change the noise of all the others.
  {
    BallObservation& b = out.ball;
    const bool dropped = uniform() < noise_.drop_probability;
    const double ex = gaussian() * noise_.position_sigma_m;
    const double ey = gaussian() * noise_.position_sigma_m;
    if (dropped || !b.seen) {
      b = BallObservation{};
    } else {
      b.position_m += Vec2{ex, ey};
      b.has_velocity = false;
      b.velocity_mps = {};
    }
  }
  for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
    for (RobotObservation& r : out.team(team)) {
      const bool dropped = uniform() < noise_.drop_probability;
      const double ex = gaussian() * noise_.position_sigma_m;
      const double ey = gaussian() * noise_.position_sigma_m;
      const double ea = gaussian() * noise_.angle_sigma_rad;
      if (dropped || !r.seen) {
        RobotObservation blank;
        blank.id = r.id;
        r = blank;
      } else {
        r.pose.position_m += Vec2{ex, ey};
        r.pose.heading_rad = wrap_angle_rad(r.pose.heading_rad + ea);
        r.has_velocity = false;
        r.velocity_mps = {};
        r.angular_velocity_radps = 0.0;
      }
    }
  }
  return out;
}

Frame VisionModel::process(const Frame& perfect) {
  if (!noise_.enabled()) return perfect;
  Frame measured = corrupt(perfect);
  if (delay_line_.size() == 1) return measured;
  delay_line_[next_slot_] = std::move(measured);
  next_slot_ = (next_slot_ + 1) % delay_line_.size();
  frames_in_line_ = std::min(frames_in_line_ + 1, delay_line_.size());
  if (frames_in_line_ < delay_line_.size()) return nothing_seen(perfect);
  // Full ring: the slot to be overwritten next holds the oldest frame, latency_frames ago.
  Frame out = delay_line_[next_slot_];
  out.number = perfect.number;
  out.time_s = perfect.time_s;
  return out;
}

}  // namespace vsss::sim

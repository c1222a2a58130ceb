#include "core/world/synthetic_frames.h"
#include "core/clock/match_timing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsss {

namespace {
std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
}  // namespace

SyntheticFrames::SyntheticFrames(std::uint64_t seed, const FieldGeometry& field,
                                 int robots_per_team)
    : state_(seed), field_(field), robots_per_team_(std::clamp(robots_per_team, 1, 8)) {
  const double hx = field_.half_length_m() - 0.06, hy = field_.half_width_m() - 0.06;
  ball_ = random_mover(hx, hy);
  for (int i = 0; i < robots_per_team_; ++i) {
    yellow_[i] = random_mover(hx, hy);
    blue_[i] = random_mover(hx, hy);
  }
}

double SyntheticFrames::uniform(double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(splitmix(state_) >> 11) * 0x1.0p-53;
}

SyntheticFrames::Mover SyntheticFrames::random_mover(double ex, double ey) {
  Mover m;
  m.centre = {uniform(-ex * 0.5, ex * 0.5), uniform(-ey * 0.5, ey * 0.5)};
  m.amplitude = {uniform(0.1, ex * 0.5), uniform(0.1, ey * 0.5)};
  m.frequency = {uniform(0.05, 0.4), uniform(0.05, 0.4)};
  m.phase = {uniform(0, 2 * std::numbers::pi), uniform(0, 2 * std::numbers::pi)};
  return m;
}

Vec2 SyntheticFrames::at(const Mover& m, double t) const {
  const double w = 2 * std::numbers::pi;
  return {m.centre.x + m.amplitude.x * std::sin(w * m.frequency.x * t + m.phase.x),
          m.centre.y + m.amplitude.y * std::sin(w * m.frequency.y * t + m.phase.y)};
}

Frame SyntheticFrames::next() {
  Frame f;
  f.number = frame_;
  f.time_s = static_cast<double>(frame_) / kCameraRateHz;
  const double t = f.time_s, dt = kCameraPeriodS;
  const double hx = field_.half_length_m() - field_.ball_radius_m;
  const double hy = field_.half_width_m() - field_.ball_radius_m;

  // Every second or so, a special situation: a fast shot at a goal, the ball in a corner or in
  // a goal area, for a while.
  if (frame_ >= next_event_) {
    next_event_ = frame_ + static_cast<std::int64_t>(uniform(40, 120));
    const double kind = uniform(0, 1);
    if (kind < 0.35) {
      shot_from_ = {uniform(-0.3, 0.5), uniform(-0.5, 0.5)};
      const Vec2 goal = {kind < 0.25 ? -field_.half_length_m() : field_.half_length_m(),
                         uniform(-0.2, 0.2)};
      shot_velocity_ = (goal - shot_from_).normalized() * uniform(0.4, 1.5);
    } else if (kind < 0.55) {
      shot_from_ = {uniform(0.6, 0.7) * (kind < 0.45 ? 1 : -1),
                    uniform(0.5, 0.58) * (uniform(0, 1) < 0.5 ? 1 : -1)};
      shot_velocity_ = {};
    } else if (kind < 0.7) {
      shot_from_ = {-field_.half_length_m() + uniform(0.03, 0.14), uniform(-0.3, 0.3)};
      shot_velocity_ = {};
    } else {
      shot_until_ = -1;
      next_event_ = frame_ + 60;
    }
    if (kind < 0.7) shot_until_ = frame_ + static_cast<std::int64_t>(uniform(20, 60));
  }
  Vec2 ball;
  if (frame_ < shot_until_) {
    shot_from_ += shot_velocity_ * dt;
    ball = shot_from_;
  } else {
    ball = at(ball_, t);
  }
  ball = {std::clamp(ball.x, -hx, hx), std::clamp(ball.y, -hy, hy)};
  f.ball.seen = uniform(0, 1) > 0.02;  // a few lost detections
  f.ball.position_m = ball;
  f.ball.has_velocity = false;

  auto robots = [&](Mover* movers, std::vector<RobotObservation>& out) {
    for (int i = 0; i < robots_per_team_; ++i) {
      RobotObservation r;
      r.id = i;
      r.seen = uniform(0, 1) > 0.01;
      const Vec2 p = at(movers[i], t), q = at(movers[i], t + dt);
      r.pose.position_m = {std::clamp(p.x, -hx + 0.02, hx - 0.02),
                           std::clamp(p.y, -hy + 0.02, hy - 0.02)};
      r.pose.heading_rad = (q - p).angle_rad();
      r.has_velocity = true;
      r.velocity_mps = (q - p) / dt;
      out.push_back(r);
    }
  };
  robots(yellow_, f.yellow);
  robots(blue_, f.blue);
  ++frame_;
  return f;
}

}  // namespace vsss

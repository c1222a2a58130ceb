// The one translation unit that includes Eigen (style.md: a heavy dependency in one .cpp).
// Fixed-size matrices only: nothing is allocated per tick, and the same inputs give the same
// bits (no threads, no run-time dispatch; the build turns floating-point contraction off).
#include "core/world/kalman_track.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/angle.h"

namespace vsss {

namespace {

using Vec2d = Eigen::Vector2d;
using Mat2d = Eigen::Matrix2d;

// Axes: x, y, and for a robot its heading. Each axis's state is (position, rate).
constexpr int kAxisX = 0, kAxisY = 1, kAxisHeading = 2;

// What a detection says of one axis.
struct AxisMeasurement {
  double z = 0.0, variance = 0.0;  // position (or heading)
  bool has_rate = false;           // the source reported the rate too
  double rate = 0.0, rate_variance = 0.0;
  bool angle = false;  // the heading: residuals the short way round
};

template <int N>
std::array<AxisMeasurement, N / 2> measurement(const TrackDetection& d, const TrackSettings& s) {
  std::array<AxisMeasurement, N / 2> m;
  const double p = s.position_sigma_m * s.position_sigma_m;
  const double v = s.velocity_sigma_mps * s.velocity_sigma_mps;
  m[kAxisX] = {d.position_m.x, p, d.has_velocity, d.velocity_mps.x, v, false};
  m[kAxisY] = {d.position_m.y, p, d.has_velocity, d.velocity_mps.y, v, false};
  if constexpr (N == 6)
    m[kAxisHeading] = {
        d.heading_rad,     s.heading_sigma_rad * s.heading_sigma_rad,         d.has_velocity,
        d.turn_rate_radps, s.turn_rate_sigma_radps * s.turn_rate_sigma_radps, true};
  return m;
}

double residual(const AxisMeasurement& m, double estimate) {
  return m.angle ? angle_difference_rad(m.z, estimate) : m.z - estimate;
}

// The innovation of one axis: the position row, and the rate row when the source reports one.
struct AxisInnovation {
  double position = 0.0, rate = 0.0;
  Mat2d s = Mat2d::Zero();  // covariance of (position, rate) rows; s(1, 1) unused without a rate
};

AxisInnovation innovation(const Vec2d& x, const Mat2d& p, const AxisMeasurement& m) {
  AxisInnovation in;
  in.position = residual(m, x(0));
  in.s = p;
  in.s(0, 0) += m.variance;
  if (m.has_rate) {
    in.rate = m.rate - x(1);
    in.s(1, 1) += m.rate_variance;
  }
  return in;
}

// The Kalman update of one axis in Joseph form (stays symmetric and positive however the gain
// rounds).
void correct(Eigen::Map<Vec2d>& x, Eigen::Map<Mat2d>& p, const AxisMeasurement& m,
             const AxisInnovation& in) {
  if (!m.has_rate) {
    if (!(in.s(0, 0) > 0.0)) return;
    const Vec2d k = p.col(0) / in.s(0, 0);
    x += k * in.position;
    Mat2d a = Mat2d::Identity();
    a.col(0) -= k;
    const Mat2d joseph = a * p * a.transpose() + k * m.variance * k.transpose();
    p = (joseph + joseph.transpose()) * 0.5;
  } else {
    const double det = in.s.determinant();
    if (!(det > 0.0)) return;
    const Mat2d k = p * in.s.inverse();
    x += k * Vec2d(in.position, in.rate);
    const Mat2d a = Mat2d::Identity() - k;
    const Mat2d r = Vec2d(m.variance, m.rate_variance).asDiagonal();
    const Mat2d joseph = a * p * a.transpose() + k * r * k.transpose();
    p = (joseph + joseph.transpose()) * 0.5;
  }
  if (m.angle) x(0) = wrap_angle_rad(x(0));
}

// Reflects the ball off the wall at +-limit along one axis when the step crossed it (`from` is
// where the ball was), as the physics does: the overshoot comes back scaled by the restitution,
// the velocity reverses and shrinks. Returns the factor on the axis's state (0 without a bounce).
double bounce(Vec2d& axis, double from, double limit, double restitution) {
  const double overshoot = std::abs(axis(0)) - limit;
  if (overshoot <= 0.0 || std::abs(from) > limit) return 0.0;
  const double side = axis(0) > 0.0 ? 1.0 : -1.0;
  axis(0) = side * (limit - restitution * overshoot);
  axis(1) = -restitution * axis(1);
  return -restitution;
}

// White acceleration noise over `dt`: [dt^4/4, dt^3/2; dt^3/2, dt^2] sigma^2.
Mat2d white_acceleration(double dt, double sigma) {
  const double s2 = sigma * sigma, dt2 = dt * dt;
  Mat2d q;
  q << s2 * dt2 * dt2 / 4.0, s2 * dt2 * dt / 2.0, s2 * dt2 * dt / 2.0, s2 * dt2;
  return q;
}

// The model over `dt` for the axes of one Gaussian: the means, and the covariances when
// `with_covariance`.
template <int N, typename Axes>
void predict(Axes& axes, double dt, const TrackSettings& s, bool with_covariance) {
  if (!(dt > 0.0)) return;
  constexpr int kAxes = N / 2;
  std::array<Vec2d, kAxes> x;
  for (int a = 0; a < kAxes; ++a) x[a] = Eigen::Map<const Vec2d>(axes[a].x.data());
  std::array<Vec2d, kAxes> next;
  for (int a = 0; a < kAxes; ++a) next[a] = Vec2d(x[a](0) + x[a](1) * dt, x[a](1));
  std::array<double, kAxes> scale;  // the bounce's factor on each axis's state (1: none)
  scale.fill(1.0);
  if constexpr (N == 4) {
    // Rolling: the speed drops by a constant deceleration, and stops at zero.
    const double vx = x[kAxisX](1), vy = x[kAxisY](1), speed = std::hypot(vx, vy);
    if (speed > 0.0 && s.rolling_decel_mps2 > 0.0) {
      const double t = std::min(dt, speed / s.rolling_decel_mps2);
      const double travelled = speed * t - 0.5 * s.rolling_decel_mps2 * t * t;
      const double slowed = std::max(0.0, speed - s.rolling_decel_mps2 * t);
      next[kAxisX] = Vec2d(x[kAxisX](0) + vx / speed * travelled, vx / speed * slowed);
      next[kAxisY] = Vec2d(x[kAxisY](0) + vy / speed * travelled, vy / speed * slowed);
    }
    const FieldGeometry& g = s.field;
    const double r = g.ball_radius_m;
    if (const double f =
            bounce(next[kAxisY], x[kAxisY](0), g.half_width_m() - r, s.wall_restitution);
        f != 0.0)
      scale[kAxisY] = f;
    // The end walls beside the goal mouth; through the mouth, the back of the goal.
    const bool in_mouth = std::abs(next[kAxisY](0)) < g.goal_width_m / 2.0 - r;
    if (const double f =
            bounce(next[kAxisX], x[kAxisX](0),
                   g.half_length_m() + (in_mouth ? g.goal_depth_m : 0.0) - r, s.wall_restitution);
        f != 0.0)
      scale[kAxisX] = f;
  } else {
    next[kAxisHeading](0) = wrap_angle_rad(next[kAxisHeading](0));
  }
  for (int a = 0; a < kAxes; ++a) {
    Eigen::Map<Vec2d>(axes[a].x.data()) = next[a];
    if (!with_covariance) continue;
    Eigen::Map<Mat2d> p(axes[a].p.data());
    Mat2d f = Mat2d::Identity();
    f(0, 1) = dt;
    const double sigma = a == kAxisHeading ? s.angular_accel_sigma_radps2 : s.accel_sigma_mps2;
    p = (f * p * f.transpose() + white_acceleration(dt, sigma)) * (scale[a] * scale[a]);
  }
}

}  // namespace

template <int N>
bool KalmanTrack<N>::restarts_at(int which, std::int64_t frame) const {
  if (!has_frame_) return false;
  const std::int64_t half = std::max(1, settings_.memory_frames / 2), period = 2 * half;
  // Floor division, so that the phase is right for any frame number.
  auto phase = [&](std::int64_t n) {
    const std::int64_t v = n + which * half;
    return v >= 0 ? v / period : -((-v + period - 1) / period);
  };
  return phase(frame) != phase(frame_);
}

template <int N>
TrackVerdict KalmanTrack<N>::step(Filter& f, std::int64_t frame, double dt, const TrackDetection* d,
                                  bool gate_open) const {
  const TrackSettings& s = settings_;
  if (!d) {
    if (f.tracking && ++f.frames_unseen > s.max_frames_unseen) f.tracking = false;
    if (f.has_candidate && ++f.candidate_unseen > s.max_frames_unseen) f.has_candidate = false;
    return TrackVerdict::None;
  }
  const auto m = measurement<N>(*d, s);
  // Uses `d` on `g` if it is inside the gate; says whether it was.
  auto gated_update = [&](Gaussian& g) {
    std::array<AxisInnovation, kAxes> in;
    double gate2 = 0.0, rate2 = 0.0;
    for (int a = 0; a < kAxes; ++a) {
      const Eigen::Map<const Vec2d> x(g.axes[a].x.data());
      const Eigen::Map<const Mat2d> p(g.axes[a].p.data());
      in[a] = innovation(x, p, m[a]);
      // The gate checks the position (and heading). With a source's rates, against where the
      // object would be had its rate changed to the reported one halfway through the frame: a
      // kick passes (the velocity says the ball was kicked), a position out of line does not.
      const double nu = in[a].position - (m[a].has_rate ? in[a].rate * dt / 2.0 : 0.0);
      gate2 += nu * nu / in[a].s(0, 0);
      if (m[a].has_rate) rate2 += in[a].rate * in[a].rate / in[a].s(1, 1);
    }
    if (!(gate2 <= s.gate_chi2)) return false;
    // A reported velocity the model cannot explain is a manoeuvre (a kick, a collision): the
    // rate's variance grows by the surprise, so the estimate follows the source at once.
    const bool manoeuvre = d->has_velocity && !(rate2 <= s.gate_chi2);
    for (int a = 0; a < kAxes; ++a) {
      Eigen::Map<Vec2d> x(g.axes[a].x.data());
      Eigen::Map<Mat2d> p(g.axes[a].p.data());
      if (manoeuvre) {
        p(1, 1) += in[a].rate * in[a].rate;
        in[a] = innovation(x, p, m[a]);
      }
      correct(x, p, m[a], in[a]);
    }
    return true;
  };
  if (f.tracking && gated_update(f.main)) {
    f.frames_unseen = 0;
    f.has_candidate = false;
    return TrackVerdict::Accepted;
  }
  // Outside the gate, or nothing tracked: the detection starts or extends a candidate.
  const bool was_tracking = f.tracking;
  if (!(f.has_candidate && gated_update(f.candidate))) {
    Gaussian g;
    for (int a = 0; a < kAxes; ++a) {
      const double initial =
          a == kAxisHeading ? s.initial_turn_rate_sigma_radps : s.initial_speed_sigma_mps;
      g.axes[a].x = {m[a].z, m[a].has_rate ? m[a].rate : 0.0};
      g.axes[a].p = {m[a].variance, 0.0, 0.0,
                     m[a].has_rate ? m[a].rate_variance : initial * initial};
    }
    f.candidate = g;
    f.has_candidate = true;
    f.candidate_detections = 0;
  }
  ++f.candidate_detections;
  f.candidate_unseen = 0;
  if (gate_open || f.candidate_detections >= s.confirm_frames) {
    f.tracking = true;
    f.main = f.candidate;
    f.started_frame = frame;
    f.frames_unseen = 0;
    f.has_candidate = false;
    return was_tracking ? TrackVerdict::Jump : TrackVerdict::Started;
  }
  if (f.tracking && ++f.frames_unseen > s.max_frames_unseen) f.tracking = false;
  return was_tracking ? TrackVerdict::Outlier : TrackVerdict::Started;
}

template <int N>
TrackVerdict KalmanTrack<N>::update(std::int64_t frame, double time_s,
                                    const TrackDetection* detection, bool gate_open, bool restart) {
  // Across a long silence the model runs a second at most: the detections after it decide.
  const double dt = has_frame_ ? std::clamp(time_s - time_s_, 0.0, 1.0) : 0.0;
  std::array<TrackVerdict, 2> verdicts{};
  for (int i = 0; i < 2; ++i) {
    Filter& f = filters_[i];
    if (restart || restarts_at(i, frame)) f = Filter{};
    if (f.tracking) predict<N>(f.main.axes, dt, settings_, true);
    if (f.has_candidate) predict<N>(f.candidate.axes, dt, settings_, true);
    verdicts[i] = step(f, frame, dt, detection, gate_open);
  }
  has_frame_ = true;
  frame_ = frame;
  time_s_ = time_s;
  const Filter* c = chosen();
  if (!c) return detection ? TrackVerdict::Started : TrackVerdict::None;
  return verdicts[static_cast<std::size_t>(c - filters_.data())];
}

template <int N>
const typename KalmanTrack<N>::Filter* KalmanTrack<N>::chosen() const {
  // The filter that has run longest; none tracking: the candidate with most detections.
  const Filter* best = nullptr;
  for (const Filter& f : filters_)
    if (f.tracking && (!best || f.started_frame < best->started_frame)) best = &f;
  if (best) return best;
  for (const Filter& f : filters_)
    if (f.has_candidate && (!best || f.candidate_detections > best->candidate_detections))
      best = &f;
  return best;
}

template <int N>
TrackEstimate KalmanTrack<N>::estimate_of(const Gaussian& g) const {
  TrackEstimate e;
  e.present = true;
  e.position_m = {g.axes[kAxisX].x[0], g.axes[kAxisY].x[0]};
  e.velocity_mps = {g.axes[kAxisX].x[1], g.axes[kAxisY].x[1]};
  if constexpr (N == 6) {
    e.heading_rad = g.axes[kAxisHeading].x[0];
    e.turn_rate_radps = g.axes[kAxisHeading].x[1];
  }
  return e;
}

template <int N>
TrackEstimate KalmanTrack<N>::estimate() const {
  const Filter* c = chosen();
  if (!c) return {};
  TrackEstimate e = estimate_of(c->tracking ? c->main : c->candidate);
  e.frames_unseen = c->tracking ? c->frames_unseen : c->candidate_unseen;
  return e;
}

template <int N>
TrackEstimate KalmanTrack<N>::predicted(double step_s, int steps) const {
  const Filter* c = chosen();
  if (!c) return {};
  Gaussian g = c->tracking ? c->main : c->candidate;
  for (int i = 0; i < steps; ++i) predict<N>(g.axes, step_s, settings_, false);
  TrackEstimate e = estimate_of(g);
  e.frames_unseen = c->tracking ? c->frames_unseen : c->candidate_unseen;
  return e;
}

template class KalmanTrack<4>;
template class KalmanTrack<6>;

}  // namespace vsss

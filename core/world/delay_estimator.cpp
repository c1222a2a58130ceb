#include "core/world/delay_estimator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/geometry/angle.h"
#include "core/world/frame_ring.h"
#include "core/world/wheel_model.h"

namespace vsss {

int DelayEstimator::memory_frames(const DelaySettings& s) {
  // A run ending at the centre of the newest speed spans run_frames frames, its commands reach
  // max_frames further back, and the oldest run in the window ends window_frames back.
  return s.window_frames + s.run_frames + s.max_frames + 2 * s.speed_span_frames + 1;
}

DelayEstimator::DelayEstimator(const DelaySettings& settings, const DriveModel& drive,
                               int prior_frames)
    : s_(settings),
      drive_(drive),
      prior_(std::clamp(prior_frames, 0, settings.max_frames)),
      horizon_(prior_frames),
      ring_(static_cast<std::size_t>(memory_frames(settings) + 2)) {}

DelayEstimator::Robot& DelayEstimator::robot(int id) {
  const auto it = std::lower_bound(robots_.begin(), robots_.end(), id,
                                   [](const Robot& r, int v) { return r.id < v; });
  if (it != robots_.end() && it->id == id) return *it;
  Robot fresh;
  fresh.id = id;
  fresh.samples.resize(ring_);
  fresh.speeds.resize(ring_);
  fresh.sent.resize(ring_);
  fresh.runs.resize(ring_);
  return *robots_.insert(it, std::move(fresh));
}

void DelayEstimator::detected(int robot_id, std::int64_t frame, double time_s, const Pose& pose) {
  if (!s_.estimate) return;
  robot(robot_id).samples[frame_slot(frame, ring_)] = {frame, time_s, pose};
}

void DelayEstimator::command_sent(int robot_id, std::int64_t frame, WheelCommand command) {
  if (!s_.estimate) return;
  robot(robot_id).sent[frame_slot(frame, ring_)] = {frame, command};
}

const DelayEstimator::Speeds* DelayEstimator::speeds_at(const Robot& r, std::int64_t frame) const {
  const Speeds& s = r.speeds[frame_slot(frame, ring_)];
  return s.frame == frame ? &s : nullptr;
}

WheelCommand DelayEstimator::sent_at(const Robot& r, std::int64_t frame) const {
  // No command known (before the team started, or a robot it did not command): zero speeds,
  // as the world model's prediction takes it.
  const SentCommand& c = r.sent[frame_slot(frame, ring_)];
  return c.frame == frame ? c.command : WheelCommand{};
}

double DelayEstimator::loss(double residual_mps) const {
  const double a = std::abs(residual_mps), k = s_.loss_scale_mps;
  return a <= k ? a * a / 2.0 : k * (a - k / 2.0);
}

void DelayEstimator::score_run(Robot& r, std::int64_t end_frame) {
  Run& run = r.runs[frame_slot(end_frame, ring_)];
  run.end_frame = end_frame;
  run.cost.clear();
  const std::int64_t start = end_frame - s_.run_frames;
  const Speeds* first = speeds_at(r, start);
  const Sample& a = r.samples[frame_slot(end_frame + s_.speed_span_frames, ring_)];
  const Sample& b = r.samples[frame_slot(start - s_.speed_span_frames, ring_)];
  for (std::int64_t f = start; f <= end_frame; ++f)
    if (const Speeds* m = speeds_at(r, f); m && !m->plausible) return;
  if (!first || a.frame != end_frame + s_.speed_span_frames ||
      b.frame != start - s_.speed_span_frames || a.time_s <= b.time_s)
    return;
  const double dt = (a.time_s - b.time_s) / static_cast<double>(a.frame - b.frame);
  run.cost.assign(static_cast<std::size_t>(s_.max_frames + 1), 0.0);
  // Like is compared with like: a measured speed is the mean over 2 x span frames (a central
  // difference), so the run's speeds are averaged over the same frames (trapezoids), which the
  // instantaneous speed is not where the wheels start or stop accelerating.
  const int span = s_.speed_span_frames;
  const auto steps = static_cast<std::size_t>(s_.run_frames + span);
  int points = 0;
  std::vector<double>& left = scratch_left_;
  std::vector<double>& right = scratch_right_;
  left.assign(steps + 1, 0.0);
  right.assign(steps + 1, 0.0);
  std::vector<double>& left_sum = scratch_left_sum_;
  std::vector<double>& right_sum = scratch_right_sum_;
  left_sum.assign(steps + 1, 0.0);
  right_sum.assign(steps + 1, 0.0);
  for (int h = 0; h <= s_.max_frames; ++h) {
    left[0] = first->left_mps;
    right[0] = first->right_mps;
    for (std::size_t k = 0; k < steps; ++k) {
      // The step from frame f to f + 1 is driven by the command sent h frames before f (the
      // world model's prediction ahead, in reverse).
      const WheelCommand c = sent_at(r, start + static_cast<std::int64_t>(k) - h);
      left[k + 1] = wheel_step(left[k], c.left_radps * drive_.wheel_radius_m, dt, drive_.accel_mps2,
                               drive_.brake_mps2);
      right[k + 1] = wheel_step(right[k], c.right_radps * drive_.wheel_radius_m, dt,
                                drive_.accel_mps2, drive_.brake_mps2);
    }
    // Running sums of the trapezoids: the mean over any 2 x span frames in two lookups.
    for (std::size_t k = 0; k < steps; ++k) {
      left_sum[k + 1] = left_sum[k] + (left[k] + left[k + 1]) / 2.0;
      right_sum[k + 1] = right_sum[k] + (right[k] + right[k + 1]) / 2.0;
    }
    double cost = 0.0;
    points = 0;
    for (int k = 2 * span; k <= static_cast<int>(steps); ++k) {
      const Speeds* m = speeds_at(r, start + k - span);
      if (!m) continue;
      const auto to = static_cast<std::size_t>(k), from = static_cast<std::size_t>(k - 2 * span);
      const double l = (left_sum[to] - left_sum[from]) / (2 * span);
      const double rr = (right_sum[to] - right_sum[from]) / (2 * span);
      cost += loss(l - m->left_mps) + loss(rr - m->right_mps);
      points += 2;
    }
    run.cost[static_cast<std::size_t>(h)] = cost;
  }
  // A run best followed by the longest delay tried is not explained either: a robot slowed by
  // what it pushes looks late, and later still the longer it is held.
  const auto best = std::min_element(run.cost.begin(), run.cost.end());
  if (points == 0 || *best > loss(s_.unexplained_mps) * points || best + 1 == run.cost.end())
    run.cost.clear();
}

void DelayEstimator::end_frame(std::int64_t frame) {
  if (!s_.estimate) return;
  const int span = s_.speed_span_frames;
  const std::int64_t centre = frame - span;
  newest_run_ = centre;
  for (Robot& r : robots_) {
    // The wheels' ground speeds at `centre`, from the detections either side of it.
    const Sample& a = r.samples[frame_slot(frame, ring_)];
    const Sample& b = r.samples[frame_slot(frame - 2 * span, ring_)];
    Speeds& out = r.speeds[frame_slot(centre, ring_)];
    out.frame = -1;
    if (a.frame == frame && b.frame == frame - 2 * span && a.time_s > b.time_s) {
      const double dt = a.time_s - b.time_s;
      const double turn = angle_difference_rad(a.pose.heading_rad, b.pose.heading_rad);
      const double mid = b.pose.heading_rad + turn / 2.0;
      const double forward =
          (a.pose.position_m - b.pose.position_m).dot(Vec2::from_polar(1.0, mid)) / dt;
      const double w = turn / dt * drive_.half_track_m;
      out = {
          centre, forward - w, forward + w,
          std::abs(forward - w) <= s_.max_speed_mps && std::abs(forward + w) <= s_.max_speed_mps};
    }
    score_run(r, centre);
  }
  // The candidates' costs over the window, and the cheapest.
  sum_costs(scratch_total_);
  horizon_ = static_cast<int>(std::min_element(scratch_total_.begin(), scratch_total_.end()) -
                              scratch_total_.begin());
}

std::vector<double> DelayEstimator::costs() const {
  std::vector<double> total;
  sum_costs(total);
  return total;
}

void DelayEstimator::sum_costs(std::vector<double>& total) const {
  total.assign(static_cast<std::size_t>(s_.max_frames + 1), 0.0);
  for (int h = 0; h <= s_.max_frames; ++h)
    total[static_cast<std::size_t>(h)] = s_.prior_cost * std::abs(h - prior_);
  for (const Robot& r : robots_)
    for (const Run& run : r.runs) {
      if (run.cost.empty() || run.end_frame <= newest_run_ - s_.window_frames) continue;
      for (std::size_t h = 0; h < total.size(); ++h) total[h] += run.cost[h];
    }
}

}  // namespace vsss

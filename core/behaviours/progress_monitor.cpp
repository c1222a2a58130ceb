#include "core/behaviours/progress_monitor.h"

#include <algorithm>
#include <cmath>

namespace vsss {

void ProgressMonitor::record(double time_s, const Pose& pose, WheelCommand last_command,
                             bool playing, const ProgressSettings& s) {
  if (!playing) {
    history_.clear();
    recovery_until_s_ = -1e9;
    return;
  }
  history_.push_back({time_s, pose.position_m, pose.heading_rad,
                      (last_command.left_radps + last_command.right_radps) / 2.0});
  // One sample more than the window, so that the oldest one kept is a whole window back.
  while (history_.size() > 2 && history_[1].time_s <= time_s - s.window_s) history_.pop_front();
}

bool ProgressMonitor::stuck(const ProgressSettings& s) const {
  if (history_.size() < 2 || history_.back().time_s - history_.front().time_s < s.window_s - 1e-9)
    return false;
  const Vec2 start = history_.front().position_m;
  std::size_t driving = 0;
  for (const Sample& x : history_) {
    if (distance(x.position_m, start) > s.max_travel_m) return false;
    if (std::abs(x.drive_radps) > s.min_drive_radps) ++driving;
  }
  return static_cast<double>(driving) >= s.min_driving_share * static_cast<double>(history_.size());
}

Vec2 ProgressMonitor::blocked_direction() const {
  if (history_.empty()) return {};
  double drive = 0.0;
  for (const Sample& x : history_) drive += x.drive_radps;
  const Sample& last = history_.back();
  if (drive == 0.0) return {};
  return Vec2::from_polar(drive > 0.0 ? 1.0 : -1.0, last.heading_rad);
}

void ProgressMonitor::start_recovery(double time_s, const ProgressSettings& s) {
  if (recovering(time_s)) return;
  recovery_direction_ = blocked_direction();
  recovery_until_s_ = time_s + s.recovery_s;
}

}  // namespace vsss

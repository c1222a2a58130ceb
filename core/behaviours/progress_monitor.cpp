#include "core/behaviours/progress_monitor.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace vsss {

void ProgressMonitor::record(double time_s, const Pose& pose, WheelCommand last_command,
                             bool playing, const ProgressSettings& s) {
  if (!playing) {
    history_.clear();
    recovery_until_s_ = -1e9;
    return;
  }
  history_.push_back(
      {time_s, pose.position_m, pose.heading_rad,
       (last_command.left_radps + last_command.right_radps) / 2.0,
       std::max(std::abs(last_command.left_radps), std::abs(last_command.right_radps))});
  // One sample more than the window, so that the oldest one kept is a whole window back.
  while (history_.size() > 2 && history_[1].time_s <= time_s - s.window_s) history_.pop_front();
}

bool ProgressMonitor::stuck(const ProgressSettings& s, bool held_spins) const {
  if (history_.size() < 2 || history_.back().time_s - history_.front().time_s < s.window_s - 1e-9)
    return false;
  const Sample& start = history_.front();
  std::size_t driving = 0, trying = 0;
  bool turned = false;
  for (const Sample& x : history_) {
    if (distance(x.position_m, start.position_m) > s.max_travel_m) return false;
    if (std::abs(x.drive_radps) > s.min_drive_radps) ++driving;
    if (x.effort_radps > s.min_drive_radps) ++trying;
    turned =
        turned || std::abs(angle_difference_rad(x.heading_rad, start.heading_rad)) > s.max_turn_rad;
  }
  const double needed = s.min_driving_share * static_cast<double>(history_.size());
  // A spin drives its wheels, not the robot: it is progress while it turns, and only one held
  // still counts, and only when asked.
  return static_cast<double>(driving) >= needed ||
         (held_spins && !turned && static_cast<double>(trying) >= needed);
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

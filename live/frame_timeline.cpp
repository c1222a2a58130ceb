#include "live/frame_timeline.h"

#include <algorithm>

namespace vsss::live {

FrameTimeline::Verdict FrameTimeline::judge(std::uint32_t step_ms) const {
  if (step_ms == 0 || !stepped_) return Verdict::Accept;
  if (step_ms <= last_step_ && last_step_ - step_ms < kRestartBackwardsMs) return Verdict::Stale;
  return Verdict::Accept;
}

double FrameTimeline::accept(std::uint32_t step_ms, double arrival_s) {
  double t;
  if (step_ms == 0) {
    stepped_ = false;
    t = any_ ? std::max(arrival_s, last_time_s_ + 1e-3) : 0.0;
  } else {
    if (!stepped_ || step_ms <= last_step_) {
      // A new epoch: the first stepped frame, or a restarted simulator.
      stepped_ = true;
      epoch_step_ = step_ms;
      epoch_time_s_ = any_ ? last_time_s_ + kNominalPeriodS : 0.0;
    }
    last_step_ = step_ms;
    t = epoch_time_s_ + static_cast<double>(step_ms - epoch_step_) / 1000.0;
  }
  any_ = true;
  last_time_s_ = t;
  return t;
}

}  // namespace vsss::live

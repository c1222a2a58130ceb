// The time of each vision frame as the core receives it, and which packets are stale. FIRASim's
// `step` is simulated time in milliseconds: it gives frames exact, reproducible times (the
// world model estimates velocities from them) and exposes reordered or repeated datagrams. A
// source without steps (step 0) gets times from arrival.
#pragma once

#include <cstdint>
#include "core/clock/match_timing.h"

namespace vsss::live {

class FrameTimeline {
 public:
  enum class Verdict { Accept, Stale };

  // A step this far behind the last one is a restarted simulator, not a late packet.
  static constexpr std::uint32_t kRestartBackwardsMs = 5000;
  static constexpr double kNominalPeriodS = kCameraPeriodS;

  // Whether a packet of `step_ms` is newer than the last accepted one (does not change state).
  Verdict judge(std::uint32_t step_ms) const;
  // Accepts a packet: its frame time, in seconds since the first frame, always increasing.
  // `arrival_s` (since the loop started) is used only when the source gives no step.
  double accept(std::uint32_t step_ms, double arrival_s);

 private:
  bool any_ = false;
  bool stepped_ = false;  // an epoch of stepped frames is running
  std::uint32_t last_step_ = 0;
  std::uint32_t epoch_step_ = 0;
  double epoch_time_s_ = 0.0;
  double last_time_s_ = 0.0;
};

}  // namespace vsss::live

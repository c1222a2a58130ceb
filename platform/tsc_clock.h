// The steady clock read through the processor's time-stamp counter: a reading costs a few
// nanoseconds instead of the 20 to 30 of a virtualised clock_gettime, which matters when every
// behaviour-tree node is timed. Machine-specific (it reads /proc/cpuinfo and calibrates by
// spinning for about 1 ms when constructed), so it lives outside core, which only sees the
// Clock interface (core/clock/clock.h). Falls back to the steady clock where there is no
// invariant TSC.
#pragma once
#include <cstdint>

#include "core/clock/clock.h"

namespace vsss {

class TscClock final : public Clock {
 public:
  TscClock();
  std::int64_t now_ns() const override;

 private:
  SteadyClock steady_;
  std::int64_t base_ns_ = 0;
  std::uint64_t base_tick_ = 0;
  double ns_per_tick_ = 0.0;
};

}  // namespace vsss

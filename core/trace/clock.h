// The clock injected into the core: it measures each part of a tick for the trace and is never
// read by a decision (architecture.md, contract 2).
#pragma once
#include <chrono>
#include <cstdint>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace vsss {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() const = 0;
};

class SteadyClock final : public Clock {
 public:
  std::int64_t now_ns() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

// The steady clock read through the processor's time-stamp counter: a reading costs a few
// nanoseconds instead of the 20 to 30 of a virtualised clock_gettime, which matters when every
// behaviour-tree node is timed. Calibrated against the steady clock when constructed (about
// 1 ms); falls back to the steady clock where there is no invariant TSC.
class TscClock final : public Clock {
 public:
  TscClock();
  std::int64_t now_ns() const override {
#if defined(__x86_64__) || defined(__i386__)
    if (ns_per_tick_ > 0.0)
      return base_ns_ +
             static_cast<std::int64_t>(static_cast<double>(__rdtsc() - base_tick_) * ns_per_tick_);
#endif
    return steady_.now_ns();
  }

 private:
  SteadyClock steady_;
  std::int64_t base_ns_ = 0;
  std::uint64_t base_tick_ = 0;
  double ns_per_tick_ = 0.0;
};

// A clock for tests and re-execution: every reading advances it by a fixed step, so recorded
// durations are reproducible.
class SteppingClock final : public Clock {
 public:
  explicit SteppingClock(std::int64_t step_ns = 1) : step_ns_(step_ns) {}
  std::int64_t now_ns() const override { return now_ += step_ns_; }

 private:
  std::int64_t step_ns_;
  mutable std::int64_t now_ = 0;
};

}  // namespace vsss

// The clock injected into the core: it measures each part of a tick for the trace and is never
// read by a decision (docs/architecture.md, contract 2). Only the interface and the two clocks
// that need nothing of the machine live here; the time-stamp-counter clock that live play and
// the simulator use is machine-specific and lives in platform/tsc_clock.h.
#pragma once
#include <chrono>
#include <cstdint>

namespace vsss {

// Durations are kept in integer nanoseconds; people read them in milliseconds.
constexpr double ns_to_ms(std::int64_t ns) {
  return static_cast<double>(ns) / 1e6;
}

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

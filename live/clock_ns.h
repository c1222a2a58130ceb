// The two clocks live play reads, in nanoseconds: CLOCK_MONOTONIC for intervals (silence,
// timeouts, the serial port's retries) and CLOCK_REALTIME, the clock of the kernel's arrival
// stamps (SO_TIMESTAMPNS), for latency from a packet's arrival.
#pragma once
#include <time.h>

#include <cstdint>

namespace vsss::live {

inline std::int64_t clock_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

inline std::int64_t monotonic_ns() {
  return clock_ns(CLOCK_MONOTONIC);
}

inline std::int64_t realtime_now_ns() {
  return clock_ns(CLOCK_REALTIME);
}

}  // namespace vsss::live

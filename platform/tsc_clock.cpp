#include "platform/tsc_clock.h"

#include <fstream>
#include <string>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace vsss {

namespace {
bool has_invariant_tsc() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("flags", 0) == 0)
      return line.find(" constant_tsc") != std::string::npos &&
             line.find(" nonstop_tsc") != std::string::npos;
  return false;
}
}  // namespace

TscClock::TscClock() {
#if defined(__x86_64__) || defined(__i386__)
  if (!has_invariant_tsc()) return;
  const std::int64_t t0 = steady_.now_ns();
  const std::uint64_t c0 = __rdtsc();
  std::int64_t t1 = t0;
  while (t1 - t0 < 1'000'000) t1 = steady_.now_ns();
  const std::uint64_t c1 = __rdtsc();
  if (c1 <= c0) return;
  ns_per_tick_ = static_cast<double>(t1 - t0) / static_cast<double>(c1 - c0);
  base_ns_ = t0;
  base_tick_ = c0;
#endif
}

std::int64_t TscClock::now_ns() const {
#if defined(__x86_64__) || defined(__i386__)
  if (ns_per_tick_ > 0.0)
    return base_ns_ +
           static_cast<std::int64_t>(static_cast<double>(__rdtsc() - base_tick_) * ns_per_tick_);
#endif
  return steady_.now_ns();
}

}  // namespace vsss

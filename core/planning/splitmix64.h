// splitmix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): the mixer behind rrt_seed() and the planner's sampler. Private to the module.
#pragma once
#include <cstdint>

namespace vsss::planning_detail {

constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// A generator whose whole state is one word, so reseeding it for every call costs nothing.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed = 0) : state_(seed) {}
  void seed(std::uint64_t s) { state_ = s; }
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return splitmix64_mix(state_);
  }
  // Uniform in [0, 1) with 53 random bits: the same doubles on every platform, unlike
  // std::uniform_real_distribution.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

}  // namespace vsss::planning_detail

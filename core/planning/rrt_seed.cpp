#include "core/planning/rrt_planner.h"
#include "core/planning/splitmix64.h"

namespace vsss {

std::uint64_t rrt_seed(std::uint64_t match_seed, std::int64_t frame, int robot_id, int call_index) {
  using planning_detail::splitmix64_mix;
  // Add the golden-ratio increment before each mix, as splitmix64 does, so that zero inputs
  // still give a well-mixed word.
  constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
  std::uint64_t h = splitmix64_mix(match_seed + kGolden);
  h = splitmix64_mix((h ^ static_cast<std::uint64_t>(frame)) + kGolden);
  h = splitmix64_mix((h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(robot_id))) +
                     kGolden);
  h = splitmix64_mix((h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(call_index))) +
                     kGolden);
  return h;
}

}  // namespace vsss

// rrt_seed(): the seeds of a match's calls are distinct and never change between versions (a
// change would make old match logs replay differently).
#include <gtest/gtest.h>

#include <set>

#include "core/planning/planning.h"

namespace vsss {
namespace {

TEST(RrtSeed, SameInputsSameSeed) {
  EXPECT_EQ(rrt_seed(1, 2, 3, 4), rrt_seed(1, 2, 3, 4));
}

TEST(RrtSeed, EveryCallOfAMatchGetsItsOwnSeed) {
  std::set<std::uint64_t> seeds;
  int calls = 0;
  for (std::uint64_t match : {0ull, 1ull, 0xFFFFFFFFFFFFFFFFull}) {
    for (std::int64_t frame = -1; frame < 300; ++frame) {
      for (int robot = 0; robot < 3; ++robot) {
        for (int call = 0; call < 4; ++call) {
          seeds.insert(rrt_seed(match, frame, robot, call));
          ++calls;
        }
      }
    }
  }
  EXPECT_EQ(seeds.size(), static_cast<std::size_t>(calls));
}

TEST(RrtSeed, PinnedValues) {
  // splitmix64 chain, recomputed independently (Python); match logs depend on these values.
  EXPECT_EQ(rrt_seed(0, 0, 0, 0), 2391539541053276776ull);
  EXPECT_EQ(rrt_seed(2024, 3600, 2, 1), 14456412299406812816ull);
}

}  // namespace
}  // namespace vsss

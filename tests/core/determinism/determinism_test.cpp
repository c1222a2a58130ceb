// Contract 1 of docs/architecture.md: the same frames give the same decisions, bit for bit, in
// fresh processes and whatever ran before.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/team/team.h"
#include "core/trace/trace_diff.h"
#include "core/world/synthetic_frames.h"

namespace vsss {
namespace {

constexpr int kFrames = 2000;

// Hash of every decision of both teams over kFrames synthetic frames, folded frame by frame.
std::uint64_t match_hash(std::uint64_t seed, int skip_frames = 0) {
  auto config = std::make_shared<const TeamConfig>(load_team_config("config"));
  SteadyClock clock;  // real durations: they must not matter
  Team yellow(config, {TeamColor::Yellow, true, seed, false}, clock);
  Team blue(config, {TeamColor::Blue, false, seed, false}, clock);
  SyntheticFrames frames(seed, config->field);
  RefereeCommand game_on;
  game_on.foul = Foul::GameOn;
  std::uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < kFrames; ++i) {
    const Frame f = frames.next();
    if (i < skip_frames) continue;
    h = decision_hash(yellow.tick(f, game_on), h);
    h = decision_hash(blue.tick(f, game_on), h);
  }
  return h;
}

TEST(Determinism, SameFramesGiveSameDecisionsInOneProcess) {
  const std::uint64_t a = match_hash(7);
  match_hash(99);  // other work in between: planners, allocations
  EXPECT_EQ(match_hash(7), a);
  EXPECT_NE(match_hash(8), a);  // the hash does see decisions
}

// Run by the parent test in a fresh process: prints the hash.
TEST(Determinism, DISABLED_PrintHash) {
  std::printf("HASH %llu\n", static_cast<unsigned long long>(match_hash(7)));
}

TEST(Determinism, SameFramesGiveSameDecisionsInFreshProcesses) {
  const std::uint64_t here = match_hash(7);
  // This test binary, named before popen's shell would make /proc/self/exe the shell.
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  for (int run = 0; run < 2; ++run) {
    FILE* p = popen(("'" + self +
                     "' --gtest_also_run_disabled_tests "
                     "--gtest_filter=Determinism.DISABLED_PrintHash 2>&1")
                        .c_str(),
                    "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    std::array<char, 256> buf{};
    while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    ASSERT_EQ(pclose(p), 0) << out;
    const auto at = out.find("HASH ");
    ASSERT_NE(at, std::string::npos) << out;
    EXPECT_EQ(std::stoull(out.substr(at + 5)), here) << "run " << run;
  }
}

}  // namespace
}  // namespace vsss

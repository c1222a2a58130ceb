// Determinism as a tested property: the same inputs give the same state bit for bit, twice in
// one process and in two separate processes (this test binary re-runs itself); and the physics
// pinned, as Box2D pins its EXPECTED_HASH: a scripted 600 s input ends in a state whose hash is
// fixed below, so any change to the physics shows at once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/sim/physics/physics_test_support.h"

namespace vsss::sim {
namespace {

constexpr const char* kChildVariable = "VSSS_PHYSICS_HASH_CHILD";

std::uint64_t scenario_hash(std::uint64_t seed, int frames) {
  PhysicsWorld world(FieldGeometry::division_b(), PhysicsSettings{});
  std::uint64_t mixed = 0;
  test::random_scenario(world, seed, frames, [&](int frame) {
    if (frame % 500 == 0)
      mixed = mixed * 31 + world.state_hash();  // the path too, not just the end
  });
  return mixed * 31 + world.state_hash();
}

TEST(PhysicsDeterminism, SameInputsSameBitsInOneProcess) {
  const std::uint64_t a = scenario_hash(7, 3000);
  const std::uint64_t b = scenario_hash(7, 3000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, scenario_hash(8, 3000));  // and the hash does see a different match
}

TEST(PhysicsDeterminism, StateHashSeesEveryBit) {
  PhysicsWorld world(FieldGeometry::division_b(), PhysicsSettings{});
  const std::uint64_t h0 = world.state_hash();
  world.place_ball({0.0, 1e-6});  // a micrometre: a few float ulps at this scale
  EXPECT_NE(world.state_hash(), h0);
  world.place_ball({0.0, 0.0});
  EXPECT_EQ(world.state_hash(), h0);
}

// Run by the test below in a child process; skipped when ctest runs it directly.
TEST(PhysicsDeterminism, ChildPrintsHash) {
  if (std::getenv(kChildVariable) == nullptr) GTEST_SKIP() << "only as the child of the test below";
  std::printf("HASH=%016" PRIx64 "\n", scenario_hash(7, 3000));
}

TEST(PhysicsDeterminism, SameInputsSameBitsInAnotherProcess) {
  // /proc/self/exe must be resolved here: inside popen's shell it would name the shell.
  std::array<char, 4096> exe{};
  const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  ASSERT_GT(n, 0);
  const std::string command = std::string(kChildVariable) + "=1 '" + std::string(exe.data(), n) +
                              "' --gtest_filter=PhysicsDeterminism.ChildPrintsHash 2>&1";
  FILE* child = popen(command.c_str(), "r");
  ASSERT_NE(child, nullptr);
  std::string output;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), child) != nullptr) output += buffer.data();
  ASSERT_EQ(pclose(child), 0) << output;
  const std::size_t at = output.find("HASH=");
  ASSERT_NE(at, std::string::npos) << output;
  const std::uint64_t child_hash = std::stoull(output.substr(at + 5, 16), nullptr, 16);
  EXPECT_EQ(child_hash, scenario_hash(7, 3000));
}

// A whole match's worth of frames (36,000, 600 s at 60 Hz) of random wheel speeds and kicks under
// the default profile. The hash is that of this build (g++ 12, Debian 12, x86-64,
// -ffp-contract=off); another compiler or maths library may round differently. A change to the
// physics changes it on purpose: re-pin it then, and say why in the commit message.
TEST(PhysicsDeterminism, AScriptedMatchEndsInItsPinnedState) {
  constexpr std::uint64_t kExpectedHash = 0xffce8f2f568bfefbull;
  const std::uint64_t hash = scenario_hash(2026, 36'000);
  EXPECT_EQ(hash, kExpectedHash) << "state hash " << std::hex << hash
                                 << ": the physics changed (re-pin only if it was meant to)";
}

}  // namespace
}  // namespace vsss::sim

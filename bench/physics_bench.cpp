// The simulator's physics alone: a whole 600 s match (36,000 camera frames) of 6 robots and the
// ball under random wheel speeds, and the cost of one frame at several substep counts. Target
// (docs/architecture.md, "Budget"): about 1 s per match with 4 substeps.
#include <benchmark/benchmark.h>

#include <random>

#include "sim/physics_world.h"

namespace {

using vsss::FieldGeometry;
using vsss::TeamColor;
using vsss::Vec2;
using vsss::sim::PhysicsSettings;
using vsss::sim::PhysicsWorld;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// A rough match: new random wheel speeds (up to +-60 rad/s) every half second, a random kick
// every two seconds, the ball back to the centre after a goal; so contacts of every kind happen.
void play(PhysicsWorld& world, std::mt19937_64& rng, int frames) {
  for (int frame = 0; frame < frames; ++frame) {
    if (frame % 30 == 0) {
      for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
        for (int id = 0; id < world.settings().robots_per_team; ++id) {
          world.set_command(team, id, {uniform(rng, -60, 60), uniform(rng, -60, 60)});
        }
      }
    }
    if (frame % 120 == 60) {
      world.place_ball(world.ball().pose.position_m,
                       Vec2::from_polar(uniform(rng, 0.2, 3.0), uniform(rng, -3.14, 3.14)));
    }
    if (world.ball_in_goal() != 0) world.place_ball({0.0, 0.0});
    world.step();
  }
}

void BM_PhysicsMatch600s(benchmark::State& state) {
  PhysicsSettings settings;
  settings.substeps = static_cast<int>(state.range(0));
  for (auto _ : state) {
    PhysicsWorld world(FieldGeometry::division_b(), settings);
    std::mt19937_64 rng(1);
    play(world, rng, 36000);
    benchmark::DoNotOptimize(world.state_hash());
  }
  state.SetLabel("36,000 frames, 6 robots + ball");
}
BENCHMARK(BM_PhysicsMatch600s)
    ->Arg(4)
    ->Arg(1)
    ->ArgName("substeps")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_PhysicsFrame(benchmark::State& state) {
  PhysicsSettings settings;
  settings.substeps = static_cast<int>(state.range(0));
  PhysicsWorld world(FieldGeometry::division_b(), settings);
  std::mt19937_64 rng(2);
  play(world, rng, 600);  // into the thick of it first
  for (auto _ : state) play(world, rng, 1);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PhysicsFrame)->Arg(1)->Arg(4)->Arg(8)->ArgName("substeps");

}  // namespace

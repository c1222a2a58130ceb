// Delaunay positioning (Akiyama & Noda 2007) on the shipped assistant calibration: the cost of
// one query (point location without a hint, then the blend), which every tick pays per robot
// that positions, and of loading the file.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "core/clock/match_timing.h"
#include "core/positioning/positioning.h"

namespace {

using namespace vsss;

// `make bench` runs from the repository root; elsewhere, find the file beside this source.
std::string config_path(const std::string& relative) {
  if (std::filesystem::exists(relative)) return relative;
  return (std::filesystem::path(__FILE__).parent_path().parent_path() / relative).string();
}

// Ball positions spread over the field, fixed seed: the same work on every run.
std::vector<Vec2> ball_positions(std::size_t n) {
  const FieldGeometry field;
  std::mt19937 rng(20070701);
  std::uniform_real_distribution<double> x(-field.half_length_m(), field.half_length_m());
  std::uniform_real_distribution<double> y(-field.half_width_m(), field.half_width_m());
  std::vector<Vec2> balls;
  while (balls.size() < n) {
    const Vec2 p{x(rng), y(rng)};
    if (field.contains(p)) balls.push_back(p);
  }
  return balls;
}

void BM_PositioningQuery(benchmark::State& state) {
  const auto positioning =
      DelaunayPositioning::load(config_path("config/positioning/assistant.txt"));
  const auto balls = ball_positions(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(positioning.query(balls[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_PositioningQuery);

// A ball that barely moves between camera frames: the common case in a match.
void BM_PositioningQuerySlowBall(benchmark::State& state) {
  const auto positioning =
      DelaunayPositioning::load(config_path("config/positioning/assistant.txt"));
  double t = 0.0;
  for (auto _ : state) {
    t += vsss::kCameraPeriodS;
    benchmark::DoNotOptimize(positioning.query({0.6 * std::sin(0.3 * t), 0.5 * std::cos(0.2 * t)}));
  }
}
BENCHMARK(BM_PositioningQuerySlowBall);

void BM_PositioningLoad(benchmark::State& state) {
  const std::string path = config_path("config/positioning/assistant.txt");
  for (auto _ : state) benchmark::DoNotOptimize(DelaunayPositioning::load(path));
}
BENCHMARK(BM_PositioningLoad)->Unit(benchmark::kMicrosecond);

}  // namespace

// The world model's update, which every team tick pays once: six robots and the ball through
// their Kalman filters and the prediction ahead, with and without the delay estimate
// (core/world/delay_estimator.h), which adds a free run of the wheel model per own robot and
// candidate delay.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/world/world_model.h"

namespace {

using namespace vsss;

// Frame n of three robots a side driving circles, and the ball rolling between them.
Frame circling(std::int64_t n) {
  Frame f;
  f.number = n;
  f.time_s = static_cast<double>(n) / 60.0;
  const double t = f.time_s;
  for (int i = 0; i < 3; ++i) {
    const double a = 0.9 * t + 2.1 * i;
    RobotObservation y;
    y.id = i;
    y.seen = true;
    y.pose = {{0.3 * std::cos(a) - 0.2, 0.3 * std::sin(a)}, a + 1.5708};
    f.yellow.push_back(y);
    RobotObservation b = y;
    b.pose.position_m.x += 0.4;
    f.blue.push_back(b);
  }
  f.ball = {true, {0.4 * std::sin(0.5 * t), 0.2 * std::cos(0.7 * t)}, false, {}};
  return f;
}

void BM_WorldModelUpdate(benchmark::State& state) {
  WorldModelSettings s;
  s.vision_latency_frames = 2;
  s.command_delay_frames = 2;
  s.delay.estimate = state.range(0) != 0;
  WorldModel w({}, TeamColor::Yellow, false, s);
  RefereeCommand game_on;
  game_on.foul = Foul::GameOn;
  std::int64_t n = 0;
  for (auto _ : state) {
    const Frame f = circling(n);
    benchmark::DoNotOptimize(w.update(f, game_on));
    // Wheel speeds that change every few frames, as a team's do.
    std::vector<SentCommand> sent;
    for (int i = 0; i < 3; ++i)
      sent.push_back({i, {20.0 + 5.0 * static_cast<double>((n / 7 + i) % 4), 25.0}});
    w.commands_sent(n, sent);
    ++n;
  }
  state.SetLabel(s.delay.estimate ? "delay estimated" : "configured delay");
}
BENCHMARK(BM_WorldModelUpdate)->Arg(0)->Arg(1);

}  // namespace

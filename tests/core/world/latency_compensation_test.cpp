// Latency compensation (docs/world-model.md): a frame shows the world vision_latency_frames ago,
// and a command sent now acts command_delay_frames later, so the state the strategy decides on
// is predicted that far ahead: the own robots under the commands actually sent in those frames,
// the ball and the other robots by their models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/world/world_model.h"
#include "tests/support/observations.h"

namespace vsss {
namespace {

constexpr double kRadius = 0.02;  // wheel radius, as in config/strategy.json

// The truth of a robot driving straight along +x (both wheels alike), written independently of
// the world model: each wheel's ground speed approaches its commanded one at 1.26 m/s^2, or
// 6 m/s^2 when slowing down (FIRASim, measured).
struct StraightRobot {
  double x = -0.5, v = 0.0;
  void step(double wheel_radps) {
    const double target = wheel_radps * kRadius;
    const double rate = std::abs(target) < std::abs(v) || target * v < 0 ? 6.0 : 1.26;
    const double next =
        v + std::clamp(target - v, -rate * test::kFramePeriodS, rate * test::kFramePeriodS);
    x += (v + next) / 2 * test::kFramePeriodS;
    v = next;
  }
};

// The command sent at frame n: stand, full speed (40 rad/s: 0.8 m/s), slower, stop.
double wheel_command(int n) {
  if (n < 10) return 0.0;
  if (n < 70) return 40.0;
  if (n < 100) return 15.0;
  return 0.0;
}

struct Error {
  double position_m = 0.0, speed_mps = 0.0;                // the worst
  double steady_position_m = 0.0, steady_speed_mps = 0.0;  // ... at a steady speed
};

// The largest error of the world model's own robot against the truth at the moment the command
// computed on that frame takes effect, over frames 20 to 130.
Error own_robot_error(int latency, int delay, int compensated_latency, int compensated_delay) {
  WorldModelSettings s;
  s.vision_latency_frames = compensated_latency;
  s.command_delay_frames = compensated_delay;
  WorldModel w({}, TeamColor::Yellow, false, s);
  // truth[k]: the robot at frame time k; the command sent at m acts over [m + delay, m + delay +
  // 1].
  std::vector<StraightRobot> truth(1);
  const int frames = 140;
  for (int k = 0; k < frames + delay + 1; ++k) {
    StraightRobot next = truth.back();
    next.step(k - delay >= 0 ? wheel_command(k - delay) : 0.0);
    truth.push_back(next);
  }
  Error worst;
  for (int n = 0; n < frames; ++n) {
    Frame f;
    f.number = n;
    f.time_s = n * test::kFramePeriodS;
    const StraightRobot& seen = truth[static_cast<std::size_t>(std::max(0, n - latency))];
    f.yellow = {test::seen_robot(0, {seen.x, 0.1}, 0.0)};
    const WorldState& state = w.update(f, test::game_on());
    const SentCommand sent{0, {wheel_command(n), wheel_command(n)}};
    w.commands_sent(n, {&sent, 1});
    if (n < 20 || n > 130) continue;
    const StraightRobot& then = truth[static_cast<std::size_t>(n + delay)];
    const RobotState& r = state.allies[0];
    const double dx = std::abs(r.pose.position_m.x - then.x);
    const double dv = std::abs(r.velocity_mps.x - then.v);
    worst.position_m = std::max(worst.position_m, dx);
    worst.speed_mps = std::max(worst.speed_mps, dv);
    // Steady: the same speed over the 10 frames before the image (the filter has settled).
    bool steady = true;
    for (int k = n - latency - 10; k < n + delay; ++k)
      steady = steady && truth[static_cast<std::size_t>(k)].v == then.v;
    if (steady) {
      worst.steady_position_m = std::max(worst.steady_position_m, dx);
      worst.steady_speed_mps = std::max(worst.steady_speed_mps, dv);
    }
  }
  return worst;
}

TEST(LatencyCompensation, AnOwnRobotDrivingStraightIsWhereTheCommandWillFindIt) {
  for (const auto& [latency, delay] : {std::pair{2, 0}, {0, 2}, {2, 2}, {4, 2}}) {
    SCOPED_TRACE("latency " + std::to_string(latency) + ", delay " + std::to_string(delay));
    const Error compensated = own_robot_error(latency, delay, latency, delay);
    // Exact where the speed is steady; while braking at 6 m/s^2 the constant-velocity filter
    // lags the image by a few frames (the commands then drive only the frames ahead of it).
    EXPECT_LT(compensated.steady_position_m, 0.0005);
    EXPECT_LT(compensated.steady_speed_mps, 0.002);
    EXPECT_LT(compensated.position_m, 0.012);
    EXPECT_LT(compensated.speed_mps, 0.2);
    // Without compensation the state lags by latency + delay frames: centimetres at 0.8 m/s.
    const Error ignored = own_robot_error(latency, delay, 0, 0);
    EXPECT_GT(ignored.steady_position_m, 0.8 * (latency + delay) * test::kFramePeriodS * 0.95);
    EXPECT_GT(ignored.position_m, 2.5 * compensated.position_m);
  }
}

TEST(LatencyCompensation, TheBallAndTheOpponentsArePredictedByTheirModels) {
  WorldModelSettings s;
  s.vision_latency_frames = 3;
  s.command_delay_frames = 1;
  WorldModel w({}, TeamColor::Yellow, false, s);
  const double a = s.ball_decel_mps2;
  auto ball_x = [&](double t) { return -0.4 + 1.0 * t - a * t * t / 2; };
  for (int n = 0; n < 60; ++n) {
    Frame f;
    f.number = n;
    f.time_s = n * test::kFramePeriodS;
    const double seen_t = std::max(0, n - 3) * test::kFramePeriodS;
    f.ball = {true, {ball_x(seen_t), 0.2}, false, {}};
    f.blue = {test::seen_robot(1, {0.3 - 0.5 * seen_t, -0.2}, 3.14)};
    const WorldState& state = w.update(f, test::game_on());
    if (n < 30) continue;
    const double then =
        (n + 1) * test::kFramePeriodS;  // the frame shows n - 3; the command acts at n + 1
    EXPECT_NEAR(state.ball.position_m.x, ball_x(then), 0.002) << n;
    EXPECT_NEAR(state.opponents[0].pose.position_m.x, 0.3 - 0.5 * then, 0.002) << n;
  }
}

TEST(LatencyCompensation, NoLatencyNoDelayLeavesTheFilteredState) {
  // The default (our simulator has neither): the estimate is the filter's, commands unused.
  WorldModel a({}, TeamColor::Yellow, false), b({}, TeamColor::Yellow, false);
  for (int n = 0; n < 30; ++n) {
    Frame f;
    f.number = n;
    f.time_s = n * test::kFramePeriodS;
    f.yellow = {test::seen_robot(0, {0.01 * n, 0.0}, 0.0)};
    a.update(f, test::game_on());
    b.update(f, test::game_on());
    const SentCommand sent{0, {30.0, -30.0}};
    a.commands_sent(n, {&sent, 1});
    EXPECT_EQ(a.state().allies[0].pose, b.state().allies[0].pose);
  }
}

}  // namespace
}  // namespace vsss

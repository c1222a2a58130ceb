// The delay estimate (core/world/delay_estimator.h): the world model reads the horizon it
// predicts ahead off its own robots' response to the commands it sent, whatever the
// configuration guessed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/world/world_model.h"
#include "tests/support/observations.h"

namespace vsss {
namespace {

constexpr double kRadius = 0.02, kHalfTrack = 0.04;

// A robot's truth, written independently of the world model: each wheel's ground speed
// approaches its commanded one at 1.26 m/s^2, or 6 m/s^2 when slowing down (FIRASim).
struct Robot {
  Pose pose{{0.0, 0.0}, 0.0};
  double left = 0.0, right = 0.0;
  static double wheel(double v, double target) {
    const double rate = std::abs(target) < std::abs(v) || target * v < 0 ? 6.0 : 1.26;
    return v + std::clamp(target - v, -rate * test::kFramePeriodS, rate * test::kFramePeriodS);
  }
  void step(WheelCommand c) {
    const double l = wheel(left, c.left_radps * kRadius), r = wheel(right, c.right_radps * kRadius);
    const double forward = (left + right + l + r) / 4,
                 turn = (r - l + right - left) / (4 * kHalfTrack);
    pose.heading_rad += turn * test::kFramePeriodS;
    pose.position_m += Vec2::from_polar(forward * test::kFramePeriodS, pose.heading_rad);
    left = l;
    right = r;
  }
};

// Wheel commands that keep a robot near where it started: a new pair every 12 to 40 frames,
// forward and back alike.
std::vector<WheelCommand> commands(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> hold(12, 40);
  std::uniform_real_distribution<double> speed(-35.0, 35.0), turn(-10.0, 10.0);
  std::vector<WheelCommand> out;
  double sign = 1.0;
  while (static_cast<int>(out.size()) < frames) {
    const double v = sign * std::abs(speed(rng)), w = turn(rng);
    sign = -sign;
    for (int k = hold(rng); k > 0; --k) out.push_back({v - w, v + w});
  }
  out.resize(static_cast<std::size_t>(frames));
  return out;
}

struct Scenario {
  int latency = 0, delay = 0;     // the truth
  int configured = 0;             // the configured horizon (latency + delay), the prior
  double noise_m = 0.0;           // vision noise of positions (headings: 10 x in radians)
  bool one_robot_pinned = false;  // robot 2 is told to drive and does not move
  int still_until = 0;            // no robot is commanded before this frame
};

// The world model's horizon at each frame, three robots driven as `run` says.
std::vector<int> horizons(const Scenario& run, int lead_frames, int frames = 600) {
  WorldModelSettings s;
  s.vision_latency_frames = run.configured;
  s.command_delay_frames = 0;
  s.delay.estimate = true;
  s.delay.lead_frames = lead_frames;
  WorldModel w({}, TeamColor::Yellow, false, s);
  std::vector<std::vector<WheelCommand>> sent;
  std::vector<std::vector<Robot>> truth(3);  // truth[i][k]: robot i at frame time k
  for (int i = 0; i < 3; ++i) {
    sent.push_back(commands(frames, 7u + static_cast<unsigned>(i)));
    for (int k = 0; k < run.still_until && k < frames; ++k)
      sent[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = {};
    Robot start;
    start.pose = {{-0.4 + 0.4 * i, 0.1 * i}, 0.5 * i};
    truth[static_cast<std::size_t>(i)].push_back(start);
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<int> out;
  for (int n = 0; n < frames; ++n) {
    Frame f;
    f.number = n;
    f.time_s = n * test::kFramePeriodS;
    for (std::size_t i = 0; i < 3; ++i) {
      // The command sent at m acts from frame m + delay on; the frame shows latency frames ago.
      std::vector<Robot>& t = truth[i];
      while (static_cast<int>(t.size()) <= n) {
        const int k = static_cast<int>(t.size()) - 1, m = k - run.delay;
        Robot next = t.back();
        if (!(run.one_robot_pinned && i == 2))
          next.step(m >= 0 ? sent[i][static_cast<std::size_t>(m)] : WheelCommand{});
        t.push_back(next);
      }
      const Robot& seen = t[static_cast<std::size_t>(std::max(0, n - run.latency))];
      const Vec2 p = seen.pose.position_m + Vec2{noise(rng), noise(rng)} * run.noise_m;
      f.yellow.push_back(test::seen_robot(static_cast<int>(i), p,
                                          seen.pose.heading_rad + noise(rng) * 10 * run.noise_m));
    }
    w.update(f, test::game_on());
    out.push_back(w.horizon_frames());
    std::vector<SentCommand> now;
    for (std::size_t i = 0; i < 3; ++i)
      now.push_back({static_cast<int>(i), sent[i][static_cast<std::size_t>(n)]});
    w.commands_sent(n, now);
  }
  return out;
}

// The share of frames from `from` on whose horizon is `expected`.
double share(const std::vector<int>& h, int expected, int from) {
  const auto n = std::count(h.begin() + from, h.end(), expected);
  return static_cast<double>(n) / static_cast<double>(h.size() - static_cast<std::size_t>(from));
}

TEST(DelayEstimate, FindsTheTrueDelayWhateverWasConfigured) {
  for (const auto& [latency, delay] : {std::pair{0, 2}, {2, 2}, {4, 2}, {2, 0}, {0, 0}}) {
    for (const int configured : {0, 4, 8}) {
      SCOPED_TRACE("latency " + std::to_string(latency) + ", delay " + std::to_string(delay) +
                   ", configured " + std::to_string(configured));
      const std::vector<int> h = horizons({latency, delay, configured}, 0);
      // Before the first free run is complete, the configured horizon.
      EXPECT_EQ(h[5], configured);
      // Once the window holds evidence (about a second), the truth, every frame.
      EXPECT_EQ(share(h, latency + delay, 120), 1.0);
    }
  }
}

TEST(DelayEstimate, HoldsThroughVisionNoiseAndAPinnedRobot) {
  // 2 mm and 0.02 rad of noise (our simulator's camera), and one robot held against a wall:
  // told to drive, it does not move, which no candidate explains.
  for (const bool pinned : {false, true}) {
    SCOPED_TRACE(pinned ? "one robot pinned" : "all free");
    const Scenario run{2, 2, 0, 0.002, pinned, 0};
    const std::vector<int> h = horizons(run, 0);
    EXPECT_GE(share(h, 4, 120), 0.9);
    const std::vector<int> lead = horizons(run, 1);
    EXPECT_GE(share(lead, 5, 120), 0.9);  // the lead is added to the measured delay
  }
}

TEST(DelayEstimate, KeepsTheConfiguredHorizonWithoutEvidence) {
  // Nobody moves for 300 frames (a stoppage): the prior holds, then the truth is found.
  const std::vector<int> h = horizons({0, 2, 4, 0.0, false, 300}, 0);
  EXPECT_EQ(std::count(h.begin(), h.begin() + 300, 4), 300);
  EXPECT_EQ(share(h, 2, 420), 1.0);
}

TEST(DelayEstimate, OffUsesTheConfiguredHorizon) {
  WorldModelSettings s;
  s.vision_latency_frames = 3;
  s.command_delay_frames = 1;
  WorldModel w({}, TeamColor::Yellow, false, s);
  for (int n = 0; n < 200; ++n) {
    Frame f = test::frame_at(n);
    f.yellow = {test::seen_robot(0, {0.005 * n, 0.0}, 0.0)};
    w.update(f, test::game_on());
    EXPECT_EQ(w.horizon_frames(), 4);
  }
}

}  // namespace
}  // namespace vsss

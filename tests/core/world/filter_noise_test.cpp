// The filters against vision noise (docs/world-model.md): velocities from noisy positions are
// far steadier than frame-to-frame differences, and a source that reports velocities (FIRASim)
// has them used as measurements, so a kick shows at once.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/world/world_model.h"
#include "tests/support/observations.h"

namespace vsss {
namespace {

// Standard normal draws, the same with every standard library (Box-Muller on mt19937_64).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    const double u1 = 1.0 - static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 rng_;
};

struct VelocityError {
  double rms = 0.0, max = 0.0;
};

// A ball rolling at 1 m/s (slowing at the rolling deceleration), seen with `sigma_m` of noise on
// each coordinate; the error of the estimated velocity after the first 20 frames.
VelocityError rolling_ball(double sigma_m, std::uint64_t seed) {
  WorldModel w({}, TeamColor::Yellow, false);
  const double a = WorldModelSettings{}.ball_decel_mps2;
  const Vec2 start{-0.6, -0.3}, direction = Vec2{2.0, 1.0}.normalized();
  Gaussian noise(seed);
  double sum2 = 0.0, worst = 0.0;
  int counted = 0;
  for (int n = 0; n < 60; ++n) {
    const double t = n * test::kFramePeriodS;
    const Vec2 truth = start + direction * (1.0 * t - a * t * t / 2);
    Frame f;
    f.number = n;
    f.time_s = t;
    const double ex = noise() * sigma_m, ey = noise() * sigma_m;
    f.ball = {true, truth + Vec2{ex, ey}, false, {}};
    const WorldState& s = w.update(f, test::game_on());
    if (n < 20) continue;
    const double e = distance(s.ball.velocity_mps, direction * (1.0 - a * t));
    sum2 += e * e;
    worst = std::max(worst, e);
    ++counted;
  }
  return {std::sqrt(sum2 / counted), worst};
}

TEST(FilterNoise, TwoMillimetresOfNoiseOnARollingBall) {
  double worst_rms = 0.0, worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const VelocityError e = rolling_ball(0.002, seed);
    worst_rms = std::max(worst_rms, e.rms);
    worst = std::max(worst, e.max);
  }
  // A difference of two frames has a standard deviation of 0.17 m/s at this noise.
  EXPECT_LT(worst_rms, 0.08);
  EXPECT_LT(worst, 0.15);
  RecordProperty("worst_rms_mps", std::to_string(worst_rms));
  RecordProperty("worst_mps", std::to_string(worst));
  // Without noise the estimate is the truth, to a millimetre per second.
  EXPECT_LT(rolling_ball(0.0, 1).max, 0.005);
}

TEST(FilterNoise, ARobotsVelocityAndTurnRateThroughNoise) {
  WorldModel w({}, TeamColor::Blue, false);
  Gaussian noise(9);
  double worst_speed = 0.0, worst_turn = 0.0;
  for (int n = 0; n < 90; ++n) {
    const double t = n * test::kFramePeriodS;
    // An arc: 0.5 m/s forward while turning at 2 rad/s.
    const double heading = 2.0 * t;
    const Vec2 p = Vec2{0.25 * std::sin(heading), 0.25 * (1.0 - std::cos(heading))};
    Frame f;
    f.number = n;
    f.time_s = t;
    f.blue = {
        test::seen_robot(0, p + Vec2{noise() * 0.002, noise() * 0.002}, heading + noise() * 0.02)};
    const RobotState& r = w.update(f, test::game_on()).allies[0];
    if (n < 30) continue;
    worst_speed = std::max(worst_speed, distance(r.velocity_mps, Vec2::from_polar(0.5, heading)));
    worst_turn = std::max(worst_turn, std::abs(r.angular_velocity_radps - 2.0));
  }
  EXPECT_LT(worst_speed, 0.15);
  EXPECT_LT(worst_turn, 1.5);
}

TEST(FilterNoise, FiraSimVelocitiesAreMeasurementsAndAKickShowsAtOnce) {
  // FIRASim reports velocities: a ball at rest kicked to 1.5 m/s. The position barely moved in
  // the first frame (inside the gate) and the reported velocity updates the estimate there and
  // then; from positions only, the kick shows a frame late (outlier_rejection_test.cpp).
  WorldModel w({}, TeamColor::Yellow, false);
  Gaussian noise(4);
  for (int n = 0; n < 40; ++n) {
    const double t = n * test::kFramePeriodS;
    const bool kicked = n >= 30;
    const Vec2 v = kicked ? Vec2{1.5, 0.0} : Vec2{};
    const Vec2 p =
        kicked ? Vec2{(n - 29) * test::kFramePeriodS * 1.5 - 0.75 * test::kFramePeriodS, 0.0}
               : Vec2{};
    Frame f;
    f.number = n;
    f.time_s = t;
    f.ball = {true, p + Vec2{noise() * 0.001, noise() * 0.001}, true,
              v + Vec2{noise() * 0.02, noise() * 0.02}};
    w.update(f, test::game_on());
    const BallState& b = w.state().ball;
    if (n == 30) {
      EXPECT_GT(b.velocity_mps.x, 1.3);  // at once
      EXPECT_EQ(w.counters().outliers_ball, 0);
    }
    if (n > 30) {
      EXPECT_NEAR(b.velocity_mps.x, 1.5, 0.08) << n;
    } else if (n < 30) {
      EXPECT_LT(b.velocity_mps.norm(), 0.05) << n;
    }
  }
  // Robots too: the reported turn rate is used, not differenced from headings.
  WorldModel r({}, TeamColor::Yellow, false);
  for (int n = 0; n < 10; ++n) {
    Frame f;
    f.number = n;
    f.time_s = n * test::kFramePeriodS;
    RobotObservation o = test::seen_robot(0, {0.1, 0.1}, 6.0 * n * test::kFramePeriodS);
    o.has_velocity = true;
    o.angular_velocity_radps = 6.0;
    f.yellow = {o};
    r.update(f, test::game_on());
  }
  EXPECT_NEAR(r.state().allies[0].angular_velocity_radps, 6.0, 0.05);
}

}  // namespace
}  // namespace vsss

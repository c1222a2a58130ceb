// The vision model: off is the identity; seeded noise is reproducible and has the configured
// spread; drops and latency do what they say.
#include "sim/vision_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace vsss::sim {
namespace {

// A moving synthetic frame, so that delayed frames are recognisable by their positions.
Frame synthetic_frame(std::int64_t n) {
  Frame f;
  f.number = n;
  f.time_s = n / 60.0;
  f.ball = {.seen = true,
            .position_m = {0.001 * n, -0.2},
            .has_velocity = true,
            .velocity_mps = {0.06, 0.0}};
  for (int id = 0; id < 3; ++id) {
    RobotObservation r{.id = id,
                       .seen = true,
                       .pose = Pose{{-0.5 + 0.2 * id, 0.002 * n}, 3.1},
                       .has_velocity = true,
                       .velocity_mps = {0.0, 0.12},
                       .angular_velocity_radps = 0.5};
    f.blue.push_back(r);
    r.pose.position_m.x = -r.pose.position_m.x;
    f.yellow.push_back(r);
  }
  return f;
}

TEST(VisionModel, OffIsTheIdentity) {
  VisionNoise off;
  off.seed = 99;  // a seed alone enables nothing
  EXPECT_FALSE(off.enabled());
  VisionModel model(off);
  for (int n = 0; n < 50; ++n) EXPECT_EQ(model.process(synthetic_frame(n)), synthetic_frame(n));
}

TEST(VisionModel, SeededNoiseIsReproducible) {
  const VisionNoise noise{.position_sigma_m = 0.003,
                          .angle_sigma_rad = 0.02,
                          .drop_probability = 0.1,
                          .latency_frames = 2,
                          .seed = 42};
  VisionModel a(noise), b(noise);
  VisionNoise other = noise;
  other.seed = 43;
  VisionModel c(other);
  int differences_from_other_seed = 0;
  for (int n = 0; n < 200; ++n) {
    const Frame fa = a.process(synthetic_frame(n));
    EXPECT_EQ(fa, b.process(synthetic_frame(n))) << "frame " << n;
    if (!(fa == c.process(synthetic_frame(n)))) ++differences_from_other_seed;
  }
  EXPECT_GT(differences_from_other_seed, 190);
}

TEST(VisionModel, NoiseHasTheConfiguredSpreadAndNoVelocities) {
  VisionModel model({.position_sigma_m = 0.005, .angle_sigma_rad = 0.03, .seed = 1});
  const int frames = 4000;
  double sum_x = 0.0, sum_xx = 0.0, sum_a = 0.0, sum_aa = 0.0;
  for (int n = 0; n < frames; ++n) {
    const Frame truth = synthetic_frame(n);
    const Frame seen = model.process(truth);
    ASSERT_TRUE(seen.ball.seen);
    EXPECT_FALSE(seen.ball.has_velocity);
    EXPECT_FALSE(seen.blue[1].has_velocity);
    EXPECT_EQ(seen.blue[1].angular_velocity_radps, 0.0);
    const double ex = seen.blue[1].pose.position_m.x - truth.blue[1].pose.position_m.x;
    const double ea = angle_difference_rad(seen.blue[1].pose.heading_rad, 3.1);
    EXPECT_LE(std::abs(seen.blue[1].pose.heading_rad), 3.14159266);  // wrapped
    sum_x += ex;
    sum_xx += ex * ex;
    sum_a += ea;
    sum_aa += ea * ea;
  }
  EXPECT_NEAR(sum_x / frames, 0.0, 0.0004);
  EXPECT_NEAR(std::sqrt(sum_xx / frames), 0.005, 0.0004);
  EXPECT_NEAR(sum_a / frames, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum_aa / frames), 0.03, 0.0025);
}

TEST(VisionModel, DropsDetectionsAtTheConfiguredRate) {
  VisionModel model({.drop_probability = 0.25, .seed = 5});
  const int frames = 3000;
  int dropped = 0, total = 0;
  for (int n = 0; n < frames; ++n) {
    const Frame seen = model.process(synthetic_frame(n));
    ASSERT_EQ(seen.blue.size(), 3u);
    ASSERT_EQ(seen.yellow.size(), 3u);
    total += 7;
    dropped += !seen.ball.seen;
    for (const auto* team : {&seen.blue, &seen.yellow}) {
      for (std::size_t i = 0; i < team->size(); ++i) {
        const RobotObservation& r = (*team)[i];
        EXPECT_EQ(r.id, static_cast<int>(i));  // ids survive a drop
        if (!r.seen) {
          ++dropped;
          EXPECT_EQ(r.pose, Pose{});  // no leftover truth
        } else {
          // Without position noise a kept detection is exact.
          EXPECT_EQ(r.pose, synthetic_frame(n)
                                .team(team == &seen.blue ? TeamColor::Blue : TeamColor::Yellow)[i]
                                .pose);
        }
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / total, 0.25, 0.015);
}

TEST(VisionModel, LatencyDeliversOldDetectionsWithTheCurrentStamp) {
  for (const int latency : {1, 3, 4, 10}) {
    VisionModel model({.latency_frames = latency, .seed = 0});
    for (int n = 0; n < 20; ++n) {
      const Frame seen = model.process(synthetic_frame(n));
      EXPECT_EQ(seen.number, n);
      EXPECT_DOUBLE_EQ(seen.time_s, n / 60.0);
      if (n < latency) {
        EXPECT_FALSE(seen.ball.seen) << n;  // nothing has arrived yet
        EXPECT_EQ(seen.yellow[2].id, 2);
      } else {
        ASSERT_TRUE(seen.ball.seen) << latency << " " << n;
        EXPECT_EQ(seen.ball.position_m, synthetic_frame(n - latency).ball.position_m) << n;
        EXPECT_EQ(seen.yellow[2].pose, synthetic_frame(n - latency).yellow[2].pose) << n;
      }
    }
  }
}

TEST(VisionModel, LatencyOfThreeFramesInDetail) {
  VisionModel model({.latency_frames = 3, .seed = 0});
  for (int n = 0; n < 20; ++n) {
    const Frame seen = model.process(synthetic_frame(n));
    EXPECT_EQ(seen.number, n);
    EXPECT_DOUBLE_EQ(seen.time_s, n / 60.0);
    if (n < 3) {
      EXPECT_FALSE(seen.ball.seen) << n;  // nothing has arrived yet
      EXPECT_FALSE(seen.yellow[2].seen) << n;
      EXPECT_EQ(seen.yellow[2].id, 2);
    } else {
      ASSERT_TRUE(seen.ball.seen);
      EXPECT_EQ(seen.ball.position_m, synthetic_frame(n - 3).ball.position_m) << n;
      EXPECT_EQ(seen.yellow[2].pose, synthetic_frame(n - 3).yellow[2].pose) << n;
      EXPECT_FALSE(seen.ball.has_velocity);
    }
  }
}

}  // namespace
}  // namespace vsss::sim

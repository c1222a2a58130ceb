// What a camera and its vision software do to the truth, between the physics and the teams:
// Gaussian noise on positions and headings, detections that go missing, and frames that arrive
// late. Off by default (then frames pass through untouched). Seeded, with the generator owned by
// the object, so a match replays identically.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "core/world/frame.h"

namespace vsss::sim {

struct VisionNoise {
  double position_sigma_m = 0.0;  // standard deviation of each coordinate's error
  double angle_sigma_rad = 0.0;   // standard deviation of each robot heading's error
  double drop_probability = 0.0;  // chance that one detection (ball or robot) is missing
  int latency_frames = 0;         // camera frames between capture and delivery
  std::uint64_t seed = 0;

  // What a real VSSS camera pipeline gives (overhead camera at 60 Hz, colour-blob detection):
  // 2 mm of position noise, 0.02 rad of heading noise, 2 % of detections missing (occlusions,
  // blobs lost at the field's edge). No latency: real pipelines have 1 to 4 frames, which the
  // caller sets.
  static VisionNoise camera() { return {0.002, 0.02, 0.02, 0, 0}; }

  bool enabled() const {
    return position_sigma_m > 0.0 || angle_sigma_rad > 0.0 || drop_probability > 0.0 ||
           latency_frames > 0;
  }
};

class VisionModel {
 public:
  explicit VisionModel(VisionNoise noise);

  // Call once per camera frame, in order. Disabled: returns `perfect` unchanged. Enabled:
  // - positions and headings get noise, and every velocity is removed (has_velocity = false), as
  //   a camera measures none; the team's world model must estimate them;
  // - a dropped detection keeps its id but has seen = false and a zero pose;
  // - with latency k, the detections returned are those of the frame k calls earlier, stamped
  //   with the current frame's number and time (a team only knows when a frame arrives); the
  //   first k frames have nothing seen.
  Frame process(const Frame& perfect);

  const VisionNoise& noise() const { return noise_; }

 private:
  double uniform();   // [0, 1)
  double gaussian();  // standard normal
  Frame corrupt(const Frame& perfect);

  VisionNoise noise_;
  // Exactly specified by the standard, unlike std::normal_distribution: the sequence of draws
  // is the same with every standard library.
  std::mt19937_64 rng_;
  std::vector<Frame> delay_line_;  // ring buffer of the last latency_frames + 1 frames
  std::size_t next_slot_ = 0;
  std::size_t frames_in_line_ = 0;
};

}  // namespace vsss::sim

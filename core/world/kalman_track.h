// One object the world model tracks (the ball or a robot), in field coordinates: Kalman filters
// over its detections, a Mahalanobis gate that rejects a detection the filter finds implausible,
// and the rule that takes a jump for real once enough consistent detections agree on it.
//
// Two filters run side by side over the same detections and restart in turn, each every
// `memory_frames` frames, half a period apart; the estimate comes from the one that has run
// longer. So nothing older than `memory_frames` frames (plus the confirmation of a start) ever
// reaches an estimate, bit for bit: replay's warm start (replay/reexecution.h), which begins a
// fresh team a few seconds before a frame, decides exactly what the match decided. A single
// recursive filter would remember its whole past in its last bits.
//
// Models (docs/world-model.md): the ball rolls at constant velocity slowed by a constant rolling
// deceleration and bounces off the walls; a robot moves at constant velocity and turn rate. Both
// with white-noise acceleration. Under these models x, y and heading are independent (each axis
// has its own white acceleration and is measured with its own noise), so the covariance stays
// block diagonal and a filter is one 2-state filter (position and its rate) per axis: the joint
// filter exactly, at a tenth of its cost. Eigen stays in kalman_track.cpp: the state here is
// plain arrays.
#pragma once
#include <array>
#include <cstdint>

#include "core/geometry/field_geometry.h"
#include "core/geometry/vec2.h"

namespace vsss {

// The numbers of one kind of object (docs/world-model.md; strategy.json's "world" section).
struct TrackSettings {
  // Measurement noise (standard deviations of what vision reports).
  double position_sigma_m = 0.002;
  double heading_sigma_rad = 0.02;     // robots only
  double velocity_sigma_mps = 0.05;    // when the source reports velocities (FIRASim)
  double turn_rate_sigma_radps = 0.5;  // robots, when the source reports them
  // Process noise: white acceleration.
  double accel_sigma_mps2 = 3.0;
  double angular_accel_sigma_radps2 = 40.0;  // robots only
  // What a (re)started filter assumes of the speed it cannot know yet from one detection.
  double initial_speed_sigma_mps = 1.0;
  double initial_turn_rate_sigma_radps = 10.0;  // robots only
  // The gate: squared Mahalanobis distance of the position (and heading) innovation.
  double gate_chi2 = 16.0;
  int confirm_frames = 2;      // consistent detections that make a jump (or a start) real
  int memory_frames = 60;      // each filter restarts this often
  int max_frames_unseen = 15;  // predicted without a detection this long, then lost
  // Ball only.
  double rolling_decel_mps2 = 0.0756;
  double wall_restitution = 0.3;
  FieldGeometry field;  // the walls the ball bounces off
};

// One detection in field coordinates, already checked finite and inside the field.
struct TrackDetection {
  Vec2 position_m;
  double heading_rad = 0.0;  // robots
  bool has_velocity = false;
  Vec2 velocity_mps;
  double turn_rate_radps = 0.0;  // robots, with has_velocity
};

// What the track says of the object at the last update (or predicted on from it).
struct TrackEstimate {
  bool present = false;
  int frames_unseen = 0;  // frames since a detection was last used
  Vec2 position_m;
  Vec2 velocity_mps;
  double heading_rad = 0.0;
  double turn_rate_radps = 0.0;
};

// What became of a frame's detection.
enum class TrackVerdict {
  None,      // no detection
  Accepted,  // inside the gate: the filter used it
  Outlier,   // outside the gate: not used (yet), the filter predicted on
  Jump,      // outside the gate, but the last confirm_frames detections agree: the filter
             // restarted there
  Started,   // nothing was tracked: the detection starts (or confirms) the track
};

// kStates = 4 is the ball (x, y, vx, vy); 6 is a robot (x, y, vx, vy, heading, turn rate).
template <int kStates>
class KalmanTrack {
 public:
  explicit KalmanTrack(const TrackSettings& settings = {}) : settings_(settings) {}

  // Once per frame, in frame order. `detection` null: not seen (or rejected as invalid).
  // `gate_open`: every detection is taken at once, however far from the estimate (the referee
  // has stopped play and may be moving the robots and the ball). `restart`: forget everything
  // first (a new referee command).
  TrackVerdict update(std::int64_t frame, double time_s, const TrackDetection* detection,
                      bool gate_open, bool restart);

  TrackEstimate estimate() const;
  // The estimate moved on by `steps` steps of `step_s` under the model (no noise, no detection).
  TrackEstimate predicted(double step_s, int steps) const;

 private:
  static constexpr int kAxes = kStates / 2;  // x, y (and heading)
  struct Axis {
    std::array<double, 2> x{};  // position (or heading) and its rate
    std::array<double, 4> p{};  // their covariance, column-major
  };
  struct Gaussian {
    std::array<Axis, kAxes> axes;
  };
  struct Filter {
    bool tracking = false;
    Gaussian main;
    std::int64_t started_frame = 0;
    int frames_unseen = 0;
    // The detections outside the gate, filtered on their own: a jump in the making.
    bool has_candidate = false;
    Gaussian candidate;
    int candidate_detections = 0;
    int candidate_unseen = 0;
  };

  TrackVerdict step(Filter& f, std::int64_t frame, double dt, const TrackDetection* d,
                    bool gate_open) const;
  bool restarts_at(int which, std::int64_t frame) const;
  const Filter* chosen() const;
  TrackEstimate estimate_of(const Gaussian& g) const;

  TrackSettings settings_;
  std::array<Filter, 2> filters_;
  bool has_frame_ = false;
  std::int64_t frame_ = 0;
  double time_s_ = 0.0;
};

using BallTrack = KalmanTrack<4>;
using RobotTrack = KalmanTrack<6>;

}  // namespace vsss

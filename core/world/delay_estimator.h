// How many frames pass between sending a wheel command and seeing its effect in a frame: the
// vision latency plus the command's dead time, the horizon the world model predicts ahead
// (docs/world-model.md, "Latency compensation"). The configured figures are a guess that is
// wrong as soon as the team plays elsewhere: FIRASim's vision is immediate (2 frames in all), a
// camera pipeline adds 1 to 4, a radio its own. Set 2 frames too many, the team predicted every
// robot and the ball two frames too far and lost half its matches to `univector` (measured).
//
// The estimate is read off the team's own robots: each candidate delay drives the world model's
// wheel model (core/world/wheel_model.h) with the commands the team sent, over short free runs
// that start at the measured wheel speeds; the candidate whose runs follow the measured speeds
// best, over the last window of frames, wins. Measured speeds are central differences of the
// raw detections over a few frames (no lag, unlike a filter's). A robot pushed, blocked or
// placed by hand follows none of them; the robust loss keeps it from swaying the choice. Without
// evidence (robots still, or not seen) a small cost for leaving the configured horizon keeps it.
// Everything is a function of the last frames and commands only, so replay's warm start
// reproduces it (WorldModelSettings::memory_frames counts them).
#pragma once
#include <cstdint>
#include <vector>

#include "core/control/wheel_command.h"
#include "core/geometry/pose.h"

namespace vsss {

struct DelaySettings {
  bool estimate = false;         // off: the configured horizon, always
  int max_frames = 10;           // candidates 0 .. max_frames (at most kMaxHorizonFrames)
  int window_frames = 60;        // evidence from the free runs that end in this many frames
  int run_frames = 20;           // each free run of the wheel model
  int speed_span_frames = 3;     // a measured speed: detections this many frames either side
  double loss_scale_mps = 0.05;  // the robust loss is quadratic within this, linear beyond
  double prior_cost = 0.002;     // per frame away from the configured horizon
  // A measured wheel speed beyond this is no drive's (a robot placed by hand or by the referee,
  // a detection swapped): the free runs through it are left out.
  double max_speed_mps = 2.0;
  // A free run that no candidate follows within this, on average, is left out: the robot was
  // blocked (a wall, a jam) or pushed, and its speeds say nothing about the delay.
  double unexplained_mps = 0.15;
  // The horizon used is the measured delay and this: a command's effect builds up over the
  // frames after its first (the wheels accelerate), and the state a frame past the first effect
  // decides better (docs/world-model.md). The configured horizon, less this, is the prior.
  int lead_frames = 1;
};

struct DriveModel {
  double accel_mps2 = 1.26;
  double brake_mps2 = 6.0;
  double wheel_radius_m = 0.020;
  double half_track_m = 0.040;
};

class DelayEstimator {
 public:
  DelayEstimator(const DelaySettings& settings, const DriveModel& drive, int prior_frames);

  // One own robot's detection in frame `frame` (field coordinates), or none: feed every own
  // robot the frame shows, then end_frame().
  void detected(int robot_id, std::int64_t frame, double time_s, const Pose& pose);
  // The command sent to a robot after deciding on frame `frame`.
  void command_sent(int robot_id, std::int64_t frame, WheelCommand command);
  // Closes frame `frame`: scores the free run that has just become complete and chooses.
  void end_frame(std::int64_t frame);

  int horizon_frames() const { return horizon_; }
  // The window's cost of each candidate (for tests and the docs' measurements).
  std::vector<double> costs() const;
  // How many frames back a detection or a command can still change the estimate.
  static int memory_frames(const DelaySettings& s);

 private:
  struct Sample {
    std::int64_t frame = -1;
    double time_s = 0.0;
    Pose pose;
  };
  struct Speeds {
    std::int64_t frame = -1;  // the frame the central difference is centred on
    double left_mps = 0.0, right_mps = 0.0;
    bool plausible = true;
  };
  struct SentCommand {
    std::int64_t frame = -1;
    WheelCommand command;
  };
  struct Run {
    std::int64_t end_frame = -1;
    std::vector<double> cost;  // per candidate
  };
  struct Robot {
    int id = 0;
    std::vector<Sample> samples;    // ring by frame
    std::vector<Speeds> speeds;     // ring by frame
    std::vector<SentCommand> sent;  // ring by frame
    std::vector<Run> runs;          // ring by end frame
  };

  Robot& robot(int id);
  const Speeds* speeds_at(const Robot& r, std::int64_t frame) const;
  WheelCommand sent_at(const Robot& r, std::int64_t frame) const;
  void score_run(Robot& r, std::int64_t end_frame);
  double loss(double residual_mps) const;
  // The window's cost of each candidate into `total` (sized here).
  void sum_costs(std::vector<double>& total) const;

  DelaySettings s_;
  DriveModel drive_;
  int prior_;
  int horizon_;
  std::size_t ring_;
  std::int64_t newest_run_ = -1;
  // A run's wheel speeds, and their running sums.
  std::vector<double> scratch_left_, scratch_right_, scratch_left_sum_, scratch_right_sum_;
  std::vector<double> scratch_total_;  // the candidates' costs, each frame
  std::vector<Robot> robots_;          // by id
};

}  // namespace vsss

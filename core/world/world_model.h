// The world model: turns vision frames (field coordinates) into the team's WorldState.
// - A Kalman filter tracks the ball and each robot (core/world/kalman_track.h): positions
//   smoothed, velocities estimated (or the source's, when it reports them, used as
//   measurements), a lost object predicted for a few frames and then absent.
// - Bad detections never reach a decision: NaN or out-of-field coordinates are rejected and
//   counted; a detection the filter finds implausible (Mahalanobis gate) is rejected and counted,
//   until enough consistent detections say the object really moved (a kick, the referee
//   placing it); while the referee has stopped play every detection is taken at once.
// - Each detection counts on its own: a frame without the ball, or with one robot missing or
//   absurd, still updates everything else.
// - Latency: the state handed to the strategy is predicted forward to the moment the command it
//   computes takes effect (vision latency plus the command's dead time), the team's own robots
//   with the wheel commands it sent in those frames (commands_sent), the rest by their models.
// - Mirroring happens here, at the edge: a team that defends the +x goal sees the field rotated
//   by 180 degrees (core/world/team_frame.h). The filters work in field coordinates, so the
//   frame can change (the teams change ends at half time) without disturbing them.
// docs/world-model.md gives the models, the numbers and the rules.
#pragma once
#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/control/wheel_command.h"
#include "core/referee/referee_command.h"
#include "core/world/delay_estimator.h"
#include "core/world/frame.h"
#include "core/world/kalman_track.h"
#include "core/world/team_frame.h"
#include "core/world/world_state.h"

namespace vsss {

// strategy.json's "world" section (parsed and checked in core/team/team_config.cpp).
struct WorldModelSettings {
  int max_frames_unseen = 15;    // predicted for this many frames without a detection, then absent
  double field_margin_m = 0.15;  // coordinates this far outside the walls (and goals) are rejected

  // Timing.
  int vision_latency_frames = 0;  // camera frames between capture and delivery
  int command_delay_frames = 0;   // frames between sending a wheel command and its effect
  int filter_memory_frames = 60;  // each filter restarts this often (replay's warm start)
  int confirm_frames = 2;         // consistent detections outside the gate that make a jump real
  // The horizon measured from the own robots' response instead (core/world/delay_estimator.h);
  // the configured one is its prior.
  DelaySettings delay;

  // The ball (measurement and process noise, gate, model).
  double ball_position_sigma_m = 0.002;
  double ball_velocity_sigma_mps = 0.05;  // the source's velocities (FIRASim)
  double ball_accel_sigma_mps2 = 3.0;
  double ball_initial_speed_sigma_mps = 1.0;
  double ball_gate_chi2 = 16.0;  // 2 degrees of freedom (position)
  double ball_decel_mps2 = 0.0756;
  double ball_wall_restitution = 0.3;

  // Robots.
  double robot_position_sigma_m = 0.002;
  double robot_heading_sigma_rad = 0.02;
  double robot_velocity_sigma_mps = 0.05;
  double robot_turn_rate_sigma_radps = 0.5;
  double robot_accel_sigma_mps2 = 3.0;
  double robot_angular_accel_sigma_radps2 = 40.0;
  double robot_initial_speed_sigma_mps = 0.5;
  double robot_initial_turn_rate_sigma_radps = 10.0;
  double robot_gate_chi2 = 20.0;  // 3 degrees of freedom (position and heading)

  // The own robots' drive, for predicting them under the commands sent.
  double robot_accel_mps2 = 1.26;  // each wheel's surface, speeding up
  double robot_brake_mps2 = 6.0;   // ... slowing down
  double wheel_radius_m = 0.020;   // from the "control" section
  double half_track_m = 0.040;     // from the "control" section

  // Frames ahead the strategy's state is predicted, as configured.
  int horizon_frames() const { return vision_latency_frames + command_delay_frames; }
  // How far back a frame (or a command sent) can still change the state: a warm start must begin
  // at least this many frames before the frame it wants to reproduce.
  int memory_frames() const {
    return delay.estimate ? std::max(filter_memory_frames + delay.max_frames + delay.lead_frames,
                                     DelayEstimator::memory_frames(delay))
                          : filter_memory_frames + horizon_frames();
  }
  DriveModel drive() const {
    return {robot_accel_mps2, robot_brake_mps2, wheel_radius_m, half_track_m};
  }
  TrackSettings ball_track(const FieldGeometry& field) const;
  TrackSettings robot_track() const;
};

// The most frames the state can be predicted ahead (latency plus dead time).
inline constexpr int kMaxHorizonFrames = 15;

struct WorldModelCounters {
  std::int64_t rejected_ball = 0;    // NaN or out of the field
  std::int64_t rejected_robots = 0;  // NaN or out of the field
  std::int64_t outliers_ball = 0;    // outside the gate, not used
  std::int64_t outliers_robots = 0;
  std::int64_t jumps_ball = 0;  // outside the gate, then confirmed: the filter restarted there
  std::int64_t jumps_robots = 0;
};

// A wheel command the team sent to one of its robots.
struct SentCommand {
  int robot_id = 0;
  WheelCommand command;
};

class WorldModel {
 public:
  WorldModel(const FieldGeometry& field, TeamColor color, bool defends_positive_x,
             WorldModelSettings settings = {});

  const WorldState& update(const Frame& frame, const RefereeCommand& referee);
  // The commands the team sent after deciding on frame `frame` (the frame of the last update):
  // they move the own robots in the prediction of the next frames. A robot without a command is
  // taken to have been sent zero speeds.
  void commands_sent(std::int64_t frame, std::span<const SentCommand> commands);

  const WorldState& state() const { return state_; }
  const WorldModelCounters& counters() const { return counters_; }
  // Frames ahead the last state was predicted: the configured horizon, or the estimate.
  int horizon_frames() const { return horizon_; }
  const WorldModelSettings& settings() const { return settings_; }

  TeamColor color() const { return color_; }
  bool defends_positive_x() const { return frame_.mirrored; }
  // The side changes (at half time): the next update's state is in the new team frame. The
  // filters are in field coordinates and carry on; state() keeps the old frame until then.
  void set_defends_positive_x(bool v) { frame_ = TeamFrame::defending_positive_x(v); }
  const TeamFrame& frame() const { return frame_; }

  // Field <-> team frame (a rotation by pi when mirrored; its own inverse).
  Vec2 to_team(Vec2 p) const { return frame_.to_team(p); }
  Pose to_team(const Pose& p) const { return frame_.to_team(p); }
  Vec2 to_field(Vec2 p) const { return frame_.to_field(p); }
  Pose to_field(const Pose& p) const { return frame_.to_field(p); }
  Quadrant to_team(Quadrant q) const { return frame_.to_team(q); }

 private:
  struct Robot {
    int id = 0;
    RobotTrack track;
    // The commands sent in the last frames, by frame number modulo the ring's size.
    std::array<std::int64_t, kMaxHorizonFrames> command_frame{};
    std::array<WheelCommand, kMaxHorizonFrames> command{};
  };

  bool valid(Vec2 p) const;
  // A robot id the tracks keep a slot for, and a detection they take (seen, every number
  // finite, in the field).
  static bool tracked_id(int id) { return id >= 0 && id <= 255; }
  bool usable(const RobotObservation& o) const;
  void update_ball(const BallObservation& obs, std::int64_t frame, double time_s, bool gate_open,
                   bool restart);
  void update_team(std::vector<Robot>& robots, std::vector<RobotState>& states,
                   const std::vector<RobotObservation>& obs, bool own, std::int64_t frame,
                   double time_s, bool gate_open, bool restart);
  TrackEstimate predicted_own(const Robot& r, std::int64_t frame) const;
  void update_game(const RefereeCommand& referee, double time_s);

  FieldGeometry field_;
  TeamColor color_;
  TeamFrame frame_;
  WorldModelSettings settings_;
  TrackSettings robot_track_;
  WorldModelCounters counters_;
  WorldState state_;
  BallTrack ball_;
  std::vector<Robot> allies_, opponents_;  // in id order, like the state's
  bool has_previous_ = false;
  double step_s_ = 1.0 / 60.0;  // the last frame period, for the prediction ahead
  DelayEstimator delay_;
  int horizon_ = 0;
  RefereeCommand last_command_;
  std::optional<Foul> pending_set_piece_;  // given, its GAME_ON not yet come
  bool pending_set_piece_ours_ = false;
  double command_time_s_ = 0.0;
  bool has_command_ = false;
};

}  // namespace vsss

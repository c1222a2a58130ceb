// The world model: turns vision frames (field coordinates) into the team's WorldState. It
// estimates velocities when the source gives none, keeps a ball or robot that vanishes for a few
// frames (predicted forward), then marks it absent, and rejects and counts NaN or out-of-field
// coordinates so they never reach a decision. Mirroring happens here, at the edge: a team that
// defends the +x goal sees the field rotated by 180 degrees.
#pragma once
#include <cstdint>

#include "core/referee/referee_command.h"
#include "core/world/frame.h"
#include "core/world/world_state.h"

namespace vsss {

struct WorldModelSettings {
  int max_frames_unseen = 15;       // predicted for this many frames, then absent
  double velocity_smoothing = 0.5;  // weight of the newest finite-difference estimate
  double ball_decel_mps2 = 0.3;     // used when predicting a lost ball
  double field_margin_m = 0.15;     // coordinates this far outside the walls are rejected
};

struct WorldModelCounters {
  std::int64_t rejected_ball = 0;
  std::int64_t rejected_robots = 0;
};

class WorldModel {
 public:
  WorldModel(const FieldGeometry& field, TeamColor color, bool defends_positive_x,
             WorldModelSettings settings = {});

  const WorldState& update(const Frame& frame, const RefereeCommand& referee);
  const WorldState& state() const { return state_; }
  const WorldModelCounters& counters() const { return counters_; }

  TeamColor color() const { return color_; }
  bool defends_positive_x() const { return mirrored_; }
  void set_defends_positive_x(bool v) { mirrored_ = v; }

  // Field <-> team frame (a rotation by pi when mirrored; its own inverse).
  Vec2 to_team(Vec2 p) const { return mirrored_ ? -p : p; }
  Pose to_team(const Pose& p) const;
  Vec2 to_field(Vec2 p) const { return to_team(p); }
  Pose to_field(const Pose& p) const { return to_team(p); }
  Quadrant to_team(Quadrant q) const;

 private:
  bool valid(Vec2 p) const;
  void update_ball(const BallObservation& obs, double dt_s);
  void update_robot(RobotState& s, const RobotObservation* obs, double dt_s, bool first);
  void update_game(const RefereeCommand& referee, double time_s);

  FieldGeometry field_;
  TeamColor color_;
  bool mirrored_;
  WorldModelSettings settings_;
  WorldModelCounters counters_;
  WorldState state_;
  bool has_previous_ = false;
  RefereeCommand last_command_;
  double command_time_s_ = 0.0;
  bool has_command_ = false;
};

}  // namespace vsss

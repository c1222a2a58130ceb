// Calibration trials: one robot (blue 0) and the ball driven by a recorded command stream, as
// recorded from FIRASim (tests/data/firasim-calibration/README.md), or from real robots in the
// same CSV format. A trial is read, replayed in our PhysicsWorld placed as it was recorded, and
// both are measured by the same code, so that the figures compare like with like
// (sim/calibration_comparison.h puts them side by side).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/control/wheel_command.h"
#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "sim/physics_settings.h"

namespace vsss::sim {

struct TrialFrame {
  int k = 0;         // frame index: 0 = the frame after which the first trial command was sent
  double t_s = 0.0;  // simulated time, 0 at k = 0
  std::optional<WheelCommand> sent;  // the command sent right after this frame, if any
  Pose robot;
  Vec2 robot_velocity_mps;  // world frame
  double robot_turn_radps = 0.0;
  Vec2 ball_m;
  Vec2 ball_velocity_mps;
};

// One repetition of one trial. The trial id's first letter is its group, which decides what is
// measured: A step responses, B command switching, C the ball alone, D robot and ball, E robot
// into a wall.
struct TrialRun {
  std::string trial;
  int rep = 1;
  std::vector<TrialFrame> frames;  // in k order, k = -3 .. n in FIRASim's recordings

  char group() const { return trial.empty() ? '?' : trial.front(); }
  const TrialFrame* frame(int k) const;  // nullptr when not recorded
};

// Every trial and repetition of a CSV with the columns of group_A.csv (trial, rep, k, t_sim_s,
// sent_L_radps, sent_R_radps, robot_* and ball_*; others are ignored). std::runtime_error naming
// the file and line on a malformed file.
std::vector<TrialRun> read_trial_csv(const std::string& path);
// Every such CSV in `dir` (other CSVs, e.g. trials.csv, are skipped), sorted by trial id and rep.
std::vector<TrialRun> read_trial_directory(const std::string& dir);

// The first frame the replay starts from: k = 0, or for a ball trial (group C) k = 4, once
// FIRASim's ball, dropped by its Replacement without spin, has landed and rolls (at 5/7 of the
// placed speed); our place_ball() puts a ball down rolling.
int replay_start_k(const TrialRun& recorded);

// The trial in our physics: blue 0 and the ball placed as in frame replay_start_k(), every other
// robot parked outside the field, each recorded command set after the frame it was sent after,
// and one step() per recorded frame, with frame_dt_s set to the recording's frame period
// (FIRASim: 0.016 s). The result has the recorded frames' k and t_s.
TrialRun replay_trial(const TrialRun& recorded, const PhysicsSettings& settings,
                      const FieldGeometry& field);

}  // namespace vsss::sim

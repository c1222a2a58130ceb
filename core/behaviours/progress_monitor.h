// Whether a robot makes progress: what it did with the commands it was sent over the last second
// or so. A robot told to drive that has hardly moved (against a wall, in a jam of robots, pushing
// the ball into an opponent), or, where its tree asks, told to spin that has hardly turned, is
// stuck, and the Stuck condition lets its tree back it off
// (BackOff) and try another way. Fed once a tick by the team; deterministic, and its memory is
// a window of frames, so replay's warm start reproduces it.
#pragma once
#include <cstdint>
#include <deque>

#include "core/control/wheel_command.h"
#include "core/geometry/pose.h"

namespace vsss {

struct ProgressSettings {
  double window_s = 1.0;           // stuck: over this long ...
  double max_travel_m = 0.02;      // ... the robot stayed within this of where it was ...
  double max_turn_rad = 0.35;      // ... (a held spin: and its heading within this) ...
  double min_drive_radps = 8.0;    // ... while its mean wheel (a spin: one wheel) was faster ...
  double min_driving_share = 0.8;  // ... in this share of the frames
  double recovery_s = 0.5;         // how long a back-off lasts once started
};

class ProgressMonitor {
 public:
  // One tick: where the robot is now and the command it was sent the tick before. `playing`
  // false (no GAME_ON, robot lost) forgets the history: placements move robots by hand.
  void record(double time_s, const Pose& pose, WheelCommand last_command, bool playing,
              const ProgressSettings& s);

  // Told to drive and did not move; with `held_spins`, also told to turn (a wheel driven) and
  // neither moved nor turned: a spin at the ball that the robots around it hold still.
  bool stuck(const ProgressSettings& s, bool held_spins = false) const;
  // The direction of travel it was commanded and did not make (unit, field of the team), or zero.
  Vec2 blocked_direction() const;
  // A back-off started at time_s; while it runs the robot counts as stuck.
  void start_recovery(double time_s, const ProgressSettings& s);
  bool recovering(double time_s) const { return time_s < recovery_until_s_; }
  // blocked_direction() when the running back-off started.
  Vec2 recovery_direction() const { return recovery_direction_; }

 private:
  struct Sample {
    double time_s;
    Vec2 position_m;
    double heading_rad;
    double drive_radps;   // mean of the two wheels: + forward, - backward
    double effort_radps;  // the faster wheel's speed: a spin drives its wheels, not the robot
  };
  std::deque<Sample> history_;
  double recovery_until_s_ = -1e9;
  Vec2 recovery_direction_;
};

}  // namespace vsss

// Varied game situations for benchmarks and determinism tests: seeded, smooth motion of the ball
// and all robots over the whole field, with fast shots, corners, goal-area balls and lost
// detections mixed in. Not a simulation: nothing collides; it only covers the situations a tick
// must handle.
#pragma once
#include <cstdint>

#include "core/geometry/field_geometry.h"
#include "core/world/frame.h"

namespace vsss {

class SyntheticFrames {
 public:
  SyntheticFrames(std::uint64_t seed, const FieldGeometry& field = {}, int robots_per_team = 3);
  Frame next();

 private:
  double uniform(double lo, double hi);
  struct Mover {
    Vec2 centre, amplitude, frequency, phase;
  };
  Vec2 at(const Mover& m, double t) const;
  Mover random_mover(double extent_x, double extent_y);

  std::uint64_t state_;
  FieldGeometry field_;
  int robots_per_team_;
  std::int64_t frame_ = 0;
  Mover ball_;
  Mover yellow_[8], blue_[8];
  std::int64_t next_event_ = 0;
  Vec2 shot_from_, shot_velocity_;
  std::int64_t shot_until_ = -1;
};

}  // namespace vsss

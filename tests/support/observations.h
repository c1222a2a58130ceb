// Camera observations and frames staged by hand, shared by the tests that build them.
#pragma once
#include "core/world/frame.h"

namespace vsss::test {

// Robot `id` seen at `p` with `heading` (radians), no velocity given.
inline RobotObservation seen_robot(int id, Vec2 p, double heading) {
  RobotObservation o;
  o.id = id;
  o.seen = true;
  o.pose = {p, heading};
  return o;
}

// An empty frame number `n` of a 60 Hz camera.
inline Frame frame_at(int n) {
  Frame f;
  f.number = n;
  f.time_s = n * (1.0 / 60.0);
  return f;
}

// Frame `n` with only the ball, seen at `p` (no velocity given).
inline Frame ball_frame(int n, Vec2 p) {
  Frame f = frame_at(n);
  f.ball = {true, p, false, {}};
  return f;
}

}  // namespace vsss::test

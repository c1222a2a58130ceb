// Camera observations, frames and referee commands staged by hand, shared by the tests that
// build them.
#pragma once
#include "core/referee/referee_command.h"
#include "core/world/frame.h"

namespace vsss::test {

// The period of a 60 Hz camera.
inline constexpr double kFramePeriodS = 1.0 / 60.0;

// The referee's GAME_ON, for no team.
inline RefereeCommand game_on() {
  RefereeCommand r;
  r.foul = Foul::GameOn;
  return r;
}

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
  f.time_s = n * kFramePeriodS;
  return f;
}

// Frame `n` with only the ball, seen at `p` (no velocity given).
inline Frame ball_frame(int n, Vec2 p) {
  Frame f = frame_at(n);
  f.ball = {true, p, false, {}};
  return f;
}

}  // namespace vsss::test

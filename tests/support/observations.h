// Camera observations for staged frames, shared by the tests that build frames by hand.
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

}  // namespace vsss::test

// What the core sends to one robot: wheel angular speeds, as FIRASim takes them.
#pragma once

namespace vsss {

struct WheelCommand {
  double left_radps = 0.0;  // positive drives the robot forward
  double right_radps = 0.0;

  bool operator==(const WheelCommand&) const = default;
};

}  // namespace vsss

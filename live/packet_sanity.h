// What makes a well-formed datagram absurd: values that no camera or referee sends, which would
// only mislead the core. A decoded packet that fails these checks is dropped whole (a packet
// with one NaN is corrupt; the next frame comes 16 ms later).
#pragma once
#include <optional>
#include <string>

#include "core/geometry/field_geometry.h"
#include "core/referee/referee_command.h"
#include "live/wire_messages.h"

namespace vsss::live {

struct SanityLimits {
  double outside_field_m = 0.5;  // beyond the walls by more than this: absurd
  double max_speed_mps = 20.0;   // a VSSS robot does about 2 m/s, a shot about 5 m/s
  double max_angular_radps = 200.0;
  double max_abs_angle_rad = 1000.0;  // angles need not be wrapped, but not astronomic
  int max_robot_id = 31;
  std::size_t max_robots_per_team = 16;
};

// Why `packet` is absurd, or nullopt when it is plausible.
std::optional<std::string> absurd_vision(const VisionPacket& packet, const FieldGeometry& field,
                                         const SanityLimits& limits = {});
std::optional<std::string> absurd_referee(const RefereeCommand& command);

}  // namespace vsss::live

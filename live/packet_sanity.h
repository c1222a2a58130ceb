// What makes a well-formed datagram absurd: values that no camera or referee sends, which would
// only mislead the core. One absurd detection (the ball at NaN, a robot 12 m off the field) is
// dropped from its frame and counted, and the rest of the frame is used: a real camera loses or
// garbles a detection every few frames, and refusing the whole frame would stop the team. What
// no detection explains (more robots than a team has, a field of NaN size) refuses the packet.
#pragma once
#include <optional>
#include <string>
#include <vector>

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
  std::size_t max_robots_per_team = kMaxRobotsPerTeam;
};

// Why a detection was dropped.
enum class DropReason {
  NotFinite,    // NaN or infinite position, orientation or velocity
  FarOutside,   // more than outside_field_m beyond the walls (or the back of a goal)
  TooFast,      // faster than max_speed_mps or max_angular_radps
  BadAngle,     // an orientation beyond max_abs_angle_rad
  BadId,        // a robot id below 0 or above max_robot_id
  ListedTwice,  // two detections of one robot: neither can be trusted
};
const char* to_string(DropReason r);

struct DroppedDetection {
  bool ball = false;  // else a robot
  TeamColor team = TeamColor::None;
  int robot_id = -1;
  DropReason reason = DropReason::NotFinite;
  std::string detail;  // for the log

  // "ball.not_finite", "robot.far_outside": the key the live loop counts by.
  std::string key() const;
};

// Removes from `packet`'s frame every absurd detection (the ball is marked not seen; a robot is
// taken off its team's list) and says which, in order: ball, yellow, blue.
std::vector<DroppedDetection> drop_absurd_detections(VisionPacket& packet,
                                                     const FieldGeometry& field,
                                                     const SanityLimits& limits = {});
// Why `packet` as a whole is absurd (too many robots for a team, a field geometry value out of
// range), or nullopt when it is plausible.
std::optional<std::string> absurd_vision(const VisionPacket& packet,
                                         const SanityLimits& limits = {});
std::optional<std::string> absurd_referee(const RefereeCommand& command);

}  // namespace vsss::live

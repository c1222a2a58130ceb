// The datagrams of FIRASim and VSSReferee (docs/protocols.md) as the project's own
// plain structs: live/protocol_codec.cpp converts them to and from protobuf, so no other file
// sees a protobuf header. SI units, field coordinates, radians (the codec converts the
// placement's degrees).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/team/team.h"
#include "core/world/frame.h"

namespace vsss::live {

// fira_message.Field: what FIRASim says of the field (metres).
struct FiraField {
  double width_m = 0.0, length_m = 0.0, goal_width_m = 0.0, goal_depth_m = 0.0;
  double center_radius_m = 0.0, penalty_width_m = 0.0, penalty_depth_m = 0.0, penalty_point_m = 0.0;

  bool operator==(const FiraField&) const = default;
};

// fira_message.sim_to_ref.Environment. `frame` holds the ball and the robots that FIRASim
// listed (all seen, with velocities); its number and time are the live loop's to set.
struct VisionPacket {
  std::uint32_t step_ms = 0;  // simulated time
  Frame frame;
  std::optional<FiraField> field;
  std::uint32_t goals_blue = 0, goals_yellow = 0;  // unreliable (docs/protocols.md): not used

  bool operator==(const VisionPacket&) const = default;
};

// One robot's wheel command in a fira_message.sim_to_ref.Command.
struct RobotWheels {
  int id = 0;
  double left_radps = 0.0;
  double right_radps = 0.0;

  bool operator==(const RobotWheels&) const = default;
};

// fira_message.sim_to_ref.Packet with its `cmd` (the replacement part is not used by teams).
struct CommandPacket {
  TeamColor team = TeamColor::Yellow;  // every command of one packet is for one team
  std::vector<RobotWheels> robots;

  bool operator==(const CommandPacket&) const = default;
};

// VSSRef.team_to_ref.VSSRef_Placement.
struct PlacementPacket {
  TeamColor team = TeamColor::Yellow;
  std::vector<PlacedRobot> robots;  // field coordinates, heading in radians
};

}  // namespace vsss::live

// Protobuf <-> the plain structs of live/wire_messages.h, for every datagram the live loop reads
// or writes. The only place that sees protobuf: decoders never throw and never let a malformed
// datagram through; they say why it was refused, so the loop can count and log it. A vision
// frame with one absurd detection is not refused: that detection is dropped and listed, the
// rest passes (live/packet_sanity.h).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/referee/referee_command.h"
#include "live/packet_sanity.h"
#include "live/wire_messages.h"

namespace vsss::live {

enum class Refusal {
  NotProtobuf,   // the bytes do not parse (truncated, random)
  WrongMessage,  // they parse, but as another message (fields of the wrong wire type, or none)
  AbsurdValue,   // the right message with values no real source sends (NaN, far off the field)
};
const char* to_string(Refusal r);

template <typename T>
struct Decoded {
  std::optional<T> value;  // set when accepted
  Refusal refusal = Refusal::NotProtobuf;
  std::string detail;                     // why it was refused, for the log
  std::vector<DroppedDetection> dropped;  // vision: detections taken out of the accepted frame
};

// fira_message.sim_to_ref.Environment, checked with live/packet_sanity.h against `field`. A
// frame without a ball has the ball not seen; absurd detections are dropped (`dropped`).
Decoded<VisionPacket> decode_environment(std::string_view bytes, const FieldGeometry& field);
// The ball is written only when seen, robots only when seen.
std::string encode_environment(const VisionPacket& packet);

// fira_message.sim_to_ref.Packet carrying `cmd`.
std::string encode_command_packet(const CommandPacket& packet);
Decoded<CommandPacket> decode_command_packet(std::string_view bytes);

// VSSRef.ref_to_team.VSSRef_Command.
Decoded<RefereeCommand> decode_referee_command(std::string_view bytes);
std::string encode_referee_command(const RefereeCommand& command);

// VSSRef.team_to_ref.VSSRef_Placement (the wire's orientation is in degrees).
std::string encode_placement(const PlacementPacket& placement);
Decoded<PlacementPacket> decode_placement(std::string_view bytes);

}  // namespace vsss::live

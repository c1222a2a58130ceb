// Fuzz target: a FIRASim datagram through the live input's checks: decode_environment, as the
// live loop decodes every vision datagram (the protobuf parse, the wire-type check, absurd_vision
// and drop_absurd_detections of live/packet_sanity.h, against the division B field), and
// decode_command_packet, as the feeder and the tests read a team's commands. Decoders never
// throw: any exception is a finding. What an accepted frame must be: sane as a whole, and,
// written again by encode_environment, accepted again with nothing left to drop.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/geometry/field_geometry.h"
#include "fuzz/fuzz_check.h"
#include "live/protocol_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vsss::fuzz::require;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const vsss::FieldGeometry field = vsss::FieldGeometry::division_b();

  const auto vision = vsss::live::decode_environment(bytes, field);
  require(vision.value || !vision.detail.empty(), "a refused vision datagram says why");
  if (vision.value) {
    require(!vsss::live::absurd_vision(*vision.value), "an accepted frame is plausible");
    const auto again =
        vsss::live::decode_environment(vsss::live::encode_environment(*vision.value), field);
    require(again.value.has_value(), "an accepted frame, written again, is accepted again");
    require(again.dropped.empty(), "an accepted frame has no absurd detection left");
  }

  const auto command = vsss::live::decode_command_packet(bytes);
  require(command.value || !command.detail.empty(), "a refused command datagram says why");
  if (command.value) {
    const auto again =
        vsss::live::decode_command_packet(vsss::live::encode_command_packet(*command.value));
    require(again.value == command.value, "an accepted command packet round-trips");
  }
  return 0;
}

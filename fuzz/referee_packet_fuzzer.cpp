// Fuzz target: a VSSReferee datagram through the live input's checks: decode_referee_command, as
// the live loop decodes every referee datagram (the protobuf parse, the wire-type check and
// absurd_referee of live/packet_sanity.h), and decode_placement, the other VSSReferee message
// the codec reads. Decoders never throw: any exception is a finding. An accepted command must be
// plausible and survive encode_referee_command unchanged (its time compared bit for bit).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_check.h"
#include "live/protocol_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vsss::fuzz::require;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);

  const auto command = vsss::live::decode_referee_command(bytes);
  require(command.value || !command.detail.empty(), "a refused referee datagram says why");
  if (command.value) {
    const vsss::RefereeCommand& c = *command.value;
    require(!vsss::live::absurd_referee(c), "an accepted referee command is plausible");
    const auto again = vsss::live::decode_referee_command(vsss::live::encode_referee_command(c));
    require(again.value.has_value(), "an accepted referee command, written again, is accepted");
    const vsss::RefereeCommand& d = *again.value;
    require(d.foul == c.foul && d.team == c.team && d.quadrant == c.quadrant && d.half == c.half &&
                std::bit_cast<std::uint64_t>(d.timestamp_s) ==
                    std::bit_cast<std::uint64_t>(c.timestamp_s),
            "an accepted referee command round-trips");
  }

  const auto placement = vsss::live::decode_placement(bytes);
  require(placement.value || !placement.detail.empty(), "a refused placement says why");
  if (placement.value) {
    const auto again = vsss::live::decode_placement(vsss::live::encode_placement(*placement.value));
    require(again.value.has_value(), "an accepted placement, written again, is accepted");
  }
  return 0;
}

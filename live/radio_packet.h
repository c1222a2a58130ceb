// The serial radio's packet (docs/radio.md): one robot's wheel speeds, framed so that a robot
// (or a test) finds packets in a byte stream, detects lost ones and rejects corrupt ones.
//   0-1  start marker 0xAA 0x55
//   2    robot id
//   3    sequence number (one per batch of commands, wraps at 256)
//   4-5  left wheel, int16 little-endian, 0.01 rad/s
//   6-7  right wheel, int16 little-endian, 0.01 rad/s
//   8-9  CRC-16/CCITT-FALSE of bytes 0-7, little-endian
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace vsss::live {

inline constexpr std::size_t kRadioPacketSize = 10;
inline constexpr std::uint8_t kRadioMarker0 = 0xAA, kRadioMarker1 = 0x55;
inline constexpr double kRadioSpeedUnitRadps = 0.01;

using RadioBytes = std::array<std::uint8_t, kRadioPacketSize>;

struct RadioPacket {
  int robot_id = 0;  // 0..255
  std::uint8_t sequence = 0;
  double left_radps = 0.0;  // after quantisation to the wire's unit
  double right_radps = 0.0;

  bool operator==(const RadioPacket&) const = default;
};

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final xor
// (check value 0x29B1 for "123456789").
std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size);

// A speed as the wire carries it: rounded to 0.01 rad/s, saturated to the int16 range, NaN as 0.
std::int16_t radio_speed_units(double radps);

RadioBytes encode_radio_packet(int robot_id, std::uint8_t sequence, double left_radps,
                               double right_radps);

// Finds packets in a byte stream: bytes before a start marker, and packets whose CRC fails, are
// skipped (one byte at a time, so a packet right after a broken one is still found).
class RadioStreamParser {
 public:
  std::vector<RadioPacket> feed(std::string_view bytes);
  std::int64_t crc_errors() const { return crc_errors_; }
  std::int64_t skipped_bytes() const { return skipped_bytes_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::int64_t crc_errors_ = 0;
  std::int64_t skipped_bytes_ = 0;
};

}  // namespace vsss::live

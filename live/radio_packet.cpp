#include "live/radio_packet.h"

#include <cmath>

namespace vsss::live {

std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= static_cast<std::uint16_t>(data[i] << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

std::int16_t radio_speed_units(double radps) {
  if (!std::isfinite(radps)) return 0;
  const double units = std::round(radps / kRadioSpeedUnitRadps);
  if (units > 32767.0) return 32767;
  if (units < -32768.0) return -32768;
  return static_cast<std::int16_t>(units);
}

RadioBytes encode_radio_packet(int robot_id, std::uint8_t sequence, double left_radps,
                               double right_radps) {
  RadioBytes b{};
  b[0] = kRadioMarker0;
  b[1] = kRadioMarker1;
  b[2] = static_cast<std::uint8_t>(robot_id);
  b[3] = sequence;
  const auto put16 = [&b](std::size_t at, std::uint16_t v) {
    b[at] = static_cast<std::uint8_t>(v & 0xFF);
    b[at + 1] = static_cast<std::uint8_t>(v >> 8);
  };
  put16(4, static_cast<std::uint16_t>(radio_speed_units(left_radps)));
  put16(6, static_cast<std::uint16_t>(radio_speed_units(right_radps)));
  put16(8, crc16_ccitt(b.data(), 8));
  return b;
}

std::vector<RadioPacket> RadioStreamParser::feed(std::string_view bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::vector<RadioPacket> out;
  std::size_t i = 0;
  const auto get16 = [this](std::size_t at) {
    return static_cast<std::uint16_t>(buffer_[at] | (buffer_[at + 1] << 8));
  };
  while (buffer_.size() - i >= kRadioPacketSize) {
    if (buffer_[i] != kRadioMarker0 || buffer_[i + 1] != kRadioMarker1) {
      ++i;
      ++skipped_bytes_;
      continue;
    }
    if (crc16_ccitt(&buffer_[i], 8) != get16(i + 8)) {
      ++crc_errors_;
      ++i;
      ++skipped_bytes_;
      continue;
    }
    RadioPacket p;
    p.robot_id = buffer_[i + 2];
    p.sequence = buffer_[i + 3];
    p.left_radps = static_cast<std::int16_t>(get16(i + 4)) * kRadioSpeedUnitRadps;
    p.right_radps = static_cast<std::int16_t>(get16(i + 6)) * kRadioSpeedUnitRadps;
    out.push_back(p);
    i += kRadioPacketSize;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(i));
  return out;
}

}  // namespace vsss::live

// The radio packet of docs/radio.md: exact bytes, the CRC, quantisation, and a stream parser
// that finds packets among garbage and drops corrupt ones.
#include "live/radio_packet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace vsss::live {
namespace {

std::string as_string(const RadioBytes& b) {
  return std::string(b.begin(), b.end());
}

TEST(live_radio_packet, CrcCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(crc16_ccitt(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0x29B1);
}

TEST(live_radio_packet, WorkedExampleOfDocsRadioMd) {
  // Robot 1, sequence 7, left 12.5 rad/s (1250 = 0x04E2), right -3.25 rad/s (-325 = 0xFEBB).
  const RadioBytes b = encode_radio_packet(1, 7, 12.5, -3.25);
  const RadioBytes expected_head = {0xAA, 0x55, 0x01, 0x07, 0xE2, 0x04, 0xBB, 0xFE, 0, 0};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(b[i], expected_head[i]) << "byte " << i;
  const std::uint16_t crc = crc16_ccitt(b.data(), 8);
  EXPECT_EQ(b[8], crc & 0xFF);
  EXPECT_EQ(b[9], crc >> 8);
  // The figure of docs/radio.md, computed independently with Python's
  // binascii.crc_hqx(bytes.fromhex("AA550107E204BBFE"), 0xFFFF).
  EXPECT_EQ(crc, 0xEE8B) << std::hex << crc;
}

TEST(live_radio_packet, QuantisationAndSaturation) {
  EXPECT_EQ(radio_speed_units(0.004), 0);
  EXPECT_EQ(radio_speed_units(0.006), 1);
  EXPECT_EQ(radio_speed_units(-0.006), -1);
  EXPECT_EQ(radio_speed_units(1e9), 32767);
  EXPECT_EQ(radio_speed_units(-1e9), -32768);
  EXPECT_EQ(radio_speed_units(std::nan("")), 0);
}

TEST(live_radio_packet, ParserFindsPacketsAmongGarbageAndDropsCorruptOnes) {
  RadioStreamParser parser;
  std::string stream = "\x55\xAA\x00garbage\xAA";  // a lone marker byte too
  stream += as_string(encode_radio_packet(0, 1, 10.0, -10.0));
  std::string corrupt = as_string(encode_radio_packet(1, 1, 5.0, 5.0));
  corrupt[5] ^= 0x10;
  stream += corrupt;
  stream += as_string(encode_radio_packet(2, 1, -0.01, 327.67));
  // A packet cut short, then a whole one (what a reopened port leaves on the wire).
  stream += as_string(encode_radio_packet(0, 2, 1.0, 1.0)).substr(0, 6);
  stream += as_string(encode_radio_packet(1, 2, 2.0, 2.0));
  std::vector<RadioPacket> got;
  // Fed in pieces of 3 bytes: packets split across reads are found.
  for (std::size_t i = 0; i < stream.size(); i += 3)
    for (const RadioPacket& p : parser.feed(stream.substr(i, 3))) got.push_back(p);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], (RadioPacket{0, 1, 10.0, -10.0}));
  EXPECT_EQ(got[1].robot_id, 2);
  EXPECT_NEAR(got[1].left_radps, -0.01, 1e-12);
  EXPECT_NEAR(got[1].right_radps, 327.67, 1e-9);
  EXPECT_EQ(got[2], (RadioPacket{1, 2, 2.0, 2.0}));
  EXPECT_GE(parser.crc_errors(), 2);
}

}  // namespace
}  // namespace vsss::live

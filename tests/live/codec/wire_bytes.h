// Protobuf wire bytes written by hand, so the codec tests check the field numbers and wire types
// of docs/protocols.md independently of the generated code.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>

namespace vsss::live::test {

class WireBytes {
 public:
  WireBytes& varint(int field, std::uint64_t v) {
    key(field, 0);
    raw_varint(v);
    return *this;
  }
  WireBytes& fixed64(int field, double v) {
    key(field, 1);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
    return *this;
  }
  WireBytes& message(int field, const WireBytes& m) {
    key(field, 2);
    raw_varint(m.bytes_.size());
    bytes_ += m.bytes_;
    return *this;
  }
  const std::string& str() const { return bytes_; }

 private:
  void key(int field, int wire_type) {
    raw_varint(static_cast<std::uint64_t>(field) << 3 | static_cast<std::uint64_t>(wire_type));
  }
  void raw_varint(std::uint64_t v) {
    while (v >= 0x80) {
      bytes_.push_back(static_cast<char>((v & 0x7F) | 0x80));
      v >>= 7;
    }
    bytes_.push_back(static_cast<char>(v));
  }
  std::string bytes_;
};

}  // namespace vsss::live::test

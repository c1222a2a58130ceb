// The bit streams the match log's blobs are made of (docs/log-format.md, "Blob encoding"): the
// primitives, exp-Golomb integers, exactly reversible double codes, texts and 2D vectors with
// back-references. What a blob holds, field by field, is replay/log_codec.h's business. A
// BitReader checks every read and count against what is left, so a damaged blob throws
// DecodeError and never reads past its end.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.h"

namespace vsss::replay::detail {

class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Vec2 values a blob refers back to instead of repeating them (a path starts where its call
// starts, a target is often a path point): this many most recent literals are searchable.
inline constexpr std::size_t kVec2Window = 32;

// A text is count(kTextLengthOrder) bytes, at most kMaxTextBytes of them.
inline constexpr int kTextLengthOrder = 3;
inline constexpr std::size_t kMaxTextBytes = 1 << 20;

class BitWriter {
 public:
  void clear();
  // The bytes written so far, the last one padded with zero bits.
  const std::string& bytes();

  void bits(std::uint64_t v, int n);                  // n <= 64 bits, least significant first
  void eg(std::uint64_t v, int k);                    // exp-Golomb of order k
  void count(std::size_t n, int k, std::size_t max);  // eg(), refusing n > max
  void se(std::int64_t v, int k);                     // zigzag, then exp-Golomb
  void f64(double v, int typical_exponent);
  void text(std::string_view s);
  void vec2(Vec2 v, int typical_exponent);

 private:
  std::string buf_;
  std::uint64_t acc_ = 0;
  int acc_bits_ = 0;
  bool flushed_ = false;
  std::vector<Vec2> history_;
};

class BitReader {
 public:
  explicit BitReader(std::string_view data)
      : data_(reinterpret_cast<const unsigned char*>(data.data())), size_bits_(data.size() * 8) {}

  std::size_t remaining_bits() const { return size_bits_ - pos_; }
  std::uint64_t bits(int n);
  std::uint64_t eg(int k);
  std::int64_t se(int k);
  double f64(int typical_exponent);
  std::string text();
  Vec2 vec2(int typical_exponent);
  // A count of at most `max` items each taking at least `min_bits`: a larger count, or one
  // larger than what is left, is damage; refusing it keeps garbage from allocating gigabytes.
  std::size_t count(int k, std::size_t min_bits, std::size_t max);
  std::int64_t se_in(int k, std::int64_t lo, std::int64_t hi, const char* what);
  std::uint64_t eg_max(int k, std::uint64_t hi, const char* what);
  // Only the zero bits padding the last byte may be left.
  void expect_end();

 private:
  std::uint64_t peek(int n) const;

  const unsigned char* data_;
  std::size_t size_bits_;
  std::size_t pos_ = 0;
  std::vector<Vec2> history_;
};

}  // namespace vsss::replay::detail

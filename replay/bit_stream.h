// The bit streams the match log's blobs are made of (docs/log-format.md, "Blob encoding"): the
// primitives, exp-Golomb integers, exactly reversible double codes, texts and 2D vectors with
// back-references. What a blob holds, field by field, is replay/log_codec.h's business. A
// BitReader checks every read and count against what is left, so a damaged blob throws
// DecodeError and never reads past its end.
#pragma once
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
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

// The low n bits (n <= 64).
inline std::uint64_t low_bits(int n) {
  return n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
}

// Signed to unsigned, small magnitudes to small numbers: 0, -1, 1, -2, ... -> 0, 1, 2, 3, ...
inline std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
inline std::int64_t unzigzag(std::uint64_t z) {
  return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
}

// The blob codecs call bits() and eg() for every field: their common cases are inline (a write
// or a read of at most 56 bits at once), the rest is in bit_stream.cpp.

class BitWriter {
 public:
  void clear();
  // The bytes written so far, the last one padded with zero bits.
  const std::string& bytes();

  // n <= 64 bits, least significant first.
  void bits(std::uint64_t v, int n) {
    // At most 56 bits at once, so that the accumulator (fewer than 8 bits pending) cannot
    // overflow.
    if (n > 56 || flushed_) return bits_in_parts(v, n);
    acc_ |= (v & low_bits(n)) << acc_bits_;
    acc_bits_ += n;
    for (; acc_bits_ >= 8; acc_bits_ -= 8, acc_ >>= 8) buf_.push_back(static_cast<char>(acc_));
  }
  // Exp-Golomb of order k: with w = v + 2^k of bit length n, n - k - 1 zeros, a one (w's top
  // bit), w's other n - 1 bits; 2n - k - 1 bits in all, one write when w < 2^28.
  void eg(std::uint64_t v, int k) {
    if (k > 27 || v >= std::uint64_t{1} << 27) return eg_long(v, k);
    const std::uint64_t w = v + (std::uint64_t{1} << k);
    const int n = 64 - std::countl_zero(w);
    const int zeros = n - k - 1;
    bits(std::uint64_t{1} << zeros | (w & low_bits(n - 1)) << (zeros + 1), 2 * n - k - 1);
  }
  // eg(), refusing n > max (std::length_error).
  void count(std::size_t n, int k, std::size_t max) {
    if (n > max) refuse_count(n, max);
    eg(n, k);
  }
  // Zigzag (0, -1, 1, -2, ... as 0, 1, 2, 3, ...), then exp-Golomb.
  void se(std::int64_t v, int k) {
    eg((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63), k);
  }
  void f64(double v, int typical_exponent);
  void text(std::string_view s);
  void vec2(Vec2 v, int typical_exponent);

 private:
  void bits_in_parts(std::uint64_t v, int n);
  void eg_long(std::uint64_t v, int k);
  [[noreturn]] static void refuse_count(std::size_t n, std::size_t max);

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
  std::uint64_t bits(int n) {
    if (n > 56 || static_cast<std::size_t>(n) > remaining_bits()) return bits_in_parts(n);
    const std::uint64_t v = peek(n);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  std::uint64_t eg(int k) {
    // A code of at most 56 bits away from the blob's end (most codes) takes one peek.
    if (remaining_bits() < 56) return eg_long(k);
    const std::uint64_t window = peek(56);
    const int zeros = std::countr_zero(window);  // 64 when the window is all zeros
    const int n = zeros + k + 1;                 // the bit length of w = v + 2^k
    if (zeros + n > 56) return eg_long(k);
    pos_ += static_cast<std::size_t>(zeros + n);
    const std::uint64_t w = std::uint64_t{1} << (n - 1) | (window >> (zeros + 1) & low_bits(n - 1));
    return w - (std::uint64_t{1} << k);
  }
  std::int64_t se(int k) {
    const std::uint64_t z = eg(k);
    return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
  }
  double f64(int typical_exponent);
  std::string text();
  Vec2 vec2(int typical_exponent);
  // A count of at most `max` items each taking at least `min_bits`: a larger count, or one
  // larger than what is left, is damage; refusing it keeps garbage from allocating gigabytes.
  std::size_t count(int k, std::size_t min_bits, std::size_t max);
  // se() and eg() of a value that must be in [lo, hi]: "<what> out of range" otherwise.
  std::int64_t se_in(int k, std::int64_t lo, std::int64_t hi, const char* what) {
    const std::int64_t v = se(k);
    if (v < lo || v > hi) out_of_range(what);
    return v;
  }
  std::uint64_t eg_max(int k, std::uint64_t hi, const char* what) {
    const std::uint64_t v = eg(k);
    if (v > hi) out_of_range(what);
    return v;
  }
  // Only the zero bits padding the last byte may be left.
  void expect_end();

 private:
  // The n <= 56 bits at the read position, zeros past the end.
  std::uint64_t peek(int n) const {
    const std::size_t byte = pos_ >> 3;
    std::uint64_t word = 0;
    if (std::endian::native == std::endian::little && byte + 8 <= size_bits_ / 8)
      std::memcpy(&word, data_ + byte, 8);  // the common case, away from the blob's end
    else
      word = last_bytes(byte);
    return word >> (pos_ & 7) & low_bits(n);
  }
  std::uint64_t last_bytes(std::size_t byte) const;
  std::uint64_t bits_in_parts(int n);
  std::uint64_t eg_long(int k);
  [[noreturn]] static void out_of_range(const char* what);

  const unsigned char* data_;
  std::size_t size_bits_;
  std::size_t pos_ = 0;
  std::vector<Vec2> history_;
};

}  // namespace vsss::replay::detail

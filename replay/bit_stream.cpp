#include "replay/bit_stream.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace vsss::replay::detail {

namespace {

using u64 = std::uint64_t;
using i64 = std::int64_t;

u64 bits_of(double v) {
  return std::bit_cast<u64>(v);
}

bool same_bits(Vec2 a, Vec2 b) {
  return bits_of(a.x) == bits_of(b.x) && bits_of(a.y) == bits_of(b.y);
}

// Double codes: a prefix for the exponent, '1' = typical, '01' = typical + 1, '001' = typical - 1,
// each followed by sign and mantissa; '000' then an exp-Golomb (order 1) code: 0 = signed zero,
// 1 = a float32 divided by a scale (what Box2D in decimetres, float metres or float millimetres
// give), 2 + zigzag(typical - exponent) = sign and mantissa of anything else.
constexpr u64 kDoubleZero = 0, kDoubleScaledFloat = 1, kDoubleFull = 2;
constexpr double kFloatScales[4] = {1.0, 10.0, 100.0, 1000.0};
constexpr i64 kMaxExponentDistance = 4096;

// Vec2 tags (2 bits): a literal (remembered), (+0, +0), a back-reference to a literal.
constexpr u64 kVec2Literal = 0, kVec2Zero = 1, kVec2BackRef = 2;

}  // namespace

// ---------------------------------------------------------------------------------------------

void BitWriter::clear() {
  buf_.clear();
  acc_ = 0;
  acc_bits_ = 0;
  flushed_ = false;
  history_.clear();
}

const std::string& BitWriter::bytes() {
  if (!flushed_ && acc_bits_ > 0) buf_.push_back(static_cast<char>(acc_ & 0xff));
  acc_ = 0;
  acc_bits_ = 0;
  flushed_ = true;
  return buf_;
}

void BitWriter::bits_in_parts(u64 v, int n) {
  if (flushed_) throw std::logic_error("BitWriter: write after bytes()");
  const int low = n / 2;
  bits(v & low_bits(low), low);
  bits(low >= 64 ? 0 : v >> low, n - low);
}

void BitWriter::eg_long(u64 v, int k) {
  // w = v + 2^k takes up to 65 bits.
  const unsigned __int128 w =
      static_cast<unsigned __int128>(v) + (static_cast<unsigned __int128>(1) << k);
  const u64 hi = static_cast<u64>(w >> 64);
  const int n = hi ? 65 : 64 - std::countl_zero(static_cast<u64>(w));
  bits(0, n - k - 1);
  bits(1, 1);
  bits(static_cast<u64>(w) & low_bits(n - 1), n - 1);
}

void BitWriter::refuse_count(std::size_t n, std::size_t max) {
  throw std::length_error("match log: " + std::to_string(n) +
                          " items exceed the format's limit of " + std::to_string(max));
}

void BitWriter::f64(double v, int typical_exponent) {
  const u64 b = bits_of(v);
  if ((b << 1) == 0) {
    bits(0, 3);
    eg(kDoubleZero, 1);
    bits(b >> 63, 1);
    return;
  }
  for (int s = 0; s < 4; ++s) {
    const double scaled = v * kFloatScales[s];
    // Converting a finite double beyond float's range is undefined: skip those.
    if (std::isfinite(scaled) && std::abs(scaled) > std::numeric_limits<float>::max()) continue;
    const float f = static_cast<float>(scaled);
    if (bits_of(static_cast<double>(f) / kFloatScales[s]) == b) {
      bits(0, 3);
      eg(kDoubleScaledFloat, 1);
      bits(static_cast<u64>(s), 2);
      bits(std::bit_cast<std::uint32_t>(f), 32);
      return;
    }
  }
  const i64 e = static_cast<i64>((b >> 52) & 0x7ff);
  if (e == typical_exponent) {
    bits(1, 1);
  } else if (e == typical_exponent + 1) {
    bits(0b10, 2);
  } else if (e == typical_exponent - 1) {
    bits(0b100, 3);
  } else {
    bits(0, 3);
    eg(kDoubleFull + zigzag(typical_exponent - e), 1);
  }
  bits(b >> 63, 1);
  bits(b & low_bits(52), 52);
}

void BitWriter::text(std::string_view s) {
  count(s.size(), kTextLengthOrder, kMaxTextBytes);
  for (char c : s) bits(static_cast<unsigned char>(c), 8);
}

void BitWriter::vec2(Vec2 v, int typical_exponent) {
  if (bits_of(v.x) == 0 && bits_of(v.y) == 0) {
    bits(kVec2Zero, 2);
    return;
  }
  const std::size_t n = history_.size();
  for (std::size_t k = 0; k < n && k < kVec2Window; ++k) {
    if (same_bits(history_[n - 1 - k], v)) {
      bits(kVec2BackRef, 2);
      eg(k, 1);
      return;
    }
  }
  bits(kVec2Literal, 2);
  f64(v.x, typical_exponent);
  f64(v.y, typical_exponent);
  history_.push_back(v);
}

// ---------------------------------------------------------------------------------------------

u64 BitReader::last_bytes(std::size_t byte) const {
  u64 word = 0;
  for (std::size_t i = 0; i < 8 && byte + i < size_bits_ / 8; ++i)
    word |= static_cast<u64>(data_[byte + i]) << (8 * i);
  return word;
}

u64 BitReader::bits_in_parts(int n) {
  if (static_cast<std::size_t>(n) > remaining_bits()) throw DecodeError("blob ends early");
  const u64 low = bits(32);
  return low | bits(n - 32) << 32;
}

u64 BitReader::eg_long(int k) {
  int zeros = 0;
  for (;;) {
    const int n = static_cast<int>(std::min<std::size_t>(56, remaining_bits()));
    if (n == 0) throw DecodeError("blob ends early");
    const u64 window = peek(n);
    if (window == 0) {
      zeros += n;
      pos_ += static_cast<std::size_t>(n);
    } else {
      const int z = std::countr_zero(window);
      zeros += z;
      pos_ += static_cast<std::size_t>(z) + 1;  // the zeros and the one that ends them
      break;
    }
    if (zeros > 64 - k) break;
  }
  if (zeros > 64 - k) throw DecodeError("exp-Golomb code longer than 64 bits");
  const int n = zeros + k + 1;
  const unsigned __int128 w = (static_cast<unsigned __int128>(1) << (n - 1)) | bits(n - 1);
  const unsigned __int128 v = w - (static_cast<unsigned __int128>(1) << k);
  if (v > std::numeric_limits<u64>::max()) throw DecodeError("exp-Golomb code overflows");
  return static_cast<u64>(v);
}

double BitReader::f64(int typical_exponent) {
  i64 e;
  if (bits(1)) {
    e = typical_exponent;
  } else if (bits(1)) {
    e = typical_exponent + 1;
  } else if (bits(1)) {
    e = typical_exponent - 1;
  } else {
    const u64 code = eg(1);
    if (code == kDoubleZero) return std::bit_cast<double>(bits(1) << 63);
    if (code == kDoubleScaledFloat) {
      const double scale = kFloatScales[bits(2)];
      const auto f = std::bit_cast<float>(static_cast<std::uint32_t>(bits(32)));
      return static_cast<double>(f) / scale;
    }
    const i64 distance = unzigzag(code - kDoubleFull);
    if (distance < -kMaxExponentDistance || distance > kMaxExponentDistance)
      throw DecodeError("bad double exponent");
    e = typical_exponent - distance;
  }
  if (e < 0 || e > 0x7ff) throw DecodeError("bad double exponent");
  const u64 sign = bits(1);
  const u64 mantissa = bits(52);
  return std::bit_cast<double>(sign << 63 | static_cast<u64>(e) << 52 | mantissa);
}

std::string BitReader::text() {
  const std::size_t n = count(kTextLengthOrder, 8, kMaxTextBytes);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(bits(8));
  return s;
}

Vec2 BitReader::vec2(int typical_exponent) {
  const u64 tag = bits(2);
  if (tag == kVec2Zero) return {};
  if (tag == kVec2Literal) {
    Vec2 v;
    v.x = f64(typical_exponent);
    v.y = f64(typical_exponent);
    history_.push_back(v);
    return v;
  }
  if (tag != kVec2BackRef) throw DecodeError("bad vector tag");
  const u64 k = eg(1);
  if (k >= history_.size() || k >= kVec2Window) throw DecodeError("bad vector back-reference");
  return history_[history_.size() - 1 - k];
}

std::size_t BitReader::count(int k, std::size_t min_bits, std::size_t max) {
  const u64 n = eg(k);
  if (n > max) throw DecodeError("count exceeds the format's limit");
  if (n > remaining_bits() / (min_bits ? min_bits : 1)) throw DecodeError("count exceeds the blob");
  return static_cast<std::size_t>(n);
}

void BitReader::out_of_range(const char* what) {
  throw DecodeError(std::string(what) + " out of range");
}

void BitReader::expect_end() {
  const std::size_t left = remaining_bits();
  if (left >= 8 || (left > 0 && bits(static_cast<int>(left)) != 0))
    throw DecodeError("trailing data after the blob's content");
}

}  // namespace vsss::replay::detail

#include "replay/log_codec.h"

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

bool all_zero_bits(std::initializer_list<double> values) {
  for (double v : values)
    if (bits_of(v) != 0) return false;
  return true;
}

u64 zigzag(i64 v) {
  return (static_cast<u64>(v) << 1) ^ static_cast<u64>(v >> 63);
}

i64 unzigzag(u64 v) {
  return static_cast<i64>(v >> 1) ^ -static_cast<i64>(v & 1);
}

u64 low_mask(int n) {
  return n >= 64 ? ~u64{0} : (u64{1} << n) - 1;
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

void check_status(u64 v) {
  if (v > 2) throw DecodeError("bad node status");
}

Role role_from(u64 v) {
  const auto r = role_from_code(static_cast<i64>(v));
  if (!r) throw DecodeError("bad role");
  return *r;
}

void encode_robot(const RobotObservation& r, BitWriter& w) {
  w.se(r.id, 0);
  const bool pose = !all_zero_bits({r.pose.position_m.x, r.pose.position_m.y, r.pose.heading_rad});
  const bool velocity = !all_zero_bits({r.velocity_mps.x, r.velocity_mps.y});
  const bool angular = !all_zero_bits({r.angular_velocity_radps});
  w.bits(r.seen, 1);
  w.bits(r.has_velocity, 1);
  w.bits(pose, 1);
  w.bits(velocity, 1);
  w.bits(angular, 1);
  if (pose) {
    w.f64(r.pose.position_m.x, exponent::kPosition);
    w.f64(r.pose.position_m.y, exponent::kPosition);
    w.f64(r.pose.heading_rad, exponent::kHeading);
  }
  if (velocity) {
    w.f64(r.velocity_mps.x, exponent::kSpeed);
    w.f64(r.velocity_mps.y, exponent::kSpeed);
  }
  if (angular) w.f64(r.angular_velocity_radps, exponent::kAngularSpeed);
}

RobotObservation decode_robot(BitReader& r) {
  RobotObservation o;
  o.id = static_cast<int>(
      r.se_in(0, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), "robot id"));
  o.seen = r.bits(1);
  o.has_velocity = r.bits(1);
  const bool pose = r.bits(1), velocity = r.bits(1), angular = r.bits(1);
  if (pose) {
    o.pose.position_m.x = r.f64(exponent::kPosition);
    o.pose.position_m.y = r.f64(exponent::kPosition);
    o.pose.heading_rad = r.f64(exponent::kHeading);
  }
  if (velocity) {
    o.velocity_mps.x = r.f64(exponent::kSpeed);
    o.velocity_mps.y = r.f64(exponent::kSpeed);
  }
  if (angular) o.angular_velocity_radps = r.f64(exponent::kAngularSpeed);
  return o;
}

// The fewest bits an encoded robot observation takes: id and five flags.
constexpr std::size_t kMinRobotBits = 6;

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

void BitWriter::bits(u64 v, int n) {
  if (flushed_) throw std::logic_error("BitWriter: write after bytes()");
  // At most 56 bits at a time, so that the accumulator (fewer than 8 bits pending) never
  // overflows.
  while (n > 0) {
    const int take = n < 56 ? n : 56;
    acc_ |= (v & low_mask(take)) << acc_bits_;
    acc_bits_ += take;
    v = take >= 64 ? 0 : v >> take;
    n -= take;
    while (acc_bits_ >= 8) {
      buf_.push_back(static_cast<char>(acc_ & 0xff));
      acc_ >>= 8;
      acc_bits_ -= 8;
    }
  }
}

void BitWriter::eg(u64 v, int k) {
  // w = v + 2^k takes up to 65 bits; n - k - 1 zeros, a one (w's top bit), w's other n - 1 bits.
  const unsigned __int128 w =
      static_cast<unsigned __int128>(v) + (static_cast<unsigned __int128>(1) << k);
  const u64 hi = static_cast<u64>(w >> 64);
  const int n = hi ? 65 : 64 - std::countl_zero(static_cast<u64>(w));
  bits(0, n - k - 1);
  bits(1, 1);
  bits(static_cast<u64>(w) & low_mask(n - 1), n - 1);
}

void BitWriter::count(std::size_t n, int k, std::size_t max) {
  if (n > max)
    throw std::length_error("match log: " + std::to_string(n) +
                            " items exceed the format's limit of " + std::to_string(max));
  eg(n, k);
}

void BitWriter::se(i64 v, int k) {
  eg(zigzag(v), k);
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
  bits(b & low_mask(52), 52);
}

void BitWriter::text(std::string_view s) {
  count(s.size(), 3, limit::kTextBytes);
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

u64 BitReader::peek(int n) const {
  // Up to 8 bytes from the current one, never past the end; n <= 56 so the shift fits.
  const std::size_t byte = pos_ >> 3;
  const std::size_t size_bytes = size_bits_ / 8;
  u64 word = 0;
  if (std::endian::native == std::endian::little && byte + 8 <= size_bytes) {
    std::memcpy(&word, data_ + byte, 8);  // the common case, away from the blob's end
  } else {
    for (std::size_t i = 0; i < 8 && byte + i < size_bytes; ++i)
      word |= static_cast<u64>(data_[byte + i]) << (8 * i);
  }
  return (word >> (pos_ & 7)) & low_mask(n);
}

u64 BitReader::bits(int n) {
  if (static_cast<std::size_t>(n) > remaining_bits()) throw DecodeError("blob ends early");
  if (n > 56) {
    const u64 low = bits(32);
    return low | bits(n - 32) << 32;
  }
  const u64 v = peek(n);
  pos_ += static_cast<std::size_t>(n);
  return v;
}

u64 BitReader::eg(int k) {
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

i64 BitReader::se(int k) {
  return unzigzag(eg(k));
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
  const std::size_t n = count(3, 8, limit::kTextBytes);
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

i64 BitReader::se_in(int k, i64 lo, i64 hi, const char* what) {
  const i64 v = se(k);
  if (v < lo || v > hi) throw DecodeError(std::string(what) + " out of range");
  return v;
}

u64 BitReader::eg_max(int k, u64 hi, const char* what) {
  const u64 v = eg(k);
  if (v > hi) throw DecodeError(std::string(what) + " out of range");
  return v;
}

void BitReader::expect_end() {
  const std::size_t left = remaining_bits();
  if (left >= 8 || (left > 0 && bits(static_cast<int>(left)) != 0))
    throw DecodeError("trailing data after the blob's content");
}

// ---------------------------------------------------------------------------------------------

void encode_frame(const Frame& f, FrameColumns& cols, BitWriter& w) {
  w.clear();
  cols = FrameColumns{};
  cols.time_s = f.time_s;
  cols.ball_seen = f.ball.seen;
  cols.ball_x = f.ball.position_m.x;
  cols.ball_y = f.ball.position_m.y;
  cols.ball_has_velocity = f.ball.has_velocity;
  cols.ball_vx = f.ball.velocity_mps.x;
  cols.ball_vy = f.ball.velocity_mps.y;
  // The columns serve SQL; the rare value a REAL column cannot keep sends all of them here.
  const bool exact = column_exact(cols.time_s) && column_exact(cols.ball_x) &&
                     column_exact(cols.ball_y) && column_exact(cols.ball_vx) &&
                     column_exact(cols.ball_vy);
  w.bits(!exact, 1);
  if (!exact) {
    w.bits(bits_of(f.time_s), 64);
    w.bits(f.ball.seen, 1);
    w.bits(f.ball.has_velocity, 1);
    for (double v :
         {f.ball.position_m.x, f.ball.position_m.y, f.ball.velocity_mps.x, f.ball.velocity_mps.y})
      w.bits(bits_of(v), 64);
  }
  w.count(f.yellow.size(), 1, limit::kRobots);
  for (const auto& r : f.yellow) encode_robot(r, w);
  w.count(f.blue.size(), 1, limit::kRobots);
  for (const auto& r : f.blue) encode_robot(r, w);
}

Frame decode_frame(std::int64_t number, const FrameColumns& cols, std::string_view blob) {
  BitReader r(blob);
  Frame f;
  f.number = number;
  if (r.bits(1)) {
    f.time_s = std::bit_cast<double>(r.bits(64));
    f.ball.seen = r.bits(1);
    f.ball.has_velocity = r.bits(1);
    f.ball.position_m.x = std::bit_cast<double>(r.bits(64));
    f.ball.position_m.y = std::bit_cast<double>(r.bits(64));
    f.ball.velocity_mps.x = std::bit_cast<double>(r.bits(64));
    f.ball.velocity_mps.y = std::bit_cast<double>(r.bits(64));
  } else {
    if (cols.any_null) throw DecodeError("a frame column is NULL");
    f.time_s = cols.time_s;
    f.ball.seen = cols.ball_seen;
    f.ball.position_m = {cols.ball_x, cols.ball_y};
    f.ball.has_velocity = cols.ball_has_velocity;
    f.ball.velocity_mps = {cols.ball_vx, cols.ball_vy};
  }
  f.yellow.resize(r.count(1, kMinRobotBits, limit::kRobots));
  for (auto& o : f.yellow) o = decode_robot(r);
  f.blue.resize(r.count(1, kMinRobotBits, limit::kRobots));
  for (auto& o : f.blue) o = decode_robot(r);
  r.expect_end();
  return f;
}

// ---------------------------------------------------------------------------------------------

std::uint64_t standard_rrt_seed(std::uint64_t match_seed, std::int64_t frame, int robot_id,
                                int call_index) {
  auto mix = [](u64 z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  };
  constexpr u64 kGolden = 0x9E3779B97F4A7C15ULL;
  u64 h = mix(match_seed + kGolden);
  h = mix((h ^ static_cast<u64>(frame)) + kGolden);
  h = mix((h ^ static_cast<u64>(static_cast<i64>(robot_id))) + kGolden);
  h = mix((h ^ static_cast<u64>(static_cast<i64>(call_index))) + kGolden);
  return h;
}

void encode_trace(const TickTrace& t, std::uint64_t match_seed, const StringInterner& intern,
                  TickColumns& cols, BitWriter& w) {
  w.clear();
  cols = TickColumns{};
  cols.time_s = t.time_s;
  cols.world_ns = t.world_ns;
  cols.coach_ns = t.coach_ns;
  cols.total_ns = t.total_ns;
  const bool time_inline = !column_exact(t.time_s);
  w.bits(time_inline, 1);
  if (time_inline) w.bits(bits_of(t.time_s), 64);

  w.count(t.switches.size(), 0, limit::kSwitches);
  for (const auto& s : t.switches) {
    w.se(s.robot_id, 0);
    w.bits(static_cast<u64>(s.from), 2);
    w.bits(static_cast<u64>(s.to), 2);
    w.text(s.reason);
    w.count(s.costs.size(), 1, limit::kCosts);
    for (const auto& c : s.costs) {
      w.se(c.robot_id, 0);
      w.f64(c.to_ball_s, exponent::kCost);
      w.f64(c.to_own_goal_m, exponent::kCost);
    }
  }

  w.count(t.robots.size(), 1, limit::kRobots);
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    const RobotTrace& r = t.robots[i];
    if (i < static_cast<std::size_t>(kRobotColumnSlots)) {
      cols.slots[i] = {true, r.robot_id, static_cast<i64>(r.role)};
    } else {
      w.se(r.robot_id, 0);
      w.bits(static_cast<u64>(r.role), 2);
    }
    w.bits(r.present, 1);
    w.bits(static_cast<u64>(r.root_status), 2);
    w.f64(r.command.left_radps, exponent::kWheel);
    w.f64(r.command.right_radps, exponent::kWheel);
    w.count(r.nodes.size(), 3, limit::kNodes);
    i64 prev = -1;
    for (const auto& n : r.nodes) {
      w.se(static_cast<i64>(n.node_id) - prev - 1, 0);
      w.bits(static_cast<u64>(n.status), 2);
      w.eg(n.duration_ns, 10);
      prev = n.node_id;
    }
    w.count(r.halted.size(), 0, limit::kHalted);
    prev = -1;
    for (auto id : r.halted) {
      w.se(static_cast<i64>(id) - prev - 1, 0);
      prev = id;
    }
    w.count(r.rrt_calls.size(), 0, limit::kRrtCalls);
    for (std::size_t k = 0; k < r.rrt_calls.size(); ++k) {
      const RrtCall& c = r.rrt_calls[k];
      w.eg(intern(c.purpose), 0);
      w.vec2(c.start_m);
      w.vec2(c.goal_m);
      w.vec2(c.start_used_m);
      w.vec2(c.goal_used_m);
      const bool standard_seed =
          c.seed == standard_rrt_seed(match_seed, t.frame_number, r.robot_id, static_cast<int>(k));
      w.bits(standard_seed, 1);
      if (!standard_seed) w.bits(c.seed, 64);
      w.se(c.max_iterations, 8);
      w.se(c.iterations, 8);
      w.bits(c.solved, 1);
      w.se(c.tree_vertices, 8);
      // RRTConnect's two trees give edges = vertices - 2: the difference is a few bits.
      w.se(static_cast<i64>(c.tree_vertices) - c.tree_edges, 0);
      w.se(c.duration_ns, 14);
      w.count(c.path_m.size(), 2, limit::kPathPoints);
      for (const auto& p : c.path_m) w.vec2(p);
    }
    w.vec2(r.target_m);
    w.se(r.tree_ns, 14);
    w.se(r.control_ns, 10);
  }
}

TickTrace decode_trace(std::int64_t frame, const TickColumns& cols, std::string_view blob,
                       std::uint64_t match_seed, const StringLookup& lookup, int& missing_strings) {
  constexpr i64 kIntMin = std::numeric_limits<int>::min();
  constexpr i64 kIntMax = std::numeric_limits<int>::max();
  constexpr i64 kI32Min = std::numeric_limits<std::int32_t>::min();
  constexpr i64 kI32Max = std::numeric_limits<std::int32_t>::max();
  constexpr i64 kNodeIdMax = std::numeric_limits<std::uint16_t>::max();
  BitReader r(blob);
  TickTrace t;
  t.frame_number = frame;
  t.world_ns = cols.world_ns;
  t.coach_ns = cols.coach_ns;
  t.total_ns = cols.total_ns;
  if (r.bits(1)) {
    t.time_s = std::bit_cast<double>(r.bits(64));
  } else {
    if (cols.time_null) throw DecodeError("the tick's time_s is NULL");
    t.time_s = cols.time_s;
  }

  // A switch takes at least robot, from, to, reason length and cost count: 11 bits.
  t.switches.resize(r.count(0, 11, limit::kSwitches));
  for (auto& s : t.switches) {
    s.robot_id = static_cast<int>(r.se_in(0, kIntMin, kIntMax, "switch robot"));
    s.from = role_from(r.bits(2));
    s.to = role_from(r.bits(2));
    s.reason = r.text();
    s.costs.resize(r.count(1, 7, limit::kCosts));
    for (auto& c : s.costs) {
      c.robot_id = static_cast<int>(r.se_in(0, kIntMin, kIntMax, "cost robot"));
      c.to_ball_s = r.f64(exponent::kCost);
      c.to_own_goal_m = r.f64(exponent::kCost);
    }
  }

  // A robot takes at least 24 bits: flags, two commands, counts, target, durations.
  t.robots.resize(r.count(1, 24, limit::kRobots));
  for (std::size_t i = 0; i < t.robots.size(); ++i) {
    RobotTrace& rt = t.robots[i];
    if (i < static_cast<std::size_t>(kRobotColumnSlots)) {
      const auto& slot = cols.slots[i];
      if (!slot.present) throw DecodeError("robot column is NULL");
      if (slot.robot_id < kIntMin || slot.robot_id > kIntMax)
        throw DecodeError("robot column out of range");
      rt.robot_id = static_cast<int>(slot.robot_id);
      const auto role = role_from_code(slot.role);
      if (!role) throw DecodeError("bad role column");
      rt.role = *role;
    } else {
      rt.robot_id = static_cast<int>(r.se_in(0, kIntMin, kIntMax, "robot id"));
      rt.role = role_from(r.bits(2));
    }
    rt.present = r.bits(1);
    const u64 root = r.bits(2);
    check_status(root);
    rt.root_status = static_cast<bt::Status>(root);
    rt.command.left_radps = r.f64(exponent::kWheel);
    rt.command.right_radps = r.f64(exponent::kWheel);

    // A node takes at least id delta, status and duration: 14 bits.
    rt.nodes.resize(r.count(3, 14, limit::kNodes));
    i64 prev = -1;
    for (auto& n : rt.nodes) {
      const i64 id = prev + 1 + r.se_in(0, -kNodeIdMax - 1, kNodeIdMax, "node id");
      if (id < 0 || id > kNodeIdMax) throw DecodeError("node id out of range");
      n.node_id = static_cast<std::uint16_t>(id);
      const u64 status = r.bits(2);
      check_status(status);
      n.status = static_cast<bt::Status>(status);
      n.duration_ns = static_cast<std::uint32_t>(
          r.eg_max(10, std::numeric_limits<std::uint32_t>::max(), "node duration"));
      prev = id;
    }
    rt.halted.resize(r.count(0, 1, limit::kHalted));
    prev = -1;
    for (auto& h : rt.halted) {
      const i64 id = prev + 1 + r.se_in(0, -kNodeIdMax - 1, kNodeIdMax, "halted node id");
      if (id < 0 || id > kNodeIdMax) throw DecodeError("halted node id out of range");
      h = static_cast<std::uint16_t>(id);
      prev = id;
    }
    // A call takes at least 24 bits: purpose, four vector tags, seed flag, counts and more.
    rt.rrt_calls.resize(r.count(0, 24, limit::kRrtCalls));
    for (std::size_t k = 0; k < rt.rrt_calls.size(); ++k) {
      RrtCall& c = rt.rrt_calls[k];
      const u64 sid = r.eg(0);
      if (const std::string* s = lookup(sid)) {
        c.purpose = *s;
      } else {
        c.purpose = std::string(1, '?');  // not = "?": GCC 12 warns falsely (bug 105329)
        ++missing_strings;
      }
      c.start_m = r.vec2();
      c.goal_m = r.vec2();
      c.start_used_m = r.vec2();
      c.goal_used_m = r.vec2();
      c.seed = r.bits(1) ? standard_rrt_seed(match_seed, frame, rt.robot_id, static_cast<int>(k))
                         : r.bits(64);
      c.max_iterations = static_cast<std::int32_t>(r.se_in(8, kI32Min, kI32Max, "max_iterations"));
      c.iterations = static_cast<std::int32_t>(r.se_in(8, kI32Min, kI32Max, "iterations"));
      c.solved = r.bits(1);
      c.tree_vertices = static_cast<std::int32_t>(r.se_in(8, kI32Min, kI32Max, "tree vertices"));
      const i64 edges = c.tree_vertices - r.se_in(0, -(i64{1} << 33), i64{1} << 33, "tree edges");
      if (edges < kI32Min || edges > kI32Max) throw DecodeError("tree edges out of range");
      c.tree_edges = static_cast<std::int32_t>(edges);
      c.duration_ns = r.se(14);
      c.path_m.resize(r.count(2, 2, limit::kPathPoints));
      for (auto& p : c.path_m) p = r.vec2();
    }
    rt.target_m = r.vec2();
    rt.tree_ns = r.se(14);
    rt.control_ns = r.se(10);
  }
  r.expect_end();
  return t;
}

}  // namespace vsss::replay::detail

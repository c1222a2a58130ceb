#include "replay/log_codec.h"

#include <bit>
#include <concepts>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace vsss::replay::detail {

namespace {

using u64 = std::uint64_t;
using i64 = std::int64_t;

bool all_zero_bits(std::initializer_list<double> values) {
  for (double v : values)
    if (std::bit_cast<u64>(v) != 0) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// The blobs, field by field in blob order (docs/log-format.md, "Frame blob" and "Trace blob").
// Each function serves both directions: `Stream` is the Encoder or the Decoder below. A flag
// the writer derives from the values (a group of doubles all +0.0, a value the columns cannot
// keep) is computed before s.flag(), which writes it, or reads it over what was computed.

// The time and the ball of a frame, from the row's columns (decode only).
void take_columns(const FrameColumns& cols, Frame& f) {
  if (cols.any_null) throw DecodeError("a frame column is NULL");
  f.time_s = cols.time_s;
  f.ball.seen = cols.ball_seen;
  f.ball.position_m = {cols.ball_x, cols.ball_y};
  f.ball.has_velocity = cols.ball_has_velocity;
  f.ball.velocity_mps = {cols.ball_vx, cols.ball_vy};
}

bool columns_exact(const FrameColumns& cols) {
  return column_exact(cols.time_s) && column_exact(cols.ball_x) && column_exact(cols.ball_y) &&
         column_exact(cols.ball_vx) && column_exact(cols.ball_vy);
}

template <class Stream>
void observation_fields(Stream& s, RobotObservation& r) {
  s.se(r.id, order::kRobotId, "robot id");
  s.flag(r.seen);
  s.flag(r.has_velocity);
  // A group all +0.0 (a robot never seen, one without velocity) is its 0 flag alone.
  bool pose = !all_zero_bits({r.pose.position_m.x, r.pose.position_m.y, r.pose.heading_rad});
  bool velocity = !all_zero_bits({r.velocity_mps.x, r.velocity_mps.y});
  bool angular = !all_zero_bits({r.angular_velocity_radps});
  s.flag(pose);
  s.flag(velocity);
  s.flag(angular);
  if (pose) {
    s.f64(r.pose.position_m.x, exponent::kPosition);
    s.f64(r.pose.position_m.y, exponent::kPosition);
    s.f64(r.pose.heading_rad, exponent::kHeading);
  }
  if (velocity) {
    s.f64(r.velocity_mps.x, exponent::kSpeed);
    s.f64(r.velocity_mps.y, exponent::kSpeed);
  }
  if (angular) s.f64(r.angular_velocity_radps, exponent::kAngularSpeed);
}

// `cols` are the row's plain columns, which encode_frame filled from `f`.
template <class Stream>
void frame_fields(Stream& s, Frame& f, const FrameColumns& cols) {
  // The columns serve SQL; the rare value a REAL column cannot keep sends all of them here.
  bool inline_ball = !columns_exact(cols);
  s.flag(inline_ball);
  if (inline_ball) {
    s.raw(f.time_s);
    s.flag(f.ball.seen);
    s.flag(f.ball.has_velocity);
    s.raw(f.ball.position_m.x);
    s.raw(f.ball.position_m.y);
    s.raw(f.ball.velocity_mps.x);
    s.raw(f.ball.velocity_mps.y);
  } else if constexpr (Stream::kReading) {
    take_columns(cols, f);
  }
  for (RobotObservation& r : s.list(f.yellow, count::kFrameRobots)) observation_fields(s, r);
  for (RobotObservation& r : s.list(f.blue, count::kFrameRobots)) observation_fields(s, r);
}

template <class Stream>
void switch_fields(Stream& s, RoleSwitch& sw) {
  s.se(sw.robot_id, order::kRobotId, "switch robot");
  s.code(sw.from, kRoleCode);
  s.code(sw.to, kRoleCode);
  s.text(sw.reason);
  for (RoleCosts& c : s.list(sw.costs, count::kCosts)) {
    s.se(c.robot_id, order::kRobotId, "cost robot");
    s.f64(c.to_ball_s, exponent::kCost);
    s.f64(c.to_own_goal_m, exponent::kCost);
  }
}

// `standard_seed`: the seed the core gives this call (standard_rrt_seed()).
template <class Stream>
void rrt_call_fields(Stream& s, RrtCall& c, u64 standard_seed) {
  s.string_id(c.purpose);
  s.vec2(c.start_m);
  s.vec2(c.goal_m);
  s.vec2(c.start_used_m);
  s.vec2(c.goal_used_m);
  s.usually(c.seed, standard_seed);
  s.se(c.max_iterations, order::kRrtIterations, "max_iterations");
  s.se(c.iterations, order::kRrtIterations, "iterations");
  s.flag(c.solved);
  s.se(c.tree_vertices, order::kRrtTreeVertices, "tree vertices");
  // RRTConnect's two trees give edges = vertices - 2: the difference is a few bits.
  s.below(c.tree_edges, c.tree_vertices, order::kRrtEdgeShortfall, "tree edges");
  s.se(c.duration_ns, order::kRrtDuration, "RRT duration");
  for (Vec2& p : s.list(c.path_m, count::kPathPoints)) s.vec2(p);
}

// A robot's tick after its id and role.
template <class Stream>
void robot_fields(Stream& s, RobotTrace& r, u64 match_seed, i64 frame) {
  s.flag(r.present);
  s.code(r.root_status, kStatusCode);
  s.f64(r.command.left_radps, exponent::kWheel);
  s.f64(r.command.right_radps, exponent::kWheel);
  i64 previous = -1;  // ids count from the one before the first
  for (NodeTick& n : s.list(r.nodes, count::kNodes)) {
    s.delta(n.node_id, previous, order::kNodeIdStep, "node id");
    s.code(n.status, kStatusCode);
    s.eg(n.duration_ns, order::kNodeDuration, "node duration");
  }
  previous = -1;
  for (std::uint16_t& id : s.list(r.halted, count::kHalted))
    s.delta(id, previous, order::kNodeIdStep, "halted node id");
  std::vector<RrtCall>& calls = s.list(r.rrt_calls, count::kRrtCalls);
  for (std::size_t k = 0; k < calls.size(); ++k)
    rrt_call_fields(s, calls[k],
                    standard_rrt_seed(match_seed, frame, r.robot_id, static_cast<int>(k)));
  s.vec2(r.target_m);
  s.se(r.tree_ns, order::kTreeDuration, "tree_ns");
  s.se(r.control_ns, order::kControlDuration, "control_ns");
}

// A robot's id and role from the row's columns (decode only).
void take_slot(const TickColumns::Slot& slot, RobotTrace& r) {
  if (!slot.present) throw DecodeError("robot column is NULL");
  if (slot.robot_id < std::numeric_limits<int>::min() ||
      slot.robot_id > std::numeric_limits<int>::max())
    throw DecodeError("robot column out of range");
  r.robot_id = static_cast<int>(slot.robot_id);
  const auto role = role_from_code(slot.role);
  if (!role) throw DecodeError("bad role column");
  r.role = *role;
}

// `cols` are the row's plain columns, which encode_trace filled from `t`.
template <class Stream>
void trace_fields(Stream& s, TickTrace& t, const TickColumns& cols, u64 match_seed) {
  bool inline_time = !column_exact(cols.time_s);
  s.flag(inline_time);
  if (inline_time) {
    s.raw(t.time_s);
  } else if constexpr (Stream::kReading) {
    if (cols.time_null) throw DecodeError("the tick's time_s is NULL");
    t.time_s = cols.time_s;
  }
  for (RoleSwitch& sw : s.list(t.switches, count::kSwitches)) switch_fields(s, sw);
  std::vector<RobotTrace>& robots = s.list(t.robots, count::kTraceRobots);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    // The first robots' ids and roles are the row's columns.
    if (i >= static_cast<std::size_t>(kRobotColumnSlots)) {
      s.se(robots[i].robot_id, order::kRobotId, "robot id");
      s.code(robots[i].role, kRoleCode);
    } else if constexpr (Stream::kReading) {
      take_slot(cols.slots[i], robots[i]);
    }
    robot_fields(s, robots[i], match_seed, t.frame_number);
  }
}

// ---------------------------------------------------------------------------------------------
// The two directions: the same calls (log_codec.h lists them), one writing, one reading.

// Writes each field it is given.
class Encoder {
 public:
  static constexpr bool kReading = false;

  explicit Encoder(BitWriter& w, const StringInterner* intern = nullptr) : w_(w), intern_(intern) {}

  // u(1)
  void flag(bool b) { w_.bits(b, 1); }
  // u(c.bits)
  template <class Enum>
  void code(Enum e, const EnumCode& c) {
    w_.bits(static_cast<u64>(e), c.bits);
  }
  // se(k), eg(k)
  template <std::signed_integral Int>
  void se(Int v, int k, const char* /*what*/) {
    w_.se(v, k);
  }
  template <std::unsigned_integral Int>
  void eg(Int v, int k, const char* /*what*/) {
    w_.eg(v, k);
  }
  // se(k) of v - previous - 1 (0 when v follows previous); previous becomes v.
  template <std::integral Int>
  void delta(Int v, i64& previous, int k, const char* /*what*/) {
    w_.se(static_cast<i64>(v) - previous - 1, k);
    previous = v;
  }
  // se(k) of base - v.
  template <std::integral Int>
  void below(Int v, Int base, int k, const char* /*what*/) {
    w_.se(static_cast<i64>(base) - v, k);
  }
  // f64(T), u(64) of the IEEE bits, vec2, text
  void f64(double v, int typical_exponent) { w_.f64(v, typical_exponent); }
  void raw(double v) { w_.bits(std::bit_cast<u64>(v), 64); }
  void vec2(Vec2 v) { w_.vec2(v, exponent::kPosition); }
  void text(const std::string& s) { w_.text(s); }
  // eg(order::kStringId) of the text's id in the strings table.
  void string_id(const std::string& s) { w_.eg((*intern_)(s), order::kStringId); }
  // u(1) v == expected; if not, u(64) v.
  void usually(u64 v, u64 expected) {
    w_.bits(v == expected, 1);
    if (v != expected) w_.bits(v, 64);
  }
  // count(c.order), refusing more than c.max; the caller then gives each item.
  template <class T>
  std::vector<T>& list(std::vector<T>& items, const CountCode& c) {
    w_.count(items.size(), c.order, c.max);
    return items;
  }

 private:
  BitWriter& w_;
  const StringInterner* intern_;
};

// Reads each field it is given, and checks it: a value out of its field's range or beyond its
// code's limit, and a count beyond what is left, throw DecodeError.
class Decoder {
 public:
  static constexpr bool kReading = true;

  explicit Decoder(std::string_view blob, const StringLookup* lookup = nullptr,
                   int* missing_strings = nullptr)
      : r_(blob), lookup_(lookup), missing_strings_(missing_strings) {}

  void flag(bool& b) { b = r_.bits(1); }
  template <class Enum>
  void code(Enum& e, const EnumCode& c) {
    const u64 v = r_.bits(c.bits);
    if (v > c.max) throw DecodeError(c.damage);
    e = static_cast<Enum>(v);
  }
  template <std::signed_integral Int>
  void se(Int& v, int k, const char* what) {
    v = static_cast<Int>(r_.se_in(k, Limits<Int>::min(), Limits<Int>::max(), what));
  }
  template <std::unsigned_integral Int>
  void eg(Int& v, int k, const char* what) {
    v = static_cast<Int>(r_.eg_max(k, Limits<Int>::max(), what));
  }
  // The difference is read within what any two values of the type can differ by, so that the
  // sum cannot overflow; then the value within the type.
  template <std::integral Int>
  void delta(Int& v, i64& previous, int k, const char* what) {
    static_assert(sizeof(Int) <= 4, "the difference must fit an int64");
    constexpr i64 lo = Limits<Int>::min(), hi = Limits<Int>::max();
    v = in_range<Int>(previous + 1 + r_.se_in(k, lo - hi - 1, hi - lo, what), what);
    previous = v;
  }
  template <std::integral Int>
  void below(Int& v, Int base, int k, const char* what) {
    static_assert(sizeof(Int) <= 4, "the difference must fit an int64");
    constexpr i64 lo = Limits<Int>::min(), hi = Limits<Int>::max();
    v = in_range<Int>(base - r_.se_in(k, lo - hi, hi - lo, what), what);
  }
  void f64(double& v, int typical_exponent) { v = r_.f64(typical_exponent); }
  void raw(double& v) { v = std::bit_cast<double>(r_.bits(64)); }
  void vec2(Vec2& v) { v = r_.vec2(exponent::kPosition); }
  void text(std::string& s) { s = r_.text(); }
  // A string the strings table does not have reads "?", and is counted.
  void string_id(std::string& s) {
    if (const std::string* text = (*lookup_)(r_.eg(order::kStringId))) {
      s = *text;
    } else {
      s = std::string(1, '?');  // not = "?": GCC 12 warns falsely (bug 105329)
      ++*missing_strings_;
    }
  }
  void usually(u64& v, u64 expected) { v = r_.bits(1) ? expected : r_.bits(64); }
  // Sized to the count; the caller then reads each item.
  template <class T>
  std::vector<T>& list(std::vector<T>& items, const CountCode& c) {
    items.resize(r_.count(c.order, c.min_item_bits, c.max));
    return items;
  }
  // Only the zero bits padding the last byte may be left.
  void expect_end() { r_.expect_end(); }

 private:
  template <class Int>
  using Limits = std::numeric_limits<Int>;

  template <class Int>
  static Int in_range(i64 v, const char* what) {
    if (v < Limits<Int>::min() || v > Limits<Int>::max())
      throw DecodeError(std::string(what) + " out of range");
    return static_cast<Int>(v);
  }

  BitReader r_;
  const StringLookup* lookup_;
  int* missing_strings_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// A description takes its value by non-const reference, so that one function serves both
// directions: encode_* hand it the value they must not change, which an Encoder only reads.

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
  Encoder s(w);
  frame_fields(s, const_cast<Frame&>(f), cols);
}

Frame decode_frame(std::int64_t number, const FrameColumns& cols, std::string_view blob) {
  Decoder s(blob);
  Frame f;
  f.number = number;
  frame_fields(s, f, cols);
  s.expect_end();
  return f;
}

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
  for (std::size_t i = 0; i < t.robots.size() && i < cols.slots.size(); ++i)
    cols.slots[i] = {true, t.robots[i].robot_id, static_cast<i64>(t.robots[i].role)};
  Encoder s(w, &intern);
  trace_fields(s, const_cast<TickTrace&>(t), cols, match_seed);
}

TickTrace decode_trace(std::int64_t frame, const TickColumns& cols, std::string_view blob,
                       std::uint64_t match_seed, const StringLookup& lookup, int& missing_strings) {
  Decoder s(blob, &lookup, &missing_strings);
  TickTrace t;
  t.frame_number = frame;
  t.world_ns = cols.world_ns;
  t.coach_ns = cols.coach_ns;
  t.total_ns = cols.total_ns;
  trace_fields(s, t, cols, match_seed);
  s.expect_end();
  return t;
}

}  // namespace vsss::replay::detail

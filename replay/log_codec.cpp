#include "replay/log_codec.h"

#include <bit>
#include <limits>

namespace vsss::replay::detail {

namespace {

using u64 = std::uint64_t;
using i64 = std::int64_t;

u64 bits_of(double v) {
  return std::bit_cast<u64>(v);
}

bool all_zero_bits(std::initializer_list<double> values) {
  for (double v : values)
    if (bits_of(v) != 0) return false;
  return true;
}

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
      w.vec2(c.start_m, exponent::kPosition);
      w.vec2(c.goal_m, exponent::kPosition);
      w.vec2(c.start_used_m, exponent::kPosition);
      w.vec2(c.goal_used_m, exponent::kPosition);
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
      for (const auto& p : c.path_m) w.vec2(p, exponent::kPosition);
    }
    w.vec2(r.target_m, exponent::kPosition);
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
      c.start_m = r.vec2(exponent::kPosition);
      c.goal_m = r.vec2(exponent::kPosition);
      c.start_used_m = r.vec2(exponent::kPosition);
      c.goal_used_m = r.vec2(exponent::kPosition);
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
      for (auto& p : c.path_m) p = r.vec2(exponent::kPosition);
    }
    rt.target_m = r.vec2(exponent::kPosition);
    rt.tree_ns = r.se(14);
    rt.control_ns = r.se(10);
  }
  r.expect_end();
  return t;
}

}  // namespace vsss::replay::detail

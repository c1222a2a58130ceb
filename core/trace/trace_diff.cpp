#include "core/trace/trace_diff.h"

#include <fmt/core.h>
#include <bit>
#include <cstring>

namespace vsss {

namespace {

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same(Vec2 a, Vec2 b) {
  return same(a.x, b.x) && same(a.y, b.y);
}

std::string show(Vec2 v) {
  return fmt::format("({:.17g}, {:.17g})", v.x, v.y);
}

std::optional<std::string> compare_call(const RrtCall& e, const RrtCall& a) {
  if (e.purpose != a.purpose) return "purpose " + e.purpose + " != " + a.purpose;
  if (!same(e.start_m, a.start_m)) return "start " + show(e.start_m) + " != " + show(a.start_m);
  if (!same(e.goal_m, a.goal_m)) return "goal " + show(e.goal_m) + " != " + show(a.goal_m);
  if (!same(e.start_used_m, a.start_used_m) || !same(e.goal_used_m, a.goal_used_m))
    return std::string("start or goal used differs");
  if (e.seed != a.seed) return fmt::format("seed {} != {}", e.seed, a.seed);
  if (e.max_iterations != a.max_iterations || e.iterations != a.iterations)
    return fmt::format("iterations {}/{} != {}/{}", e.iterations, e.max_iterations, a.iterations,
                       a.max_iterations);
  if (e.solved != a.solved) return fmt::format("solved {} != {}", e.solved, a.solved);
  if (e.tree_vertices != a.tree_vertices || e.tree_edges != a.tree_edges)
    return fmt::format("tree size {}/{} != {}/{}", e.tree_vertices, e.tree_edges, a.tree_vertices,
                       a.tree_edges);
  if (e.path_m.size() != a.path_m.size())
    return fmt::format("path length {} != {}", e.path_m.size(), a.path_m.size());
  for (std::size_t i = 0; i < e.path_m.size(); ++i)
    if (!same(e.path_m[i], a.path_m[i]))
      return fmt::format("path point {} {} != {}", i, show(e.path_m[i]), show(a.path_m[i]));
  return std::nullopt;
}

std::optional<std::string> compare_robot(const RobotTrace& e, const RobotTrace& a) {
  if (e.role != a.role) return fmt::format("role {} != {}", to_string(e.role), to_string(a.role));
  if (e.present != a.present) return fmt::format("present {} != {}", e.present, a.present);
  const std::size_t n = std::min(e.nodes.size(), a.nodes.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (e.nodes[i].node_id != a.nodes[i].node_id)
      return fmt::format("ticked node #{}: node {} != node {}", i, e.nodes[i].node_id,
                         a.nodes[i].node_id);
    if (e.nodes[i].status != a.nodes[i].status)
      return fmt::format("node {} status {} != {}", e.nodes[i].node_id,
                         bt::to_string(e.nodes[i].status), bt::to_string(a.nodes[i].status));
  }
  if (e.nodes.size() != a.nodes.size())
    return fmt::format("{} nodes ticked != {}", e.nodes.size(), a.nodes.size());
  if (e.root_status != a.root_status)
    return fmt::format("root status {} != {}", bt::to_string(e.root_status),
                       bt::to_string(a.root_status));
  if (e.halted != a.halted) return std::string("halted nodes differ");
  if (e.rrt_calls.size() != a.rrt_calls.size())
    return fmt::format("{} RRT calls != {}", e.rrt_calls.size(), a.rrt_calls.size());
  for (std::size_t i = 0; i < e.rrt_calls.size(); ++i)
    if (auto d = compare_call(e.rrt_calls[i], a.rrt_calls[i]))
      return fmt::format("RRT call {}: {}", i, *d);
  if (!same(e.target_m, a.target_m))
    return "target " + show(e.target_m) + " != " + show(a.target_m);
  if (!same(e.command.left_radps, a.command.left_radps) ||
      !same(e.command.right_radps, a.command.right_radps))
    return fmt::format("command ({:.17g}, {:.17g}) != ({:.17g}, {:.17g}) rad/s",
                       e.command.left_radps, e.command.right_radps, a.command.left_radps,
                       a.command.right_radps);
  return std::nullopt;
}

struct Hasher {
  std::uint64_t h;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  void vec(Vec2 v) {
    value(v.x);
    value(v.y);
  }
};

}  // namespace

std::optional<TraceDifference> first_difference(const TickTrace& e, const TickTrace& a) {
  if (e.frame_number != a.frame_number)
    return TraceDifference{-1, fmt::format("frame {} != {}", e.frame_number, a.frame_number)};
  if (e.switches.size() != a.switches.size())
    return TraceDifference{
        -1, fmt::format("{} role switches != {}", e.switches.size(), a.switches.size())};
  for (std::size_t i = 0; i < e.switches.size(); ++i) {
    const RoleSwitch &x = e.switches[i], &y = a.switches[i];
    if (x.robot_id != y.robot_id || x.from != y.from || x.to != y.to || x.reason != y.reason)
      return TraceDifference{x.robot_id,
                             fmt::format("role switch {} -> {} ({}) != robot {} {} -> {} ({})",
                                         to_string(x.from), to_string(x.to), x.reason, y.robot_id,
                                         to_string(y.from), to_string(y.to), y.reason)};
  }
  if (e.robots.size() != a.robots.size())
    return TraceDifference{-1, fmt::format("{} robots != {}", e.robots.size(), a.robots.size())};
  for (std::size_t i = 0; i < e.robots.size(); ++i) {
    if (e.robots[i].robot_id != a.robots[i].robot_id)
      return TraceDifference{
          -1, fmt::format("robot {} != robot {}", e.robots[i].robot_id, a.robots[i].robot_id)};
    if (auto d = compare_robot(e.robots[i], a.robots[i]))
      return TraceDifference{e.robots[i].robot_id, *d};
  }
  return std::nullopt;
}

std::uint64_t decision_hash(const TickTrace& t, std::uint64_t seed) {
  Hasher h{seed};
  h.value(t.frame_number);
  for (const RoleSwitch& s : t.switches) {
    h.value(s.robot_id);
    h.value(s.from);
    h.value(s.to);
    h.bytes(s.reason.data(), s.reason.size());
  }
  for (const RobotTrace& r : t.robots) {
    h.value(r.robot_id);
    h.value(r.role);
    h.value(r.present);
    h.value(r.root_status);
    for (const NodeTick& n : r.nodes) {
      h.value(n.node_id);
      h.value(n.status);
    }
    for (std::uint16_t id : r.halted) h.value(id);
    for (const RrtCall& c : r.rrt_calls) {
      h.bytes(c.purpose.data(), c.purpose.size());
      h.vec(c.start_m);
      h.vec(c.goal_m);
      h.vec(c.start_used_m);
      h.vec(c.goal_used_m);
      h.value(c.seed);
      h.value(c.iterations);
      h.value(c.solved);
      h.value(c.tree_vertices);
      h.value(c.tree_edges);
      for (Vec2 p : c.path_m) h.vec(p);
    }
    h.vec(r.target_m);
    h.value(r.command.left_radps);
    h.value(r.command.right_radps);
  }
  return h.h;
}

}  // namespace vsss

#include "export/match_messages.h"

#include <cmath>

#include "core/bt/executing_leaf.h"
#include "export/json_text.h"

namespace vsss::mcap {

namespace {

// Durations in milliseconds, to 0.1 us: a plot shows no finer, and the digits past it are noise
// that no compression removes.
double ms(std::int64_t ns) {
  return std::round(static_cast<double>(ns) / 100.0) / 1e4;
}
// Positions to 0.1 mm and wheel speeds to 1e-4 rad/s: the panels show no more.
double rounded(double v, double step) {
  return std::round(v / step) * step;
}

}  // namespace

std::string referee_message(std::int64_t frame, const RefereeCommand& r) {
  JsonText j;
  j.begin_object()
      .field("frame", frame)
      .field("foul", to_string(r.foul))
      .field("foul_code", static_cast<int>(r.foul))
      .field("team", to_string(r.team))
      .field("quadrant", static_cast<int>(r.quadrant))
      .field("half", to_string(r.half))
      .end_object();
  return j.take();
}

std::string team_roles_message(const TickTrace& trace) {
  JsonText j;
  j.begin_object().field("frame", trace.frame_number).key("robots").begin_array();
  for (const RobotTrace& r : trace.robots)
    j.begin_object()
        .field("robot", r.robot_id)
        .field("role", to_string(r.role))
        .field("role_code", static_cast<int>(r.role))
        .end_object();
  j.end_array().key("switches").begin_array();
  for (const RoleSwitch& s : trace.switches)
    j.begin_object()
        .field("robot", s.robot_id)
        .field("from", to_string(s.from))
        .field("to", to_string(s.to))
        .field("reason", s.reason)
        .end_object();
  j.end_array().end_object();
  return j.take();
}

std::string robot_behaviour_message(std::int64_t frame, const RobotTrace& r,
                                    const bt::TreeDefinition* tree) {
  std::string_view leaf;
  if (tree)
    if (const auto id = bt::executing_leaf(*tree, r.nodes)) leaf = tree->nodes[*id].name;
  JsonText j;
  j.begin_object()
      .field("frame", frame)
      .field("robot", r.robot_id)
      .field("role", to_string(r.role))
      .field("present", r.present)
      .field("root_status", bt::to_string(r.root_status))
      .field("executing_leaf", leaf)
      .key("nodes")
      .begin_array();
  for (const NodeTick& n : r.nodes) {
    const bool known = tree && n.node_id < tree->nodes.size();
    j.begin_object()
        .field("id", static_cast<int>(n.node_id))
        .field("name", known ? std::string_view(tree->nodes[n.node_id].name) : std::string_view())
        .field("status", bt::to_string(n.status))
        .end_object();
  }
  j.end_array().key("halted").begin_array();
  for (std::uint16_t h : r.halted) j.value(static_cast<int>(h));
  j.end_array()
      .key("target_m")
      .begin_object()
      .field("x", rounded(r.target_m.x, 1e-4))
      .field("y", rounded(r.target_m.y, 1e-4))
      .end_object()
      .field("left_radps", rounded(r.command.left_radps, 1e-4))
      .field("right_radps", rounded(r.command.right_radps, 1e-4))
      .field("rrt_calls", static_cast<std::uint64_t>(r.rrt_calls.size()))
      .end_object();
  return j.take();
}

std::string tick_timing_message(const TickTrace& t, std::int64_t budget_ns) {
  JsonText j;
  j.begin_object()
      .field("frame", t.frame_number)
      .field("world_ms", ms(t.world_ns))
      .field("coach_ms", ms(t.coach_ns))
      .field("total_ms", ms(t.total_ns))
      .field("budget_ms", ms(budget_ns))
      .field("over_budget", t.total_ns > budget_ns)
      .key("robots")
      .begin_array();
  for (const RobotTrace& r : t.robots) {
    std::int64_t rrt_ns = 0;
    for (const RrtCall& c : r.rrt_calls) rrt_ns += c.duration_ns;
    j.begin_object()
        .field("robot", r.robot_id)
        .field("tree_ms", ms(r.tree_ns))
        .field("control_ms", ms(r.control_ns))
        .field("rrt_ms", ms(rrt_ns))
        .field("rrt_calls", static_cast<std::uint64_t>(r.rrt_calls.size()))
        .end_object();
  }
  j.end_array().end_object();
  return j.take();
}

}  // namespace vsss::mcap

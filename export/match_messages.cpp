#include "export/match_messages.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/bt/executing_leaf.h"

namespace vsss::mcap {

using nlohmann::json;

namespace {

std::string text(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}
// Durations in milliseconds to the nanosecond they were measured in: integer ns / 1e6.
double ms(std::int64_t ns) {
  return static_cast<double>(ns) / 1e6;
}
// Positions to 0.1 mm and wheel speeds to 1e-4 rad/s: the panels show no more.
double rounded(double v, double step) {
  return std::round(v / step) * step;
}

}  // namespace

std::string referee_message(std::int64_t frame, const RefereeCommand& r) {
  return text({{"frame", frame},
               {"foul", to_string(r.foul)},
               {"foul_code", static_cast<int>(r.foul)},
               {"team", to_string(r.team)},
               {"quadrant", static_cast<int>(r.quadrant)},
               {"half", to_string(r.half)}});
}

std::string team_roles_message(const TickTrace& trace) {
  json robots = json::array();
  for (const RobotTrace& r : trace.robots)
    robots.push_back({{"robot", r.robot_id},
                      {"role", to_string(r.role)},
                      {"role_code", static_cast<int>(r.role)}});
  json switches = json::array();
  for (const RoleSwitch& s : trace.switches)
    switches.push_back({{"robot", s.robot_id},
                        {"from", to_string(s.from)},
                        {"to", to_string(s.to)},
                        {"reason", s.reason}});
  return text({{"frame", trace.frame_number}, {"robots", robots}, {"switches", switches}});
}

std::string robot_behaviour_message(std::int64_t frame, const RobotTrace& r,
                                    const bt::TreeDefinition* tree) {
  json nodes = json::array();
  for (const NodeTick& n : r.nodes) {
    const bool known = tree && n.node_id < tree->nodes.size();
    nodes.push_back({{"id", n.node_id},
                     {"name", known ? tree->nodes[n.node_id].name : std::string()},
                     {"status", bt::to_string(n.status)},
                     {"duration_ns", n.duration_ns}});
  }
  std::string leaf;
  if (tree)
    if (const auto id = bt::executing_leaf(*tree, r.nodes)) leaf = tree->nodes[*id].name;
  return text(
      {{"frame", frame},
       {"robot", r.robot_id},
       {"role", to_string(r.role)},
       {"present", r.present},
       {"root_status", bt::to_string(r.root_status)},
       {"executing_leaf", leaf},
       {"nodes", nodes},
       {"halted", r.halted},
       {"target_m", {{"x", rounded(r.target_m.x, 1e-4)}, {"y", rounded(r.target_m.y, 1e-4)}}},
       {"left_radps", rounded(r.command.left_radps, 1e-4)},
       {"right_radps", rounded(r.command.right_radps, 1e-4)},
       {"rrt_calls", r.rrt_calls.size()}});
}

std::string tick_timing_message(const TickTrace& t, std::int64_t budget_ns) {
  json robots = json::array();
  for (const RobotTrace& r : t.robots) {
    std::int64_t rrt_ns = 0;
    for (const RrtCall& c : r.rrt_calls) rrt_ns += c.duration_ns;
    robots.push_back({{"robot", r.robot_id},
                      {"tree_ms", ms(r.tree_ns)},
                      {"control_ms", ms(r.control_ns)},
                      {"rrt_ms", ms(rrt_ns)},
                      {"rrt_calls", r.rrt_calls.size()}});
  }
  return text({{"frame", t.frame_number},
               {"world_ms", ms(t.world_ns)},
               {"coach_ms", ms(t.coach_ns)},
               {"total_ms", ms(t.total_ns)},
               {"budget_ms", ms(budget_ns)},
               {"over_budget", t.total_ns > budget_ns},
               {"robots", robots}});
}

}  // namespace vsss::mcap

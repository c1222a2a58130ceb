// Comparing ticks by their decisions (durations aside): what replay's verify and diff, and the
// determinism tests, rely on.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/trace/tick_trace.h"

namespace vsss {

struct TraceDifference {
  int robot_id = -1;  // -1 when the difference is team-wide (switches, robot count)
  std::string what;   // e.g. "node 11 status RUNNING != SUCCESS", "command left 3.2 != 3.1"
};

// The first decision that differs between `expected` and `actual`, or nothing when they decided
// the same: roles, switches (robot, roles, reason), ticked nodes and statuses, halted nodes, RRT
// calls (inputs, seed, iterations, result, path, tree size), control target and wheel commands.
// Doubles compare bit for bit.
std::optional<TraceDifference> first_difference(const TickTrace& expected, const TickTrace& actual);

// A hash of the same decisions (FNV-1a over their bits), for comparing whole matches cheaply.
std::uint64_t decision_hash(const TickTrace& trace, std::uint64_t seed = 1469598103934665603ull);

}  // namespace vsss

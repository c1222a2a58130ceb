// One node ticked, as the tick recorder writes it: which node, its status and how long it took.
// The behaviour-tree engine owns this record; the team's trace (core/trace) holds a list of them
// per robot and tick.
#pragma once
#include <cstdint>

#include "core/bt/status.h"

namespace vsss {

// In the order the nodes were entered (pre-order).
struct NodeTick {
  std::uint16_t node_id = 0;
  bt::Status status = bt::Status::Failure;
  std::uint32_t duration_ns = 0;

  bool operator==(const NodeTick&) const = default;
};

}  // namespace vsss

// Which leaf a robot was executing in one recorded tick: what `vsss replay step` shows and what
// the analysis's leaf-over-time table counts (docs/analysis.md), defined once.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/bt/node_tick.h"
#include "core/bt/tree_definition.h"

namespace vsss::bt {

// The last leaf (action or condition of `tree`) ticked that returned RUNNING; when none did, the
// last leaf ticked that returned SUCCESS; nullopt when neither (the tree failed, or nothing was
// ticked). Node ids outside the tree are ignored.
std::optional<std::uint16_t> executing_leaf(const TreeDefinition& tree,
                                            const std::vector<NodeTick>& ticked);

}  // namespace vsss::bt

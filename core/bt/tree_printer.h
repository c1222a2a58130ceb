// A tree as people read it: indented text with node ids, and Graphviz DOT, both optionally with
// the statuses of one recorded tick (nodes not ticked shown as such).
#pragma once
#include <string>
#include <vector>

#include "core/bt/node_tick.h"
#include "core/bt/tree_definition.h"

namespace vsss::bt {

std::string to_text(const TreeDefinition& tree, const std::vector<NodeTick>* tick = nullptr);
std::string to_dot(const TreeDefinition& tree, const std::vector<NodeTick>* tick = nullptr);

// DOT colour of a node's status and of a node not ticked (shared with the report figures).
const char* status_fill_colour(Status s);
inline constexpr const char* kNotTickedFill = "#eeeeee";

}  // namespace vsss::bt

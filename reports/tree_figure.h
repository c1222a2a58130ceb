// Behaviour trees as figures, laid out by Graphviz: one robot's tree at one frame, each node
// coloured by its status (bt::to_dot's colours; grey when not ticked), and, in tree_stats_dot,
// a role's tree over a whole match, each node striped by how often it succeeded, failed and ran.
#pragma once
#include <string>
#include <vector>

#include "analysis/tree_analysis.h"
#include "core/bt/tree_definition.h"
#include "core/trace/tick_trace.h"

namespace vsss::reports {

// The DOT of `robot`'s tree at one tick, titled `title`.
std::string tree_at_frame_dot(const bt::TreeDefinition& tree, const RobotTrace& robot,
                              const std::string& title);

// The DOT of a role's tree with each node's share of SUCCESS, FAILURE and RUNNING over the
// match as stripes, and its tick count and worst time; `stats` are analysis' node stats of that
// team and role (nodes without stats are drawn as never ticked).
std::string tree_stats_dot(const bt::TreeDefinition& tree,
                           const std::vector<analysis::NodeStats>& stats, const std::string& title);

}  // namespace vsss::reports

// A role's behaviour tree over a whole match (tree_drawing.h): each node's box striped by the
// shares of its ticks that returned SUCCESS, FAILURE and RUNNING, with its tick count, the shares
// and its worst time; nodes never ticked dashed (analysis node stats).
#pragma once
#include <string>
#include <vector>

#include "analysis/tree_analysis.h"
#include "core/bt/tree_definition.h"
#include "reports/tree_drawing.h"

namespace vsss::reports {

// `stats` are analysis' node stats of one team and role (nodes without stats are drawn as
// never ticked).
TreeFigure tree_stats_figure(const bt::TreeDefinition& tree,
                             const std::vector<analysis::NodeStats>& stats,
                             const std::string& title, GraphvizRenderer& graphviz);

}  // namespace vsss::reports

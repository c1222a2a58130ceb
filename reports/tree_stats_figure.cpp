#include "reports/tree_stats_figure.h"

#include <fmt/core.h>

#include <utility>

namespace vsss::reports {

TreeFigure tree_stats_figure(const bt::TreeDefinition& tree,
                             const std::vector<analysis::NodeStats>& stats,
                             const std::string& title, GraphvizRenderer& graphviz) {
  TreeFigureSettings s;
  s.title = title;
  const FigurePalette& c = s.colours;
  std::vector<const analysis::NodeStats*> by_id(tree.size(), nullptr);
  for (const analysis::NodeStats& n : stats)
    if (n.node_id < by_id.size()) by_id[n.node_id] = &n;
  std::vector<TreeNodeLook> looks(tree.size());
  bool never = false;
  for (const bt::NodeDefinition& n : tree.nodes) {
    TreeNodeLook& l = looks[n.id];
    l.lines.push_back(n.name == n.type ? fmt::format("[{}] {}", n.id, n.name)
                                       : fmt::format("[{}] {} ({})", n.id, n.name, n.type));
    const analysis::NodeStats* st = by_id[n.id];
    if (!st || st->ticks <= 0) {
      l.fill = {{c.not_ticked, 1.0}};
      l.dashed = never = true;
      continue;
    }
    const double t = static_cast<double>(st->ticks);
    l.lines.push_back(fmt::format("ticked {}: S {:.0f}% F {:.0f}% R {:.0f}%", st->ticks,
                                  100.0 * st->successes / t, 100.0 * st->failures / t,
                                  100.0 * st->running / t));
    l.lines.push_back(fmt::format("worst {:.0f} us", st->worst_us));
    for (const auto& [count, status] : {std::pair{st->successes, bt::Status::Success},
                                        std::pair{st->failures, bt::Status::Failure},
                                        std::pair{st->running, bt::Status::Running}})
      if (count > 0) l.fill.emplace_back(c.status(status), count / t);
  }
  std::vector<LegendEntry> legend;
  for (bt::Status st : {bt::Status::Success, bt::Status::Failure, bt::Status::Running})
    legend.push_back(node_legend_entry(fmt::format("share of ticks {}", bt::to_string(st)),
                                       {{}, {{c.status(st), 1.0}}, {}, false, false}, s));
  if (never)
    legend.push_back(
        node_legend_entry("never ticked", {{}, {{c.not_ticked, 1.0}}, {}, true, false}, s));
  return draw_tree(tree, looks, legend, s, graphviz);
}

}  // namespace vsss::reports

#include "reports/tree_at_frame_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

namespace vsss::reports {

TreeFigure tree_at_frame_figure(const replay::RobotInspection& robot, const TreeFigureSettings& s,
                                GraphvizRenderer& graphviz) {
  if (!robot.tree)
    throw std::runtime_error(
        fmt::format("the tree of robot {} cannot be rebuilt from the log", robot.trace.robot_id));
  const bt::TreeDefinition& tree = *robot.tree;
  const FigurePalette& c = s.colours;
  std::vector<TreeNodeLook> looks(tree.size());
  for (const bt::NodeDefinition& n : tree.nodes) {
    TreeNodeLook& l = looks[n.id];
    l.lines.push_back(n.name);
    if (n.type != n.name) l.lines.push_back(n.type);
    l.fill = {{c.not_ticked, 1.0}};
    l.dashed = true;
  }
  for (const replay::NodeInspection& n : robot.nodes) {
    if (n.tick.node_id >= looks.size()) continue;
    TreeNodeLook& l = looks[n.tick.node_id];
    l.fill = {{c.status(n.tick.status), 1.0}};
    l.symbol = n.tick.status;
    l.dashed = false;
  }
  if (robot.executing_leaf_id && *robot.executing_leaf_id < looks.size())
    looks[*robot.executing_leaf_id].emphasised = true;

  // The legend: what this tree shows.
  std::vector<LegendEntry> legend;
  for (bt::Status st : {bt::Status::Success, bt::Status::Failure, bt::Status::Running})
    if (std::any_of(looks.begin(), looks.end(),
                    [st](const TreeNodeLook& l) { return l.symbol == st; }))
      legend.push_back(node_legend_entry(std::string(bt::to_string(st)),
                                         {{}, {{c.status(st), 1.0}}, st, false, false}, s));
  if (std::any_of(looks.begin(), looks.end(), [](const TreeNodeLook& l) { return l.dashed; }))
    legend.push_back(
        node_legend_entry("not ticked", {{}, {{c.not_ticked, 1.0}}, {}, true, false}, s));
  if (robot.executing_leaf_id)
    legend.push_back(
        node_legend_entry("executing leaf", {{}, {{c.not_ticked, 1.0}}, {}, false, true}, s));
  return draw_tree(tree, looks, legend, s, graphviz);
}

}  // namespace vsss::reports

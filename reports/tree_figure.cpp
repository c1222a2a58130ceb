#include "reports/tree_figure.h"

#include <fmt/core.h>

#include <cmath>
#include <utility>

#include "core/bt/tree_printer.h"

namespace vsss::reports {

namespace {

// A DOT string's contents; a newline becomes DOT's centred line break.
std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// Graph attributes go right after the opening line of bt::to_dot's digraph.
std::string with_graph_attributes(const std::string& dot, const std::string& attributes) {
  const auto open = dot.find('\n');
  if (open == std::string::npos) return dot;
  return dot.substr(0, open + 1) + attributes + dot.substr(open + 1);
}

// Left to right: the trees are wide and shallow, and a page is taller than it is wide.
std::string title_attributes(const std::string& title) {
  return fmt::format(
      "  graph [label=\"{}\", labelloc=t, fontname=\"Helvetica\", fontsize=14, nodesep=0.12, "
      "ranksep=0.5, rankdir=LR];\n",
      dot_escape(title));
}

}  // namespace

std::string tree_at_frame_dot(const bt::TreeDefinition& tree, const RobotTrace& robot,
                              const std::string& title) {
  // A legend drawn as extra nodes would be laid out anywhere by dot: the key goes in the title.
  return with_graph_attributes(
      bt::to_dot(tree, &robot.nodes),
      title_attributes(title + "\ngreen SUCCESS, red FAILURE, yellow RUNNING, grey not ticked"));
}

std::string tree_stats_dot(const bt::TreeDefinition& tree,
                           const std::vector<analysis::NodeStats>& stats,
                           const std::string& title) {
  std::vector<const analysis::NodeStats*> by_id(tree.size(), nullptr);
  for (const analysis::NodeStats& n : stats)
    if (n.node_id < by_id.size()) by_id[n.node_id] = &n;
  // Graphviz stripes only rectangular nodes, so every node is a box here; the node's type in
  // its label says what kind it is.
  std::string out = fmt::format("digraph \"{}\" {{\n", dot_escape(tree.main_tree));
  out += title_attributes(
      title +
      "\nstripes: share of ticks that returned SUCCESS (green), FAILURE (red), RUNNING "
      "(yellow); grey: never ticked");
  out += "  node [fontname=\"Helvetica\", fontsize=10, shape=box];\n";
  for (const bt::NodeDefinition& n : tree.nodes) {
    std::string label = fmt::format("[{}] {}", n.id, n.name);
    if (n.name != n.type) label += fmt::format(" ({})", n.type);
    const analysis::NodeStats* s = by_id[n.id];
    std::string style = fmt::format("style=filled, fillcolor=\"{}\"", bt::kNotTickedFill);
    if (s && s->ticks > 0) {
      const double t = static_cast<double>(s->ticks);
      label += fmt::format("\nticked {}: S {:.0f}% F {:.0f}% R {:.0f}%\nworst {:.0f} us", s->ticks,
                           100.0 * s->successes / t, 100.0 * s->failures / t,
                           100.0 * s->running / t, s->worst_us);
      std::string colours;
      for (const auto& [count, status] : {std::pair{s->successes, bt::Status::Success},
                                          std::pair{s->failures, bt::Status::Failure},
                                          std::pair{s->running, bt::Status::Running}}) {
        if (count <= 0) continue;
        // Fractions are rounded down so that they never add up to more than 1.
        colours +=
            fmt::format("{}{};{:.3f}", colours.empty() ? "" : ":", bt::status_fill_colour(status),
                        std::floor(1000.0 * count / t) / 1000.0);
      }
      style = fmt::format("style=striped, fillcolor=\"{}\"", colours);
    }
    out += fmt::format("  n{} [label=\"{}\", {}];\n", n.id, dot_escape(label), style);
  }
  for (const bt::NodeDefinition& n : tree.nodes)
    for (std::uint16_t c : n.children) out += fmt::format("  n{} -> n{};\n", n.id, c);
  out += "}\n";
  return out;
}

}  // namespace vsss::reports

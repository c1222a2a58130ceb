#include "core/bt/tree_printer.h"

#include <fmt/core.h>

#include <optional>

namespace vsss::bt {

namespace {

std::vector<std::optional<NodeTick>> by_id(const TreeDefinition& tree,
                                           const std::vector<NodeTick>* tick) {
  std::vector<std::optional<NodeTick>> out(tree.size());
  if (!tick) return out;
  for (const NodeTick& t : *tick)
    if (t.node_id < out.size()) out[t.node_id] = t;
  return out;
}

std::string label_of(const NodeDefinition& n) {
  std::string label = n.name;
  if (n.name != n.type) label += " (" + n.type + ")";
  return label;
}

std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

const char* status_fill_colour(Status s) {
  switch (s) {
    case Status::Success: return "#8fd18f";
    case Status::Failure: return "#f08c8c";
    case Status::Running: return "#f5d76e";
  }
  return "#ffffff";
}

std::string to_text(const TreeDefinition& tree, const std::vector<NodeTick>* tick) {
  const auto status = by_id(tree, tick);
  std::vector<int> depth(tree.size(), 0);
  std::string out;
  for (const NodeDefinition& n : tree.nodes) {
    if (n.parent >= 0) depth[n.id] = depth[n.parent] + 1;
    out += std::string(2 * depth[n.id], ' ');
    out += fmt::format("[{}] {}", n.id, label_of(n));
    for (const auto& [k, v] : n.params.values()) out += " " + k + "=" + param_to_string(v);
    if (tick) {
      if (status[n.id]) {
        out += "  -> " + std::string(to_string(status[n.id]->status)) + " " +
               std::to_string(status[n.id]->duration_ns) + " ns";
      } else {
        out += "  -> not ticked";
      }
    }
    out += "\n";
  }
  return out;
}

std::string to_dot(const TreeDefinition& tree, const std::vector<NodeTick>* tick) {
  const auto status = by_id(tree, tick);
  std::string out = "digraph \"" + dot_escape(tree.main_tree) + "\" {\n";
  out += "  node [fontname=\"Helvetica\", fontsize=11, style=filled];\n";
  for (const NodeDefinition& n : tree.nodes) {
    const char* shape = n.kind == NodeKind::Composite   ? "box"
                        : n.kind == NodeKind::Decorator ? "diamond"
                        : n.kind == NodeKind::SubTree   ? "folder"
                        : n.kind == NodeKind::Condition ? "ellipse"
                                                        : "box";
    const char* fill = !tick          ? "#ffffff"
                       : status[n.id] ? status_fill_colour(status[n.id]->status)
                                      : kNotTickedFill;
    // Escaped before the line break is added: DOT's "\n" must reach Graphviz as it is.
    std::string label = dot_escape(fmt::format("[{}] {}", n.id, label_of(n)));
    if (tick && status[n.id]) label += "\\n" + std::string(to_string(status[n.id]->status));
    out += "  n" + std::to_string(n.id) + " [label=\"" + label + "\", shape=" + shape +
           (n.kind == NodeKind::Action ? ", style=\"filled,rounded\"" : "") + ", fillcolor=\"" +
           fill + "\"];\n";
  }
  for (const NodeDefinition& n : tree.nodes)
    for (std::uint16_t c : n.children)
      out += "  n" + std::to_string(n.id) + " -> n" + std::to_string(c) + ";\n";
  out += "}\n";
  return out;
}

}  // namespace vsss::bt

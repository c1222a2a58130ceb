#include "reports/tree_at_frame_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>

#include "reports/legend.h"

namespace vsss::reports {

namespace {

// A node as drawn: its text lines, and its status when ticked.
struct NodeBox {
  std::vector<std::string> lines;
  std::optional<bt::Status> status;
  bool executing = false;
  double width = 0.0, height = 0.0;  // before scaling
};

void draw_status_symbol(Canvas& c, bt::Status s, PixelPoint centre, double r, Rgb ink, double w) {
  switch (s) {
    case bt::Status::Success:
      c.polyline({{centre.x - r, centre.y},
                  {centre.x - 0.3 * r, centre.y + 0.7 * r},
                  {centre.x + r, centre.y - 0.8 * r}},
                 false, ink, w);
      return;
    case bt::Status::Failure:
      c.line({centre.x - 0.8 * r, centre.y - 0.8 * r}, {centre.x + 0.8 * r, centre.y + 0.8 * r},
             ink, w);
      c.line({centre.x - 0.8 * r, centre.y + 0.8 * r}, {centre.x + 0.8 * r, centre.y - 0.8 * r},
             ink, w);
      return;
    case bt::Status::Running:
      c.fill_polygon({{centre.x - 0.7 * r, centre.y - r},
                      {centre.x + r, centre.y},
                      {centre.x - 0.7 * r, centre.y + r}},
                     ink);
      return;
  }
}

}  // namespace

TreeLayout parse_tree_layout(const std::string& name) {
  if (name == "vertical") return TreeLayout::Vertical;
  if (name == "horizontal") return TreeLayout::Horizontal;
  throw std::invalid_argument("--layout: '" + name + "' is neither vertical nor horizontal");
}

std::string tree_node_group_id(std::uint16_t node_id) {
  return fmt::format("node-{}", node_id);
}

TreeFigure tree_at_frame_figure(const replay::RobotInspection& robot, const TreeFigureSettings& s,
                                GraphvizRenderer& graphviz) {
  if (!robot.tree)
    throw std::runtime_error(
        fmt::format("the tree of robot {} cannot be rebuilt from the log", robot.trace.robot_id));
  const bt::TreeDefinition& tree = *robot.tree;
  const FigurePalette& c = s.colours;
  const double cap = s.text_px;
  Canvas measure(10.0, 10.0, {255, 255, 255}, s.canvas);

  std::vector<NodeBox> boxes(tree.size());
  for (const replay::NodeInspection& n : robot.nodes)
    if (n.tick.node_id < boxes.size()) boxes[n.tick.node_id].status = n.tick.status;
  if (robot.executing_leaf_id && *robot.executing_leaf_id < boxes.size())
    boxes[*robot.executing_leaf_id].executing = true;
  // Room on the left of every box for the status symbol, so the names line up.
  const double symbol_w = 1.8 * cap, pad = 0.7 * cap, line_h = 1.7 * cap;
  for (const bt::NodeDefinition& n : tree.nodes) {
    NodeBox& b = boxes[n.id];
    b.lines.push_back(n.name);
    if (n.type != n.name) b.lines.push_back(n.type);
    double w = 0.0;
    for (std::size_t i = 0; i < b.lines.size(); ++i)
      w = std::max(w, measure.text_size(b.lines[i], cap, i == 0).width_px);
    b.width = w + symbol_w + 2.0 * pad;
    b.height = static_cast<double>(b.lines.size()) * line_h + 1.2 * cap;
  }

  // Graphviz places boxes of exactly these sizes (in points: the canvas's units, whatever they
  // are, are handed over as points and read back as such).
  std::string dot = fmt::format(
      "digraph tree {{\n  graph [rankdir={}, nodesep={:.3f}, ranksep={:.3f}, ordering=out];\n"
      "  node [shape=box, fixedsize=true, label=\"\"];\n",
      s.layout == TreeLayout::Vertical ? "TB" : "LR", 0.6 * cap / 72.0, 2.2 * cap / 72.0);
  for (const bt::NodeDefinition& n : tree.nodes)
    dot += fmt::format("  n{} [width={:.4f}, height={:.4f}];\n", n.id, boxes[n.id].width / 72.0,
                       boxes[n.id].height / 72.0);
  for (const bt::NodeDefinition& n : tree.nodes)
    for (std::uint16_t ch : n.children) dot += fmt::format("  n{} -> n{};\n", n.id, ch);
  dot += "}\n";
  const GraphvizRenderer::Layout layout = graphviz.layout(dot);
  std::vector<PixelPoint> centre(tree.size());
  for (const GraphvizRenderer::NodePlace& p : layout.nodes) {
    const auto id = static_cast<std::size_t>(std::stoul(p.name.substr(1)));
    if (id < centre.size()) centre[id] = {p.x_pt, p.y_pt};
  }

  // The legend: what this tree shows.
  std::vector<LegendEntry> legend;
  const double w0 = s.stroke_px;
  for (bt::Status st : {bt::Status::Success, bt::Status::Failure, bt::Status::Running}) {
    if (std::none_of(boxes.begin(), boxes.end(), [st](const NodeBox& b) { return b.status == st; }))
      continue;
    legend.push_back(
        {std::string(bt::to_string(st)), [c, st, w0](Canvas& cv, PixelPoint p, double u) {
           cv.fill_rectangle({p.x - 8 * u, p.y - 6 * u}, {p.x + 8 * u, p.y + 6 * u}, c.status(st));
           cv.rectangle({p.x - 8 * u, p.y - 6 * u}, {p.x + 8 * u, p.y + 6 * u}, c.outline, w0);
           draw_status_symbol(cv, st, p, 4 * u, c.status_symbol, 1.2 * w0);
         }});
  }
  if (std::any_of(boxes.begin(), boxes.end(), [](const NodeBox& b) { return !b.status; }))
    legend.push_back({"not ticked", [c, w0](Canvas& cv, PixelPoint p, double u) {
                        cv.rectangle({p.x - 8 * u, p.y - 6 * u}, {p.x + 8 * u, p.y + 6 * u}, c.edge,
                                     w0, 2.5 * u);
                      }});
  if (robot.executing_leaf_id)
    legend.push_back({"executing leaf", [c, w0](Canvas& cv, PixelPoint p, double u) {
                        cv.rectangle({p.x - 8 * u, p.y - 6 * u}, {p.x + 8 * u, p.y + 6 * u},
                                     c.outline, 3.0 * w0);
                      }});

  const double margin = cap;
  double k = 1.0;
  // A title wider than the tree widens a canvas of natural size.
  double title_w = 0.0;
  for (std::size_t start = 0; !s.title.empty() && start <= s.title.size();) {
    const auto end = std::min(s.title.find('\n', start), s.title.size());
    title_w = std::max(
        title_w,
        measure.text_size(s.title.substr(start, end - start), 1.2 * cap, start == 0).width_px);
    start = end + 1;
  }
  const double width =
      s.width_px > 0.0 ? s.width_px : std::max(layout.width_pt, title_w) + 2.0 * margin;
  if (s.width_px > 0.0) k = std::min(1.0, (width - 2.0 * margin) / std::max(layout.width_pt, 1.0));
  const double title_h =
      s.title.empty()
          ? 0.0
          : 2.6 * cap * static_cast<double>(1 + std::count(s.title.begin(), s.title.end(), '\n'));
  const double legend_h =
      s.legend ? legend_height(measure, legend, width - 2.0 * margin, cap) + 0.6 * cap : 0.0;
  const double natural_h = title_h + layout.height_pt * k + 2.0 * margin + legend_h;
  const double height = s.height_px > 0.0 ? s.height_px : natural_h;
  if (s.height_px > 0.0)
    k = std::min(k, (height - title_h - legend_h - 2.0 * margin) / std::max(layout.height_pt, 1.0));
  k = std::max(k, 1e-3);
  TreeFigure out{Canvas(width, height, {255, 255, 255}, s.canvas), k};
  Canvas& cv = out.canvas;
  double y_title = margin;
  std::size_t start = 0;
  while (!s.title.empty() && start <= s.title.size()) {
    const auto end = std::min(s.title.find('\n', start), s.title.size());
    cv.text({width / 2.0, y_title}, s.title.substr(start, end - start), 1.2 * cap, c.node_text,
            HAlign::Centre, VAlign::Top, start == 0);
    y_title += 2.2 * cap;
    start = end + 1;
  }
  // The tree centred in the width, under the title.
  const PixelPoint origin{(width - layout.width_pt * k) / 2.0, title_h + margin};
  const auto at = [&](std::size_t id) {
    return PixelPoint{origin.x + centre[id].x * k, origin.y + centre[id].y * k};
  };
  // Edges from the parent's side facing its children to the child's facing its parent.
  for (const bt::NodeDefinition& n : tree.nodes)
    for (std::uint16_t ch : n.children) {
      const PixelPoint a = at(n.id), b = at(ch);
      const NodeBox &pa = boxes[n.id], &pb = boxes[ch];
      if (s.layout == TreeLayout::Vertical)
        cv.line({a.x, a.y + pa.height * k / 2.0}, {b.x, b.y - pb.height * k / 2.0}, c.edge,
                0.8 * s.stroke_px * k);
      else
        cv.line({a.x + pa.width * k / 2.0, a.y}, {b.x - pb.width * k / 2.0, b.y}, c.edge,
                0.8 * s.stroke_px * k);
    }
  for (const bt::NodeDefinition& n : tree.nodes) {
    const NodeBox& b = boxes[n.id];
    const PixelPoint p = at(n.id);
    const double hw = b.width * k / 2.0, hh = b.height * k / 2.0;
    cv.begin_group(tree_node_group_id(n.id));
    cv.fill_polygon(
        {{p.x - hw, p.y - hh}, {p.x + hw, p.y - hh}, {p.x + hw, p.y + hh}, {p.x - hw, p.y + hh}},
        b.status ? c.status(*b.status) : c.not_ticked);
    if (!b.status)
      cv.rectangle({p.x - hw, p.y - hh}, {p.x + hw, p.y + hh}, c.edge, s.stroke_px * k,
                   2.5 * s.stroke_px * k);
    else
      cv.rectangle({p.x - hw, p.y - hh}, {p.x + hw, p.y + hh}, c.outline,
                   (b.executing ? 3.0 : 1.0) * s.stroke_px * k);
    const double left = p.x - hw + pad * k;
    if (b.status)
      draw_status_symbol(cv, *b.status, {left + symbol_w * k * 0.4, p.y}, 0.5 * cap * k,
                         c.status_symbol, 1.2 * s.stroke_px * k);
    const double text_top = p.y - static_cast<double>(b.lines.size()) * line_h * k / 2.0;
    for (std::size_t i = 0; i < b.lines.size(); ++i)
      cv.text({left + symbol_w * k, text_top + (static_cast<double>(i) + 0.5) * line_h * k},
              b.lines[i], cap * k, c.node_text, HAlign::Left, VAlign::Middle, i == 0);
    cv.end_group();
  }
  if (s.legend)
    draw_legend_rows(cv, legend, {margin, height - legend_h}, width - 2.0 * margin, cap,
                     c.node_text);
  return out;
}

}  // namespace vsss::reports

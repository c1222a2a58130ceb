#include "reports/tree_drawing.h"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

namespace vsss::reports {

namespace {

// A node's box: its size before any shrinking.
struct NodeBox {
  double width = 0.0, height = 0.0;
};

}  // namespace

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

TreeLayout parse_tree_layout(const std::string& name) {
  if (name == "vertical") return TreeLayout::Vertical;
  if (name == "horizontal") return TreeLayout::Horizontal;
  throw std::invalid_argument("--layout: '" + name + "' is neither vertical nor horizontal");
}

std::string tree_node_group_id(std::uint16_t node_id) {
  return fmt::format("node-{}", node_id);
}

namespace {

// The box of a look at `p` (centre), half sizes hw, hh.
void draw_box(Canvas& cv, const TreeNodeLook& look, PixelPoint p, double hw, double hh,
              const FigurePalette& c, double stroke) {
  double x = p.x - hw;
  for (const auto& [colour, share] : look.fill) {
    const double next = std::min(p.x + hw, x + 2.0 * hw * share);
    cv.fill_polygon({{x, p.y - hh}, {next, p.y - hh}, {next, p.y + hh}, {x, p.y + hh}}, colour);
    x = next;
  }
  if (look.dashed)
    cv.rectangle({p.x - hw, p.y - hh}, {p.x + hw, p.y + hh}, c.edge, stroke, 2.5 * stroke);
  else
    cv.rectangle({p.x - hw, p.y - hh}, {p.x + hw, p.y + hh}, c.outline,
                 (look.emphasised ? 3.0 : 1.0) * stroke);
}

}  // namespace

LegendEntry node_legend_entry(const std::string& text, const TreeNodeLook& look,
                              const TreeFigureSettings& s) {
  const FigurePalette c = s.colours;
  const double w = s.stroke_px;
  return {text, [c, look, w](Canvas& cv, PixelPoint p, double u) {
            draw_box(cv, look, p, 8 * u, 6 * u, c, w);
            if (look.symbol)
              draw_status_symbol(cv, *look.symbol, p, 4 * u, c.status_symbol, 1.2 * w);
          }};
}

TreeFigure draw_tree(const bt::TreeDefinition& tree, const std::vector<TreeNodeLook>& looks,
                     const std::vector<LegendEntry>& legend, const TreeFigureSettings& s,
                     GraphvizRenderer& graphviz) {
  if (looks.size() != tree.size()) throw std::invalid_argument("a look for every node");
  const FigurePalette& c = s.colours;
  const double cap = s.text_px;
  const Canvas measure(10.0, 10.0, {255, 255, 255}, s.canvas);
  // Room on the left of every box for a status symbol, so that the names line up.
  const bool symbols =
      std::any_of(looks.begin(), looks.end(), [](const TreeNodeLook& l) { return l.symbol; });
  const double symbol_w = symbols ? 1.8 * cap : 0.0, pad = 0.7 * cap, line_h = 1.7 * cap;
  std::vector<NodeBox> boxes(tree.size());
  for (const bt::NodeDefinition& n : tree.nodes) {
    double w = 0.0;
    const TreeNodeLook& l = looks[n.id];
    for (std::size_t i = 0; i < l.lines.size(); ++i)
      w = std::max(w, measure.text_size(l.lines[i], cap, i == 0).width_px);
    boxes[n.id] = {w + symbol_w + 2.0 * pad,
                   static_cast<double>(l.lines.size()) * line_h + 1.2 * cap};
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
      const NodeBox &pa = boxes[n.id], &pb = boxes[ch];  // parent, child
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
    const TreeNodeLook& l = looks[n.id];
    cv.begin_group(tree_node_group_id(n.id));
    draw_box(cv, l, p, hw, hh, c, s.stroke_px * k);
    const double left = p.x - hw + pad * k;
    if (l.symbol)
      draw_status_symbol(cv, *l.symbol, {left + symbol_w * k * 0.4, p.y}, 0.5 * cap * k,
                         c.status_symbol, 1.2 * s.stroke_px * k);
    const double text_top = p.y - static_cast<double>(l.lines.size()) * line_h * k / 2.0;
    for (std::size_t i = 0; i < l.lines.size(); ++i)
      cv.text({left + symbol_w * k, text_top + (static_cast<double>(i) + 0.5) * line_h * k},
              l.lines[i], cap * k, c.node_text, HAlign::Left, VAlign::Middle, i == 0);
    cv.end_group();
  }
  if (s.legend)
    draw_legend_rows(cv, legend, {margin, height - legend_h}, width - 2.0 * margin, cap,
                     c.node_text);
  return out;
}

}  // namespace vsss::reports

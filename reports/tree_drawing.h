// A behaviour tree drawn on a canvas, laid out by Graphviz ("dot" places boxes of the sizes the
// text needs; the canvas draws them), so that every tree figure has the fonts, palette and
// outputs (PNG, PDF, SVG) of the other figures. Each node is a box of text lines, filled with
// one colour or with stripes of shares, with an optional status symbol (check SUCCESS, cross
// FAILURE, triangle RUNNING) that reads in greyscale, dashed when not ticked, thick when
// emphasised. tree_at_frame_figure.h and tree_stats_figure.h say what the boxes show.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/bt/status.h"
#include "core/bt/tree_definition.h"
#include "reports/canvas.h"
#include "reports/figure_palette.h"
#include "reports/graphviz_renderer.h"
#include "reports/legend.h"

namespace vsss::reports {

// Vertical: the root on top, children below (Graphviz rankdir TB); horizontal: left to right.
enum class TreeLayout { Vertical, Horizontal };
// "vertical" or "horizontal"; throws std::invalid_argument otherwise.
TreeLayout parse_tree_layout(const std::string& name);

struct TreeFigureSettings {
  CanvasOptions canvas;
  double text_px = 10.0;   // the capital height of a node's text
  double stroke_px = 1.0;  // a node's outline
  // 0: the tree's natural size; otherwise the canvas is this wide and the tree shrinks to fit.
  double width_px = 0.0;
  double height_px = 0.0;  // 0: as tall as the (shrunk) tree and its legend
  TreeLayout layout = TreeLayout::Horizontal;
  FigurePalette colours = FigurePalette::of(PaletteKind::Default);
  bool legend = true;
  std::string title;  // over the tree, lines split at '\n'; none when empty
};

struct TreeNodeLook {
  std::vector<std::string> lines;  // the first in bold
  // The fill, left to right, each colour over its share of the width; one entry: a plain box.
  std::vector<std::pair<Rgb, double>> fill;
  std::optional<bt::Status> symbol;
  bool dashed = false;      // not ticked
  bool emphasised = false;  // a thick outline: the executing leaf
};

struct TreeFigure {
  Canvas canvas;
  // How much the tree was shrunk to fit width_px (1: not at all): its text is text_px * scale.
  double scale = 1.0;
};

// `looks[id]` is node id's. Throws std::runtime_error when Graphviz fails.
TreeFigure draw_tree(const bt::TreeDefinition& tree, const std::vector<TreeNodeLook>& looks,
                     const std::vector<LegendEntry>& legend, const TreeFigureSettings& settings,
                     GraphvizRenderer& graphviz);

// The status symbol centred on `centre`, `r` its half size.
void draw_status_symbol(Canvas& canvas, bt::Status status, PixelPoint centre, double r, Rgb ink,
                        double width);
// The legend entry of a box filled with `fill` (and a symbol, dashed or thick as asked).
LegendEntry node_legend_entry(const std::string& text, const TreeNodeLook& look,
                              const TreeFigureSettings& settings);

// The SVG group id of a node's box, symbol and text.
std::string tree_node_group_id(std::uint16_t node_id);

}  // namespace vsss::reports

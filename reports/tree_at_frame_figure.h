// One robot's behaviour tree at one frame, laid out by Graphviz and drawn on a canvas like every
// other figure (so a tree figure has the fonts, palette and outputs of the field figures): each
// node's status by its colour and by a symbol (check SUCCESS, cross FAILURE, triangle RUNNING),
// so that it reads in greyscale; nodes not ticked dashed and white; the executing leaf with a
// thick outline. The statuses are FrameInspection's, those `vsss replay inspect` prints.
#pragma once
#include <string>

#include "replay/frame_inspection.h"
#include "reports/canvas.h"
#include "reports/figure_palette.h"
#include "reports/graphviz_renderer.h"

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
  std::string title;  // over the tree; none when empty
};

struct TreeFigure {
  Canvas canvas;
  // How much the tree was shrunk to fit width_px (1: not at all): its text is text_px * scale.
  double scale = 1.0;
};

// Throws std::runtime_error when the robot's tree is unknown (its configuration did not rebuild).
TreeFigure tree_at_frame_figure(const replay::RobotInspection& robot,
                                const TreeFigureSettings& settings, GraphvizRenderer& graphviz);

// The SVG group id of a node's box, symbol and text.
std::string tree_node_group_id(std::uint16_t node_id);

}  // namespace vsss::reports

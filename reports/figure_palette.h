// The colours of a figure as one value, so that a paper's figure can be drawn in the screen
// colours, in greys that print on any printer, or in colours told apart with the common
// colour-vision deficiencies (`--palette`, docs/figures.md). Default is what the report and
// `replay render` have always drawn (palette.h).
#pragma once
#include <string>

#include "core/bt/status.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "reports/display_list.h"

namespace vsss::reports {

enum class PaletteKind { Default, Greyscale, Colourblind };
// "default", "greyscale" (or "grayscale"), "colourblind" (or "colorblind"); throws
// std::invalid_argument listing them otherwise.
PaletteKind parse_palette_kind(const std::string& name);

struct FigurePalette {
  Rgb field_surround, field_floor, field_line;
  Rgb legend_text;  // on field_surround
  Rgb yellow, blue, ball, outline;
  Rgb triangulation;
  Rgb success, failure, running, not_ticked, node_text, edge;
  Rgb goalkeeper, main, assistant;
  // The symbol drawn in a node of each status (check, cross, triangle): on the status's fill.
  Rgb status_symbol;

  bool grey_ramp = false;  // time along a trail in greys (light to black) rather than viridis

  static FigurePalette of(PaletteKind kind);
  // Time along a trail, t from 0 (the window's start) to 1 (its end).
  Rgb sequential(double t) const;
  // How the legend names the ramp's two ends: "dark" and "bright", or "light" and "black".
  const char* sequential_start() const { return grey_ramp ? "light" : "dark"; }
  const char* sequential_end() const { return grey_ramp ? "black" : "bright"; }
  Rgb team(TeamColor t) const;
  Rgb status(bt::Status s) const;
  Rgb role(Role r) const;
  // A dim team colour for RRT trees: between the team's and the floor's.
  Rgb tree(TeamColor t) const;
};

// The grey an image converted to greyscale shows for `c` (ITU-R BT.601 luma, as ImageMagick's
// and OpenCV's conversions), 0 to 255.
double grey_level(Rgb c);

}  // namespace vsss::reports

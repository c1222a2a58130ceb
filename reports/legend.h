// A legend of symbols drawn by the figure itself, each beside its text, in rows that wrap: the
// field frames' and the tree figures'. Sizes follow the text's capital height, so the same
// legend fits a 700 px screen frame and an 8.5 cm column.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "reports/canvas.h"

namespace vsss::reports {

struct LegendEntry {
  std::string text;
  // Draws the symbol centred on the point; `u` is a tenth of the text's capital height (the
  // symbol box is 18 u x 12 u).
  std::function<void(Canvas&, PixelPoint, double u)> symbol;
};

// The height the entries take in rows no wider than `width`.
double legend_height(const Canvas& canvas, const std::vector<LegendEntry>& entries, double width,
                     double text_px);
void draw_legend_rows(Canvas& canvas, const std::vector<LegendEntry>& entries, PixelPoint top_left,
                      double width, double text_px, Rgb text_colour);

}  // namespace vsss::reports

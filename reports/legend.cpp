#include "reports/legend.h"

namespace vsss::reports {

namespace {

// Calls `at` with each entry's place; returns the number of rows.
template <typename At>
int lay_out(const Canvas& canvas, const std::vector<LegendEntry>& entries, double width,
            double text_px, At at) {
  const double row_h = 1.8 * text_px, symbol_w = 2.2 * text_px, gap = 1.6 * text_px;
  double x = 0.0, y = row_h / 2.0;
  int rows = entries.empty() ? 0 : 1;
  for (const LegendEntry& e : entries) {
    const double w = symbol_w + canvas.text_size(e.text, text_px).width_px + gap;
    if (x + w > width && x > 0.0) {
      x = 0.0;
      y += row_h;
      ++rows;
    }
    at(e, PixelPoint{x, y}, symbol_w);
    x += w;
  }
  return rows;
}

}  // namespace

double legend_height(const Canvas& canvas, const std::vector<LegendEntry>& entries, double width,
                     double text_px) {
  return lay_out(canvas, entries, width, text_px, [](const LegendEntry&, PixelPoint, double) {}) *
         1.8 * text_px;
}

void draw_legend_rows(Canvas& canvas, const std::vector<LegendEntry>& entries, PixelPoint top_left,
                      double width, double text_px, Rgb text_colour) {
  const double u = text_px / 10.0;
  lay_out(canvas, entries, width, text_px,
          [&](const LegendEntry& e, PixelPoint p, double symbol_w) {
            const PixelPoint at{top_left.x + p.x, top_left.y + p.y};
            e.symbol(canvas, {at.x + 9.0 * u, at.y}, u);
            canvas.text({at.x + symbol_w, at.y}, e.text, text_px, text_colour, HAlign::Left,
                        VAlign::Middle);
          });
}

}  // namespace vsss::reports

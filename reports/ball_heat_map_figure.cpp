#include "reports/ball_heat_map_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "reports/chart.h"
#include "reports/field_renderer.h"
#include "reports/palette.h"

namespace vsss::reports {

Canvas ball_heat_map_figure(const analysis::BallHeatmap& heatmap, const FieldGeometry& field,
                            double duration_s) {
  Canvas canvas(820, 620);
  draw_title(canvas, "Ball heat map",
             fmt::format("time the ball spent in each {:g} cm cell over {:.0f} s of play; white "
                         "cells: never",
                         heatmap.cell_m * 100.0, duration_s));
  const FieldView view = FieldView::fit(field, {10.0, 56.0}, 690.0, 554.0);
  // A light floor: the dark end of the colour map must not look like an empty cell.
  draw_field_floor(canvas, view, palette::kWhite);
  double lo = 0.0, hi = 0.0;
  for (double s : heatmap.seconds)
    if (s > 0.0) lo = lo == 0.0 ? s : std::min(lo, s), hi = std::max(hi, s);
  // The colour scale spans whole decades of seconds, at least one.
  const Axis values{lo > 0.0 ? std::pow(10.0, std::floor(std::log10(lo))) : 0.01,
                    hi > 0.0 ? std::pow(10.0, std::ceil(std::log10(hi * 1.0001))) : 1.0, true,
                    "time the ball was in the cell (s, log scale)"};
  for (int row = 0; row < heatmap.rows; ++row)
    for (int col = 0; col < heatmap.columns; ++col) {
      const double s = heatmap.seconds[static_cast<std::size_t>(row * heatmap.columns + col)];
      if (!(s > 0.0)) continue;
      const Vec2 lo_m{heatmap.x_min_m + col * heatmap.cell_m,
                      heatmap.y_min_m + row * heatmap.cell_m};
      canvas.fill_rectangle(view.to_px(lo_m),
                            view.to_px(lo_m + Vec2{heatmap.cell_m, heatmap.cell_m}),
                            sequential_colour(values.fraction(s)));
    }
  draw_field_lines(canvas, view, palette::kAxis);
  draw_colour_bar(canvas, {715.0, 80.0, 735.0, 560.0}, values);
  return canvas;
}

}  // namespace vsss::reports

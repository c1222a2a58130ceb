// The frame of every chart of the report: a plot area with a linear or logarithmic axis on each
// side, grid, ticks whose labels never overlap (their number follows from the space they need),
// axis titles with units, a title, and a legend row under the title. The figures draw their
// data inside through at().
#pragma once
#include <string>
#include <vector>

#include "reports/canvas.h"

namespace vsss::reports {

struct Axis {
  double min = 0.0, max = 1.0;
  bool log = false;   // base 10; min must be > 0
  std::string label;  // with its unit: "tick time (ms)"
  // 0 at min, 1 at max (outside [0, 1] beyond them).
  double fraction(double v) const;
};

struct PlotArea {
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;
  double width() const { return right - left; }
  double height() const { return bottom - top; }
};

// Tick values between min and max: multiples of 1, 2 or 5 x 10^k, at most max_count of them;
// on a log axis the decades (with 2 and 5 in between when there are few).
std::vector<double> axis_ticks(const Axis& axis, int max_count);
// A tick's text: as few digits as tell the ticks apart ("0.5", "10", "1e+04").
std::string tick_text(double v);

struct LegendItem {
  enum class Symbol { Box, Line, ThickLine, Marker, Diamond, DashedLine };
  std::string text;
  Rgb colour;
  Symbol symbol = Symbol::Box;
};

class Chart {
 public:
  // `y` may be categorical: draw_axes(false) leaves its ticks to the figure.
  Chart(Canvas& canvas, PlotArea area, Axis x, Axis y);

  double x_px(double x) const;
  double y_px(double y) const;
  PixelPoint at(double x, double y) const { return {x_px(x), y_px(y)}; }
  const PlotArea& area() const { return area_; }
  const Axis& x_axis() const { return x_; }
  const Axis& y_axis() const { return y_; }

  // Grid, frame, tick labels and axis titles.
  void draw_axes(bool y_ticks = true);
  // A label per category, right-aligned left of the plot area at y = category value.
  void draw_y_categories(const std::vector<std::pair<double, std::string>>& labels);

 private:
  Canvas& canvas_;
  PlotArea area_;
  Axis x_, y_;
};

inline constexpr double kTitlePx = 15.0;
inline constexpr double kLabelPx = 11.0;
inline constexpr double kTickPx = 10.0;

// The title centred at the top of the canvas, and a smaller line under it.
void draw_title(Canvas& canvas, const std::string& title, const std::string& subtitle);
// Legend items in a row (wrapping) from `top_left`; returns the y under the last row.
double draw_legend(Canvas& canvas, PixelPoint top_left, double max_width_px,
                   const std::vector<LegendItem>& items);
// Text on a white box, for labels drawn over data.
void draw_label(Canvas& canvas, PixelPoint anchor, const std::string& text, Rgb colour, HAlign h,
                VAlign v);
// A bar of sequential_colour() from `low` to `high` with ticks: the key of a heat map.
void draw_colour_bar(Canvas& canvas, PlotArea area, const Axis& values);

}  // namespace vsss::reports

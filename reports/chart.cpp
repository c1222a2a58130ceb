#include "reports/chart.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr double kTickLengthPx = 4.0;

// The smallest of 1, 2, 5 x 10^k at least `raw`.
double nice_step(double raw) {
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

}  // namespace

double Axis::fraction(double v) const {
  if (log) {
    const double lo = std::log10(min), hi = std::log10(max);
    return (std::log10(std::max(v, 1e-300)) - lo) / (hi - lo);
  }
  return (v - min) / (max - min);
}

std::vector<double> axis_ticks(const Axis& axis, int max_count) {
  std::vector<double> out;
  max_count = std::max(2, max_count);
  if (!(axis.max > axis.min)) return out;
  if (axis.log) {
    const int d0 = static_cast<int>(std::floor(std::log10(axis.min) + 1e-9));
    const int d1 = static_cast<int>(std::ceil(std::log10(axis.max) - 1e-9));
    const int decades = d1 - d0;
    // Few decades leave room for 2 and 5 in between; many need every other decade only.
    const std::vector<double> within =
        decades * 3 <= max_count ? std::vector<double>{1, 2, 5} : std::vector<double>{1};
    const int every = std::max(1, (decades + max_count - 1) / max_count);
    for (int d = d0; d <= d1; ++d) {
      if ((d - d0) % every != 0) continue;
      for (double m : within) {
        const double v = m * std::pow(10.0, d);
        if (v >= axis.min * (1 - 1e-9) && v <= axis.max * (1 + 1e-9)) out.push_back(v);
      }
    }
    return out;
  }
  const double step = nice_step((axis.max - axis.min) / max_count);
  // k x mantissa scaled by a power of ten in one rounding, so that 3 x 0.2 reads 0.6.
  const int exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  const double mantissa = std::round(step / std::pow(10.0, exponent));
  const auto value = [&](double k) {
    return exponent >= 0 ? k * mantissa * std::pow(10.0, exponent)
                         : k * mantissa / std::pow(10.0, -exponent);
  };
  for (double k = std::ceil(axis.min / step - 1e-9); value(k) <= axis.max + step * 1e-9; ++k)
    out.push_back(k == 0.0 ? 0.0 : value(k));
  return out;
}

std::string tick_text(double v) {
  if (v != 0.0 && (std::abs(v) >= 1e6 || std::abs(v) < 1e-3)) return fmt::format("{:.0e}", v);
  return fmt::format("{:g}", v);
}

Chart::Chart(Canvas& canvas, PlotArea area, Axis x, Axis y)
    : canvas_(canvas), area_(area), x_(std::move(x)), y_(std::move(y)) {}

double Chart::x_px(double x) const {
  return area_.left + x_.fraction(x) * area_.width();
}
double Chart::y_px(double y) const {
  return area_.bottom - y_.fraction(y) * area_.height();
}

void Chart::draw_axes(bool y_ticks) {
  // As many x ticks as their widest label allows with a gap between them.
  const double widest = std::max(canvas_.text_size(tick_text(x_.max), kTickPx).width_px,
                                 canvas_.text_size(tick_text(x_.min), kTickPx).width_px) +
                        24.0;
  const auto xt = axis_ticks(x_, static_cast<int>(area_.width() / std::max(widest, 40.0)));
  for (double v : xt) {
    const double x = x_px(v);
    canvas_.line({x, area_.top}, {x, area_.bottom}, palette::kGrid, 1.0);
    canvas_.line({x, area_.bottom}, {x, area_.bottom + kTickLengthPx}, palette::kAxis, 1.0);
    canvas_.text({x, area_.bottom + kTickLengthPx + 3.0}, tick_text(v), kTickPx, palette::kText,
                 HAlign::Centre, VAlign::Top);
  }
  if (y_ticks) {
    const auto yt = axis_ticks(y_, static_cast<int>(area_.height() / 30.0));
    for (double v : yt) {
      const double y = y_px(v);
      canvas_.line({area_.left, y}, {area_.right, y}, palette::kGrid, 1.0);
      canvas_.line({area_.left - kTickLengthPx, y}, {area_.left, y}, palette::kAxis, 1.0);
      canvas_.text({area_.left - kTickLengthPx - 3.0, y}, tick_text(v), kTickPx, palette::kText,
                   HAlign::Right, VAlign::Middle);
    }
  }
  canvas_.rectangle({area_.left, area_.top}, {area_.right, area_.bottom}, palette::kAxis, 1.0);
  canvas_.text({(area_.left + area_.right) / 2.0, area_.bottom + kTickLengthPx + 22.0}, x_.label,
               kLabelPx, palette::kText, HAlign::Centre, VAlign::Top);
  if (!y_.label.empty())
    canvas_.vertical_text({16.0, (area_.top + area_.bottom) / 2.0}, y_.label, kLabelPx,
                          palette::kText);
}

void Chart::draw_y_categories(const std::vector<std::pair<double, std::string>>& labels) {
  for (const auto& [v, text] : labels)
    canvas_.text({area_.left - 8.0, y_px(v)}, text, kLabelPx, palette::kText, HAlign::Right,
                 VAlign::Middle);
}

void draw_title(Canvas& canvas, const std::string& title, const std::string& subtitle) {
  canvas.text({canvas.width() / 2.0, 10.0}, title, kTitlePx, palette::kText, HAlign::Centre,
              VAlign::Top, true);
  if (!subtitle.empty())
    canvas.text({canvas.width() / 2.0, 32.0}, subtitle, kTickPx, palette::kAxis, HAlign::Centre,
                VAlign::Top);
}

double draw_legend(Canvas& canvas, PixelPoint top_left, double max_width_px,
                   const std::vector<LegendItem>& items) {
  const double row_h = 18.0, symbol_w = 24.0;
  double x = top_left.x, y = top_left.y + row_h / 2.0;
  for (const LegendItem& item : items) {
    const double w = symbol_w + canvas.text_size(item.text, kTickPx).width_px + 18.0;
    if (x + w > top_left.x + max_width_px && x > top_left.x) {
      x = top_left.x;
      y += row_h;
    }
    const PixelPoint c{x + 9.0, y};
    switch (item.symbol) {
      case LegendItem::Symbol::Box:
        canvas.fill_rectangle({c.x - 8, c.y - 5}, {c.x + 8, c.y + 5}, item.colour);
        break;
      case LegendItem::Symbol::Line:
        canvas.line({c.x - 9, c.y}, {c.x + 9, c.y}, item.colour, 1.0);
        break;
      case LegendItem::Symbol::ThickLine:
        canvas.line({c.x - 9, c.y}, {c.x + 9, c.y}, item.colour, 3.0);
        break;
      case LegendItem::Symbol::DashedLine:
        for (double d = -9; d < 9; d += 6)
          canvas.line({c.x + d, c.y}, {c.x + d + 3, c.y}, item.colour, 2.0);
        break;
      case LegendItem::Symbol::Marker: canvas.fill_circle(c, 4.5, item.colour); break;
      case LegendItem::Symbol::Diamond:
        canvas.fill_polygon({{c.x, c.y - 6}, {c.x + 5, c.y}, {c.x, c.y + 6}, {c.x - 5, c.y}},
                            item.colour);
        break;
    }
    canvas.text({x + symbol_w, y}, item.text, kTickPx, palette::kText, HAlign::Left,
                VAlign::Middle);
    x += w;
  }
  return y + row_h / 2.0;
}

void draw_label(Canvas& canvas, PixelPoint anchor, const std::string& text, Rgb colour, HAlign h,
                VAlign v) {
  const TextSize s = canvas.text_size(text, kTickPx);
  double x = anchor.x, y = anchor.y;  // becomes the top-left corner of the text
  if (h == HAlign::Centre) x -= s.width_px / 2.0;
  if (h == HAlign::Right) x -= s.width_px;
  if (v == VAlign::Middle) y -= s.height_px / 2.0;
  if (v == VAlign::Bottom) y -= s.height_px;
  canvas.fill_rectangle({x - 3.0, y - 3.0},
                        {x + s.width_px + 3.0, y + s.height_px + s.baseline_px + 2.0},
                        palette::kWhite);
  canvas.text({x, y}, text, kTickPx, colour, HAlign::Left, VAlign::Top);
}

void draw_colour_bar(Canvas& canvas, PlotArea area, const Axis& values) {
  const int steps = static_cast<int>(area.height());
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) / steps;
    canvas.fill_rectangle({area.left, area.bottom - (i + 1)}, {area.right, area.bottom - i},
                          sequential_colour(t));
  }
  canvas.rectangle({area.left, area.top}, {area.right, area.bottom}, palette::kAxis, 1.0);
  for (double v : axis_ticks(values, static_cast<int>(area.height() / 30.0))) {
    const double y = area.bottom - values.fraction(v) * area.height();
    canvas.line({area.right, y}, {area.right + kTickLengthPx, y}, palette::kAxis, 1.0);
    canvas.text({area.right + kTickLengthPx + 3.0, y}, tick_text(v), kTickPx, palette::kText,
                HAlign::Left, VAlign::Middle);
  }
  canvas.vertical_text({area.right + 48.0, (area.top + area.bottom) / 2.0}, values.label, kLabelPx,
                       palette::kText);
}

}  // namespace vsss::reports

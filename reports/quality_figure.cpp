#include "reports/quality_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "reports/chart.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr double kQualityRowPx = 44.0;
constexpr double kBarPx = 8.0;        // the thickness of a bar; a row holds up to three
constexpr double kBarStepPx = 13.0;   // from one bar of a row to the next
constexpr double kLabelTextPx = 8.0;  // a bar's value, within its step

constexpr Rgb kTravel = palette::kBlue;
constexpr Rgb kCommanded = palette::kSkyBlue;
constexpr Rgb kStuck = palette::kVermillion;
constexpr Rgb kWall = palette::kPurple;
constexpr Rgb kNearBall = palette::kGreen;

std::string team_summary(const analysis::TeamQuality& t) {
  std::string s =
      fmt::format("{}: {:.1f} reversals/min", to_string(t.team), t.reversals_per_min.mean);
  if (t.stuck_pct) s += fmt::format(", stuck {:.1f} %", t.stuck_pct->mean);
  return s + fmt::format(", {} jams ({:.0f} s)", t.jams, t.jam_s);
}

// One panel: a bar per value in each robot's row (an empty value says "n/a"), the limit line,
// then the values, so that the line never hides one.
void draw_panel(Canvas& canvas, const Chart& chart,
                const std::vector<std::vector<std::optional<double>>>& rows,
                const std::vector<Rgb>& colours, double limit) {
  const double n = static_cast<double>(rows.size());
  const auto bar_y = [&](std::size_t row, std::size_t bar) {
    const double centre = chart.y_px(n - static_cast<double>(row) - 0.5);
    return centre +
           (static_cast<double>(bar) - (static_cast<double>(rows[row].size()) - 1.0) / 2.0) *
               kBarStepPx;
  };
  const auto end_x = [&](double v) { return chart.x_px(std::min(v, chart.x_axis().max)); };
  const double x0 = chart.x_px(chart.x_axis().min);
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t b = 0; b < rows[k].size(); ++b) {
      const double y = bar_y(k, b);
      if (rows[k][b] && end_x(*rows[k][b]) > x0)
        canvas.fill_rectangle({x0, y - kBarPx / 2}, {end_x(*rows[k][b]), y + kBarPx / 2},
                              colours[b]);
    }
  const double lx = chart.x_px(limit);
  canvas.line({lx, chart.area().top}, {lx, chart.area().bottom}, palette::kBudget, 2.0);
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t b = 0; b < rows[k].size(); ++b) {
      const double y = bar_y(k, b);
      if (rows[k][b])
        canvas.text({end_x(*rows[k][b]) + 4.0, y}, fmt::format("{:.1f}", *rows[k][b]), kLabelTextPx,
                    palette::kText, HAlign::Left, VAlign::Middle);
      else
        canvas.text({x0 + 4.0, y}, "n/a (no traces)", kLabelTextPx, palette::kAxis, HAlign::Left,
                    VAlign::Middle);
    }
}

double axis_max(const std::vector<std::vector<std::optional<double>>>& rows, double limit,
                double cap) {
  double hi = limit * 1.5;
  for (const auto& row : rows)
    for (const auto& v : row)
      if (v) hi = std::max(hi, *v * 1.12);  // room for the value's label
  return std::min(hi, cap);
}

}  // namespace

Canvas quality_figure(const analysis::QualityAnalysis& q, const analysis::AnalysisOptions& o) {
  std::vector<std::string> names;
  std::vector<std::vector<std::optional<double>>> reversals, shares;
  for (const analysis::RobotQuality& r : q.robots) {
    names.push_back(fmt::format("{} robot {}", to_string(r.team), r.robot_id));
    reversals.push_back({r.reversals_per_min, r.commanded_reversals_per_min});
    shares.push_back({r.stuck_pct, r.wall_pct, r.stationary_near_ball_pct});
  }
  const double top = 86.0;
  Canvas canvas(
      1200, static_cast<int>(top + std::max<std::size_t>(names.size(), 1) * kQualityRowPx + 60.0));
  double left = 0.0;
  for (const std::string& name : names)
    left = std::max(left, canvas.text_size(name, kLabelPx).width_px);
  left += 18.0;

  std::string subtitle = fmt::format("over {:.0f} s of GAME_ON", q.game_on_s);
  for (const analysis::TeamQuality& t : q.teams) subtitle += "; " + team_summary(t);
  draw_title(canvas, "Behaviour quality per robot", subtitle);
  draw_legend(canvas, {left, 52.0}, canvas.width() - left - 20.0,
              {{"travel reversals", kTravel, LegendItem::Symbol::Box},
               {"commanded reversals", kCommanded, LegendItem::Symbol::Box},
               {fmt::format("limit {:g}/min", o.reversals_limit_per_min), palette::kBudget,
                LegendItem::Symbol::ThickLine},
               {"stuck", kStuck, LegendItem::Symbol::Box},
               {"against a wall", kWall, LegendItem::Symbol::Box},
               {"still near the ball", kNearBall, LegendItem::Symbol::Box},
               {fmt::format("stuck limit {:g} %", o.stuck_limit_pct), palette::kBudget,
                LegendItem::Symbol::ThickLine}});

  const double n = std::max(static_cast<double>(names.size()), 1.0);
  const double gap = 40.0, width = (canvas.width() - left - 20.0 - gap) / 2.0;
  const double bottom = top + n * kQualityRowPx;
  const Axis rows_axis{0.0, n, false, ""};
  Chart left_chart(canvas, {left, top, left + width, bottom},
                   Axis{0.0, axis_max(reversals, o.reversals_limit_per_min, 1e9), false,
                        "direction reversals per minute of GAME_ON"},
                   rows_axis);
  left_chart.draw_axes(false);
  std::vector<std::pair<double, std::string>> labels;
  for (std::size_t k = 0; k < names.size(); ++k)
    labels.emplace_back(n - static_cast<double>(k) - 0.5, names[k]);
  left_chart.draw_y_categories(labels);
  draw_panel(canvas, left_chart, reversals, {kTravel, kCommanded}, o.reversals_limit_per_min);

  Chart right_chart(
      canvas, {left + width + gap, top, canvas.width() - 20.0, bottom},
      Axis{0.0, axis_max(shares, o.stuck_limit_pct, 100.0), false, "share of GAME_ON time (%)"},
      rows_axis);
  right_chart.draw_axes(false);
  draw_panel(canvas, right_chart, shares, {kStuck, kWall, kNearBall}, o.stuck_limit_pct);
  return canvas;
}

}  // namespace vsss::reports

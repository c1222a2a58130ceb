#include "reports/timing_breakdown_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "reports/chart.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr double kBreakdownRowPx = 26.0;

// What a part's name means, as the row says it.
std::string part_label(const std::string& part) {
  if (part == "world") return "world model";
  if (part == "coach") return "coach";
  if (part == "tick") return "whole tick";
  if (part == "control") return "control (all robots)";
  if (part == "rrt_call") return "one RRT call";
  if (part == "rrt_tick") return "RRT calls of a tick";
  if (part.rfind("tree.robot", 0) == 0) return fmt::format("tree, robot {}", part.substr(10));
  if (part.rfind("control.robot", 0) == 0) return fmt::format("control, robot {}", part.substr(13));
  return part;
}

struct Statistic {
  const char* name;
  double TimingSummary::*value;
  Rgb colour;
};

constexpr Statistic kStatistics[] = {{"median", &TimingSummary::median, palette::kBlue},
                                     {"p90", &TimingSummary::p90, palette::kGreen},
                                     {"p99", &TimingSummary::p99, palette::kOrange},
                                     {"max", &TimingSummary::max, palette::kVermillion}};

}  // namespace

Canvas timing_breakdown_figure(const analysis::TimingAnalysis& timing) {
  std::vector<const analysis::PartTiming*> rows;
  for (const analysis::PartTiming& p : timing.parts)
    if (p.us.count > 0) rows.push_back(&p);
  const bool several_teams =
      std::any_of(rows.begin(), rows.end(), [&](auto* p) { return p->team != rows.front()->team; });
  const double top = 86.0;
  Canvas canvas(
      900, static_cast<int>(top + std::max<std::size_t>(rows.size(), 1) * kBreakdownRowPx + 60.0));
  std::vector<std::string> names;
  for (const auto* p : rows)
    names.push_back(several_teams ? fmt::format("{} {}", to_string(p->team), part_label(p->part))
                                  : part_label(p->part));
  // The plot starts right of the widest row name.
  double left = 0.0;
  for (const std::string& name : names)
    left = std::max(left, canvas.text_size(name, kLabelPx).width_px);
  left += 18.0;
  const double budget_ms = timing.budget_us / 1000.0;
  double lo_ms = budget_ms, hi_ms = budget_ms;
  for (const auto* p : rows)
    for (const Statistic& s : kStatistics) {
      const double v = p->us.*s.value / 1000.0;
      if (v > 0.0) lo_ms = std::min(lo_ms, v), hi_ms = std::max(hi_ms, v);
    }
  const Axis x{std::pow(10.0, std::floor(std::log10(lo_ms))),
               std::pow(10.0, std::ceil(std::log10(hi_ms * 1.0001))), true,
               "duration (ms, log scale); values of 0 (a tick without RRT call) not drawn"};
  draw_title(canvas, "Timing per part of the team tick",
             "median, p90, p99 and max over every tick (and every RRT call) of the match");
  std::vector<LegendItem> legend;
  for (const Statistic& s : kStatistics)
    legend.push_back({s.name, s.colour, LegendItem::Symbol::Marker});
  legend.push_back(
      {fmt::format("budget {:g} ms", budget_ms), palette::kBudget, LegendItem::Symbol::ThickLine});
  draw_legend(canvas, {left, 52.0}, canvas.width() - left - 20.0, legend);

  const PlotArea area{left, top, canvas.width() - 20.0, top + rows.size() * kBreakdownRowPx};
  const double n = static_cast<double>(rows.size());
  Chart chart(canvas, area, x, Axis{0.0, std::max(n, 1.0), false, ""});
  chart.draw_axes(false);
  std::vector<std::pair<double, std::string>> labels;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double yv = n - static_cast<double>(k) - 0.5;
    labels.emplace_back(yv, names[k]);
    const double y = chart.y_px(yv);
    const double lo = std::max(rows[k]->us.median / 1000.0, x.min);
    canvas.line({chart.x_px(lo), y}, {chart.x_px(rows[k]->us.max / 1000.0), y}, palette::kGrid,
                3.0);
    for (const Statistic& s : kStatistics) {
      const double v = rows[k]->us.*s.value / 1000.0;
      if (v > 0.0) canvas.fill_circle({chart.x_px(v), y}, 4.5, s.colour);
    }
  }
  chart.draw_y_categories(labels);
  const double bx = chart.x_px(budget_ms);
  canvas.line({bx, area.top}, {bx, area.bottom}, palette::kBudget, 2.0);
  return canvas;
}

}  // namespace vsss::reports

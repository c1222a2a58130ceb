#include "reports/tick_time_histogram_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "reports/chart.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr int kBinsPerDecade = 16;

const analysis::PartTiming* part_of(const analysis::TimingAnalysis& timing, TeamColor team,
                                    const std::string& part) {
  for (const analysis::PartTiming& p : timing.parts)
    if (p.team == team && p.part == part) return &p;
  return nullptr;
}

}  // namespace

Canvas tick_time_histogram_figure(const analysis::TimingAnalysis& timing) {
  Canvas canvas(900, 520);
  const double budget_ms = timing.budget_us / 1000.0;
  double lo_ms = budget_ms, hi_ms = budget_ms;
  std::size_t ticks = 0;
  for (const analysis::TeamTickTimes& t : timing.ticks)
    for (double us : t.total_us) {
      if (!(us > 0.0)) continue;
      lo_ms = std::min(lo_ms, us / 1000.0), hi_ms = std::max(hi_ms, us / 1000.0);
      ++ticks;
    }
  // Whole decades around the data and the budget.
  const Axis x{std::pow(10.0, std::floor(std::log10(lo_ms))),
               std::pow(10.0, std::ceil(std::log10(hi_ms * 1.0001))), true,
               "whole team tick time (ms, log scale)"};
  const double log_lo = std::log10(x.min);
  const int bins = static_cast<int>(std::lround((std::log10(x.max) - log_lo) * kBinsPerDecade));
  std::vector<std::vector<std::int64_t>> counts;
  std::int64_t most = 1;
  for (const analysis::TeamTickTimes& t : timing.ticks) {
    std::vector<std::int64_t> c(static_cast<std::size_t>(bins), 0);
    for (double us : t.total_us) {
      if (!(us > 0.0)) continue;
      const int b = static_cast<int>((std::log10(us / 1000.0) - log_lo) * kBinsPerDecade);
      ++c[static_cast<std::size_t>(std::clamp(b, 0, bins - 1))];
    }
    most = std::max(most, *std::max_element(c.begin(), c.end()));
    counts.push_back(std::move(c));
  }
  // A decade of headroom above the tallest bar keeps the markers' labels off the bars.
  const Axis y{0.5, std::pow(10.0, std::ceil(std::log10(static_cast<double>(most) * 1.5)) + 1.0),
               true, "ticks per bin (log scale)"};

  std::string subtitle = fmt::format("{} ticks, {} bins per decade;", ticks, kBinsPerDecade);
  for (const analysis::TeamTickTimes& t : timing.ticks) {
    const auto over = std::count_if(t.total_us.begin(), t.total_us.end(),
                                    [&](double us) { return us > timing.budget_us; });
    subtitle +=
        fmt::format("{} {}: {} over the {:g} ms budget", &t == &timing.ticks.front() ? "" : ";",
                    to_string(t.team), over, budget_ms);
  }
  draw_title(canvas, "Tick time histogram", subtitle);
  std::vector<LegendItem> legend;
  for (const analysis::TeamTickTimes& t : timing.ticks) {
    legend.push_back({fmt::format("{} ticks", to_string(t.team)), team_colour_on_white(t.team),
                      LegendItem::Symbol::Box});
    legend.push_back({fmt::format("{} p99", to_string(t.team)), team_colour_on_white(t.team),
                      LegendItem::Symbol::DashedLine});
  }
  legend.push_back(
      {fmt::format("budget {:g} ms", budget_ms), palette::kBudget, LegendItem::Symbol::ThickLine});
  draw_legend(canvas, {70.0, 52.0}, canvas.width() - 90.0, legend);

  const PlotArea area{70.0, 80.0, canvas.width() - 20.0, canvas.height() - 50.0};
  Chart chart(canvas, area, x, y);
  chart.draw_axes();
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const Rgb colour = team_colour_on_white(timing.ticks[k].team);
    for (int b = 0; b < bins; ++b) {
      const std::int64_t n = counts[k][static_cast<std::size_t>(b)];
      if (n == 0) continue;
      const double x0 = std::pow(10.0, log_lo + static_cast<double>(b) / kBinsPerDecade);
      const double x1 = std::pow(10.0, log_lo + static_cast<double>(b + 1) / kBinsPerDecade);
      const PixelPoint a = chart.at(x0, static_cast<double>(n)), c = chart.at(x1, y.min);
      // The first team's bars are filled; later teams' are outlined so that both stay visible.
      if (k == 0) {
        canvas.fill_rectangle({a.x + 1.0, a.y}, {c.x - 1.0, c.y - 1.0},
                              mix(colour, palette::kWhite, 0.25));
      } else {
        canvas.rectangle({a.x + 1.0, a.y}, {c.x - 1.0, c.y - 1.0}, colour, 2.0);
      }
    }
  }
  const double bx = chart.x_px(budget_ms);
  canvas.line({bx, area.top}, {bx, area.bottom}, palette::kBudget, 2.0);
  draw_label(canvas, {bx + 6.0, area.top + 6.0}, fmt::format("budget {:g} ms", budget_ms),
             palette::kBudget, HAlign::Left, VAlign::Top);
  double label_y = area.top + 22.0;
  for (const analysis::TeamTickTimes& t : timing.ticks) {
    const analysis::PartTiming* tick = part_of(timing, t.team, "tick");
    if (!tick || tick->us.count == 0) continue;
    const double p99_ms = tick->us.p99 / 1000.0, px = chart.x_px(p99_ms);
    const Rgb colour = team_colour_on_white(t.team);
    for (double yy = area.top; yy < area.bottom; yy += 8.0)
      canvas.line({px, yy}, {px, std::min(yy + 4.0, area.bottom)}, colour, 2.0);
    // Each label on a row of its own, left of its line, so that labels never collide.
    const std::string label = fmt::format("{} p99 {:.3g} ms, max {:.3g} ms", to_string(t.team),
                                          p99_ms, tick->us.max / 1000.0);
    // Left of its line, unless that would leave the plot.
    const bool left = px - canvas.text_size(label, kTickPx).width_px - 8.0 > area.left;
    draw_label(canvas, {left ? px - 6.0 : px + 6.0, label_y}, label, colour,
               left ? HAlign::Right : HAlign::Left, VAlign::Top);
    label_y += 16.0;
  }
  return canvas;
}

}  // namespace vsss::reports

#include "reports/role_timeline_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <utility>

#include "reports/chart.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr double kLanePx = 34.0;

Rgb foul_colour(const std::string& kind, const std::vector<std::string>& kinds) {
  // Apart from the goals' team colours and the roles' colours.
  static constexpr Rgb kColours[] = {palette::kFoul, palette::kPurple, palette::kBlack,
                                     Rgb{140, 81, 10}, Rgb{1, 102, 94}};
  const auto i =
      static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());
  return kColours[i % std::size(kColours)];
}

// On white: the default palette's team colours are for the dark field.
Rgb goal_colour(const FigurePalette& colours, TeamColor team) {
  return colours.yellow == FigurePalette::of(PaletteKind::Default).yellow
             ? team_colour_on_white(team)
             : colours.team(team);
}

}  // namespace

Canvas role_timeline_figure(const analysis::MatchAnalysis& match,
                            const RoleTimelineSettings& settings) {
  const analysis::RoleAnalysis& roles = match.roles;
  const double from_s = std::max(0.0, settings.from_s.value_or(0.0));
  const double to_s = std::max(settings.to_s.value_or(match.duration_s), from_s + 1e-3);
  const auto in_window = [&](double t) { return t >= from_s && t <= to_s; };
  const auto kept = [&](TeamColor t) { return !settings.team || *settings.team == t; };
  // Lanes in the analysis' order (team, robot): robots first, then goals and fouls.
  std::vector<std::pair<TeamColor, int>> robots;
  for (const analysis::RoleInterval& i : roles.intervals)
    if (kept(i.team) &&
        std::find(robots.begin(), robots.end(), std::pair{i.team, i.robot_id}) == robots.end())
      robots.emplace_back(i.team, i.robot_id);
  std::vector<std::string> foul_kinds;
  for (const analysis::Foul& f : match.play.fouls)
    if (in_window(f.time_s) &&
        std::find(foul_kinds.begin(), foul_kinds.end(), f.kind) == foul_kinds.end())
      foul_kinds.push_back(f.kind);
  const int lanes = static_cast<int>(robots.size()) + 2;

  std::vector<std::string> lane_names;
  for (const auto& [team, id] : robots)
    lane_names.push_back(fmt::format("{} robot {}", to_string(team), id));
  lane_names.push_back("goals");
  lane_names.push_back("fouls");
  std::vector<LegendItem> legend;
  for (Role r : {Role::Goalkeeper, Role::Main, Role::Assistant})
    legend.push_back({to_string(r), settings.colours.role(r), LegendItem::Symbol::Box});
  for (TeamColor t : {TeamColor::Yellow, TeamColor::Blue})
    if (std::any_of(match.play.goals.begin(), match.play.goals.end(),
                    [&](const analysis::Goal& g) { return g.team == t && in_window(g.time_s); }))
      legend.push_back({fmt::format("goal for {}", to_string(t)), goal_colour(settings.colours, t),
                        LegendItem::Symbol::Marker});
  for (const std::string& k : foul_kinds)
    legend.push_back(
        {fmt::format("foul {}", k), foul_colour(k, foul_kinds), LegendItem::Symbol::Diamond});
  // The legend's rows, measured on a scratch canvas, say where the lanes start.
  const double legend_top = settings.title ? 50.0 : 6.0;
  Canvas scratch(settings.width_px, 10.0, {255, 255, 255}, settings.canvas);
  double left = 0.0;
  for (const std::string& n : lane_names)
    left = std::max(left, scratch.text_size(n, kLabelPx).width_px);
  left += 18.0;
  const double legend_bottom =
      settings.legend
          ? draw_legend(scratch, {left, legend_top}, settings.width_px - left - 20.0, legend)
          : legend_top;
  const double top = std::max(legend_bottom + 18.0, settings.title ? 86.0 : 0.0);
  // Under the lanes: the time axis' ticks and title.
  constexpr double kAxisPx = 60.0;
  const double lane_px = settings.height_px > 0.0
                             ? std::max(4.0, (settings.height_px - top - kAxisPx) / lanes)
                             : kLanePx;
  Canvas canvas(settings.width_px,
                settings.height_px > 0.0 ? settings.height_px : top + lanes * lane_px + kAxisPx,
                {255, 255, 255}, settings.canvas);
  int switches = 0;
  for (const analysis::TeamSwitchRate& r : roles.rates)
    if (kept(r.team)) switches += r.switches;
  if (settings.title)
    draw_title(canvas, "Role timeline",
               fmt::format("roles the coach gave each robot over the match; yellow {} - {} blue, "
                           "{} role switches, {} fouls",
                           match.play.score_yellow, match.play.score_blue, switches,
                           match.play.fouls.size()));
  if (settings.legend)
    draw_legend(canvas, {left, legend_top}, canvas.width() - left - 20.0, legend);

  const PlotArea area{left, top, canvas.width() - 20.0, top + lanes * lane_px};
  Chart chart(canvas, area, Axis{from_s, to_s, false, "match time (s)"},
              Axis{0.0, static_cast<double>(lanes), false, ""});
  chart.draw_axes(false);
  // Lane k (from the top) is centred at lanes - k - 0.5.
  const auto lane_y = [&](int k) { return lanes - k - 0.5; };
  std::vector<std::pair<double, std::string>> labels;
  for (std::size_t k = 0; k < lane_names.size(); ++k)
    labels.emplace_back(lane_y(static_cast<int>(k)), lane_names[k]);
  chart.draw_y_categories(labels);

  const double half_lane = lane_px * 0.32;
  for (const analysis::RoleInterval& i : roles.intervals) {
    if (!kept(i.team) || i.end_s < from_s || i.start_s > to_s) continue;
    const auto k =
        std::find(robots.begin(), robots.end(), std::pair{i.team, i.robot_id}) - robots.begin();
    const double y = chart.y_px(lane_y(static_cast<int>(k)));
    canvas.fill_rectangle({chart.x_px(std::max(i.start_s, from_s)), y - half_lane},
                          {chart.x_px(std::min(i.end_s, to_s)), y + half_lane},
                          settings.colours.role(i.role));
  }
  for (const analysis::Goal& g : match.play.goals) {
    if (!in_window(g.time_s)) continue;
    const double x = chart.x_px(g.time_s);
    // A line through the robots' lanes shows what the roles were when it went in.
    canvas.line({x, area.top}, {x, chart.y_px(lane_y(lanes - 2))},
                goal_colour(settings.colours, g.team), 1.0);
    canvas.fill_circle({x, chart.y_px(lane_y(lanes - 2))}, 5.0,
                       goal_colour(settings.colours, g.team));
  }
  for (const analysis::Foul& f : match.play.fouls) {
    if (!in_window(f.time_s)) continue;
    const double x = chart.x_px(f.time_s), y = chart.y_px(lane_y(lanes - 1));
    canvas.fill_polygon({{x, y - 6.0}, {x + 5.0, y}, {x, y + 6.0}, {x - 5.0, y}},
                        foul_colour(f.kind, foul_kinds));
  }
  return canvas;
}

Canvas role_timeline_figure(const analysis::MatchAnalysis& match) {
  const RoleTimelineSettings settings;
  return role_timeline_figure(match, settings);
}

}  // namespace vsss::reports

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

}  // namespace

Canvas role_timeline_figure(const analysis::MatchAnalysis& match) {
  const analysis::RoleAnalysis& roles = match.roles;
  // Lanes in the analysis' order (team, robot): robots first, then goals and fouls.
  std::vector<std::pair<TeamColor, int>> robots;
  for (const analysis::RoleInterval& i : roles.intervals)
    if (std::find(robots.begin(), robots.end(), std::pair{i.team, i.robot_id}) == robots.end())
      robots.emplace_back(i.team, i.robot_id);
  std::vector<std::string> foul_kinds;
  for (const analysis::Foul& f : match.play.fouls)
    if (std::find(foul_kinds.begin(), foul_kinds.end(), f.kind) == foul_kinds.end())
      foul_kinds.push_back(f.kind);
  const int lanes = static_cast<int>(robots.size()) + 2;

  const double top = 86.0;
  Canvas canvas(1200, static_cast<int>(top + lanes * kLanePx + 60.0));
  std::vector<std::string> lane_names;
  for (const auto& [team, id] : robots)
    lane_names.push_back(fmt::format("{} robot {}", to_string(team), id));
  lane_names.push_back("goals");
  lane_names.push_back("fouls");
  // The plot starts right of the widest lane name.
  double left = 0.0;
  for (const std::string& n : lane_names)
    left = std::max(left, canvas.text_size(n, kLabelPx).width_px);
  left += 18.0;
  int switches = 0;
  for (const analysis::TeamSwitchRate& r : roles.rates) switches += r.switches;
  draw_title(canvas, "Role timeline",
             fmt::format("roles the coach gave each robot over the match; yellow {} - {} blue, {} "
                         "role switches, {} fouls",
                         match.play.score_yellow, match.play.score_blue, switches,
                         match.play.fouls.size()));
  std::vector<LegendItem> legend;
  for (Role r : {Role::Goalkeeper, Role::Main, Role::Assistant})
    legend.push_back({to_string(r), role_colour(r), LegendItem::Symbol::Box});
  for (TeamColor t : {TeamColor::Yellow, TeamColor::Blue})
    legend.push_back({fmt::format("goal for {}", to_string(t)), team_colour_on_white(t),
                      LegendItem::Symbol::Marker});
  for (const std::string& k : foul_kinds)
    legend.push_back(
        {fmt::format("foul {}", k), foul_colour(k, foul_kinds), LegendItem::Symbol::Diamond});
  draw_legend(canvas, {left, 50.0}, canvas.width() - left - 20.0, legend);

  const PlotArea area{left, top, canvas.width() - 20.0, top + lanes * kLanePx};
  Chart chart(canvas, area, Axis{0.0, std::max(match.duration_s, 1e-3), false, "match time (s)"},
              Axis{0.0, static_cast<double>(lanes), false, ""});
  chart.draw_axes(false);
  // Lane k (from the top) is centred at lanes - k - 0.5.
  const auto lane_y = [&](int k) { return lanes - k - 0.5; };
  std::vector<std::pair<double, std::string>> labels;
  for (std::size_t k = 0; k < lane_names.size(); ++k)
    labels.emplace_back(lane_y(static_cast<int>(k)), lane_names[k]);
  chart.draw_y_categories(labels);

  const double half_lane = kLanePx * 0.32;
  for (const analysis::RoleInterval& i : roles.intervals) {
    const auto k =
        std::find(robots.begin(), robots.end(), std::pair{i.team, i.robot_id}) - robots.begin();
    const double y = chart.y_px(lane_y(static_cast<int>(k)));
    canvas.fill_rectangle({chart.x_px(i.start_s), y - half_lane},
                          {chart.x_px(i.end_s), y + half_lane}, role_colour(i.role));
  }
  for (const analysis::Goal& g : match.play.goals) {
    const double x = chart.x_px(g.time_s);
    // A line through the robots' lanes shows what the roles were when it went in.
    canvas.line({x, area.top}, {x, chart.y_px(lane_y(lanes - 2))}, team_colour_on_white(g.team),
                1.0);
    canvas.fill_circle({x, chart.y_px(lane_y(lanes - 2))}, 5.0, team_colour_on_white(g.team));
  }
  for (const analysis::Foul& f : match.play.fouls) {
    const double x = chart.x_px(f.time_s), y = chart.y_px(lane_y(lanes - 1));
    canvas.fill_polygon({{x, y - 6.0}, {x + 5.0, y}, {x, y + 6.0}, {x - 5.0, y}},
                        foul_colour(f.kind, foul_kinds));
  }
  return canvas;
}

}  // namespace vsss::reports

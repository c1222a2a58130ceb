#include "reports/trajectories_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>

#include "reports/chart.h"
#include "reports/field_renderer.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr double kPanelWidthPx = 420.0, kPanelHeightPx = 360.0, kPanelTitlePx = 22.0;

}  // namespace

Canvas trajectories_figure(const analysis::PlayAnalysis& play, const FieldGeometry& field) {
  // Rows by team in the analysis' order (yellow first), columns by robot.
  std::vector<TeamColor> teams;
  std::map<TeamColor, int> columns;
  for (const analysis::RobotTrajectory& t : play.trajectories) {
    if (std::find(teams.begin(), teams.end(), t.team) == teams.end()) teams.push_back(t.team);
    ++columns[t.team];
  }
  int most = 1;
  for (const auto& [team, n] : columns) most = std::max(most, n);
  const double top = 56.0;
  Canvas canvas(
      static_cast<int>(most * kPanelWidthPx + 20.0),
      static_cast<int>(
          top + std::max<std::size_t>(teams.size(), 1) * (kPanelHeightPx + kPanelTitlePx) + 10.0));
  draw_title(canvas, "Robot trajectories",
             "where each robot was seen over the whole match (lines break at vision jumps and "
             "referee placements)");
  std::map<TeamColor, int> next_column;
  for (const analysis::RobotTrajectory& t : play.trajectories) {
    const int row = static_cast<int>(std::find(teams.begin(), teams.end(), t.team) - teams.begin());
    const int col = next_column[t.team]++;
    const double x0 = 10.0 + col * kPanelWidthPx, y0 = top + row * (kPanelHeightPx + kPanelTitlePx);
    double distance_m = 0.0;
    for (const analysis::RobotDistance& d : play.distances)
      if (d.team == t.team && d.robot_id == t.robot_id) distance_m = d.distance_m;
    canvas.text(
        {x0 + kPanelWidthPx / 2.0, y0 + 4.0},
        fmt::format("{} robot {}: {:.1f} m travelled", to_string(t.team), t.robot_id, distance_m),
        kLabelPx, team_colour_on_white(t.team), HAlign::Centre, VAlign::Top, true);
    const FieldView view = FieldView::fit(field, {x0 + 4.0, y0 + kPanelTitlePx},
                                          kPanelWidthPx - 8.0, kPanelHeightPx - 8.0);
    draw_field_markings(canvas, view);
    const Rgb colour = team_colour(t.team);
    for (const auto& segment : t.segments) {
      std::vector<PixelPoint> pts;
      pts.reserve(segment.size());
      for (const analysis::TrajectoryPoint& p : segment) {
        const PixelPoint px = view.to_px(p.position_m);
        // Points closer than a pixel to the last one drawn add nothing but time.
        if (!pts.empty() && std::abs(px.x - pts.back().x) < 1.0 &&
            std::abs(px.y - pts.back().y) < 1.0)
          continue;
        pts.push_back(px);
      }
      canvas.polyline(pts, false, colour, 1.0);
    }
  }
  return canvas;
}

}  // namespace vsss::reports

// The role timeline: a lane per strategy robot along the match, coloured by the role it held
// (analysis role intervals), with a lane of goals (in the scoring team's colour) and one of
// fouls (by kind) under them.
#pragma once
#include <optional>

#include "analysis/match_analysis.h"
#include "reports/canvas.h"
#include "reports/figure_palette.h"

namespace vsss::reports {

struct RoleTimelineSettings {
  double width_px = 1200.0;
  double height_px = 0.0;  // 0: a lane of 34 px per robot, goals and fouls; else the lanes fit
  CanvasOptions canvas;
  std::optional<TeamColor> team;       // lanes of this team's robots only
  std::optional<double> from_s, to_s;  // the window of match time (default: the whole match)
  bool title = true;
  bool legend = true;
  FigurePalette colours = FigurePalette::of(PaletteKind::Default);
};

Canvas role_timeline_figure(const analysis::MatchAnalysis& match,
                            const RoleTimelineSettings& settings);
// The report's: the whole match, every strategy robot, screen pixels.
Canvas role_timeline_figure(const analysis::MatchAnalysis& match);

}  // namespace vsss::reports

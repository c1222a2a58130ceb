// The role timeline: a lane per strategy robot along the match, coloured by the role it held
// (analysis role intervals), with a lane of goals (in the scoring team's colour) and one of
// fouls (by kind) under them.
#pragma once
#include "analysis/match_analysis.h"
#include "reports/canvas.h"

namespace vsss::reports {

Canvas role_timeline_figure(const analysis::MatchAnalysis& match);

}  // namespace vsss::reports

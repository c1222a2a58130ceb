// The behaviour-quality figure (analysis quality): a row per robot, its direction reversals a
// minute (travelled and commanded) beside the team's limit of 20, and its shares of GAME_ON time
// stuck, against a wall and still near the ball beside the 5 % limit on stuck.
#pragma once
#include "analysis/analysis_options.h"
#include "analysis/quality_analysis.h"
#include "reports/canvas.h"

namespace vsss::reports {

// The limits drawn are options.reversals_limit_per_min and options.stuck_limit_pct.
Canvas quality_figure(const analysis::QualityAnalysis& quality,
                      const analysis::AnalysisOptions& options);

}  // namespace vsss::reports

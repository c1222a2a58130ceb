// The per-part timing breakdown: for every part of a team tick (world model, coach, each
// robot's tree, each RRT call, control, the whole tick), its median, p90, p99 and max (analysis
// part timings) on one logarithmic axis with the budget, a row per part.
#pragma once
#include "analysis/timing_analysis.h"
#include "reports/canvas.h"

namespace vsss::reports {

Canvas timing_breakdown_figure(const analysis::TimingAnalysis& timing);

}  // namespace vsss::reports

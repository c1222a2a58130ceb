// The tick-time histogram: how long each whole team tick took (analysis per-tick totals), on
// logarithmic axes so that the rare slow ticks show next to the many fast ones, with the budget
// and each team's p99 marked.
#pragma once
#include "analysis/timing_analysis.h"
#include "reports/canvas.h"

namespace vsss::reports {

Canvas tick_time_histogram_figure(const analysis::TimingAnalysis& timing);

}  // namespace vsss::reports

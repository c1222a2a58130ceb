// Private to analysis/: accumulates PlanningAnalysis from each team's traces.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "analysis/planning_analysis.h"
#include "core/trace/tick_trace.h"

namespace vsss::analysis {

class PlanningAnalysisBuilder {
 public:
  void add(TeamColor team, const TickTrace& trace);
  PlanningAnalysis finish();

 private:
  struct Samples {
    std::int64_t calls = 0, solved = 0;
    std::vector<double> iterations, tree_vertices, path_length_m, duration_us;
  };
  std::map<int, std::map<std::string, Samples>> teams_;  // by team order, then purpose
};

}  // namespace vsss::analysis

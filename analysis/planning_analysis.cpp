#include "analysis/planning_analysis.h"

#include "analysis/planning_analysis_builder.h"
#include "analysis/table_cells.h"

namespace vsss::analysis {

void PlanningAnalysisBuilder::add(TeamColor team, const TickTrace& trace) {
  auto& purposes = teams_[team_order(team)];
  for (const RobotTrace& r : trace.robots)
    for (const RrtCall& c : r.rrt_calls) {
      Samples& s = purposes[c.purpose];
      ++s.calls;
      s.iterations.push_back(c.iterations);
      s.tree_vertices.push_back(c.tree_vertices);
      s.duration_us.push_back(static_cast<double>(c.duration_ns) / 1000.0);
      if (c.solved) {
        ++s.solved;
        double length_m = 0.0;
        for (std::size_t i = 1; i < c.path_m.size(); ++i)
          length_m += (c.path_m[i] - c.path_m[i - 1]).norm();
        s.path_length_m.push_back(length_m);
      }
    }
}

PlanningAnalysis PlanningAnalysisBuilder::finish() {
  PlanningAnalysis out;
  for (auto& [order, purposes] : teams_) {
    const TeamColor team = order == 0 ? TeamColor::Yellow : TeamColor::Blue;
    Samples all;
    auto append = [](std::vector<double>& to, const std::vector<double>& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    for (auto& [purpose, s] : purposes) {
      all.calls += s.calls;
      all.solved += s.solved;
      append(all.iterations, s.iterations);
      append(all.tree_vertices, s.tree_vertices);
      append(all.path_length_m, s.path_length_m);
      append(all.duration_us, s.duration_us);
      out.purposes.push_back({team, purpose, s.calls, s.solved, summarise(std::move(s.iterations)),
                              summarise(std::move(s.tree_vertices)),
                              summarise(std::move(s.path_length_m)),
                              summarise(std::move(s.duration_us))});
    }
    out.purposes.push_back(
        {team, kAllPurposes, all.calls, all.solved, summarise(std::move(all.iterations)),
         summarise(std::move(all.tree_vertices)), summarise(std::move(all.path_length_m)),
         summarise(std::move(all.duration_us))});
  }
  return out;
}

std::vector<Table> tables(const PlanningAnalysis& planning) {
  Table t{"planning_rrt",
          "RRT calls by purpose: how many found a path, iterations, tree size, path length and "
          "duration",
          {"team", "purpose", "calls", "solved", "solved_fraction", "iterations_median",
           "iterations_p99", "iterations_max", "tree_vertices_median", "tree_vertices_p99",
           "tree_vertices_max", "path_length_median_m", "path_length_p99_m", "path_length_max_m",
           "duration_median_us", "duration_p99_us", "duration_max_us"},
          {}};
  for (const auto& p : planning.purposes)
    t.rows.push_back(
        {team_cell(p.team), text_cell(p.purpose), int_cell(p.calls), int_cell(p.solved),
         p.calls ? real_cell(static_cast<double>(p.solved) / static_cast<double>(p.calls)) : Cell{},
         stat_cell(p.iterations, p.iterations.median), stat_cell(p.iterations, p.iterations.p99),
         stat_cell(p.iterations, p.iterations.max),
         stat_cell(p.tree_vertices, p.tree_vertices.median),
         stat_cell(p.tree_vertices, p.tree_vertices.p99),
         stat_cell(p.tree_vertices, p.tree_vertices.max),
         stat_cell(p.path_length_m, p.path_length_m.median),
         stat_cell(p.path_length_m, p.path_length_m.p99),
         stat_cell(p.path_length_m, p.path_length_m.max),
         stat_cell(p.duration_us, p.duration_us.median),
         stat_cell(p.duration_us, p.duration_us.p99), stat_cell(p.duration_us, p.duration_us.max)});
  return {std::move(t)};
}

}  // namespace vsss::analysis

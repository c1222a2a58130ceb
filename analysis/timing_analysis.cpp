#include "analysis/timing_analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/table_cells.h"
#include "analysis/timing_analysis_builder.h"
#include "core/saturating.h"

namespace vsss::analysis {

namespace {

double us(std::int64_t ns) {
  return static_cast<double>(ns) / 1000.0;
}

TickBreakdown breakdown(TeamColor team, const TickTrace& t) {
  TickBreakdown b;
  b.frame = t.frame_number;
  b.time_s = t.time_s;
  b.team = team;
  b.total_us = us(t.total_ns);
  b.world_us = us(t.world_ns);
  b.coach_us = us(t.coach_ns);
  // Times read from a log may be absurd: their sums saturate rather than overflow.
  std::int64_t accounted_ns = saturating_add(t.world_ns, t.coach_ns);
  for (const RobotTrace& r : t.robots) {
    RobotTiming rt;
    rt.robot_id = r.robot_id;
    rt.tree_us = us(r.tree_ns);
    rt.control_us = us(r.control_ns);
    std::int64_t rrt_ns = 0;
    for (const RrtCall& c : r.rrt_calls) rrt_ns = saturating_add(rrt_ns, c.duration_ns);
    rt.rrt_us = us(rrt_ns);
    rt.rrt_calls = static_cast<int>(r.rrt_calls.size());
    accounted_ns = saturating_add(accounted_ns, saturating_add(r.tree_ns, r.control_ns));
    b.robots.push_back(rt);
  }
  b.other_us = us(saturating_sub(t.total_ns, accounted_ns));
  return b;
}

// Worst first; a tie goes to the earlier frame, so the list does not depend on heap order.
bool slower(const TickBreakdown& a, const TickBreakdown& b) {
  if (a.total_us != b.total_us) return a.total_us > b.total_us;
  return a.frame < b.frame;
}

}  // namespace

TimingAnalysisBuilder::TimingAnalysisBuilder(const AnalysisOptions& options)
    : options_(options), budget_ns_(std::llround(options.budget_ms * 1e6)) {}

void TimingAnalysisBuilder::add(TeamColor team, const TickTrace& t) {
  TeamSamples& s = teams_[team_order(team)];
  s.team = team;
  s.frames.push_back(t.frame_number);
  s.total_us.push_back(us(t.total_ns));
  s.world_us.push_back(us(t.world_ns));
  s.coach_us.push_back(us(t.coach_ns));
  std::int64_t control_ns = 0, rrt_ns = 0;
  for (const RobotTrace& r : t.robots) {
    s.tree_us[r.robot_id].push_back(us(r.tree_ns));
    s.robot_control_us[r.robot_id].push_back(us(r.control_ns));
    control_ns = saturating_add(control_ns, r.control_ns);
    for (const RrtCall& c : r.rrt_calls) {
      s.rrt_call_us.push_back(us(c.duration_ns));
      rrt_ns = saturating_add(rrt_ns, c.duration_ns);
    }
  }
  s.control_us.push_back(us(control_ns));
  s.rrt_tick_us.push_back(us(rrt_ns));

  if (t.total_ns > budget_ns_) over_budget_.push_back(breakdown(team, t));
  // Keep the worst N with a heap whose top is the best of them, so most ticks cost a compare.
  const auto keep = static_cast<std::size_t>(std::max(0, options_.worst_ticks));
  if (keep == 0) return;
  if (s.worst.size() < keep) {
    s.worst.push_back(breakdown(team, t));
    std::push_heap(s.worst.begin(), s.worst.end(), slower);
  } else if (us(t.total_ns) > s.worst.front().total_us) {
    std::pop_heap(s.worst.begin(), s.worst.end(), slower);
    s.worst.back() = breakdown(team, t);
    std::push_heap(s.worst.begin(), s.worst.end(), slower);
  }
}

TimingAnalysis TimingAnalysisBuilder::finish() {
  TimingAnalysis out;
  out.budget_us = static_cast<double>(budget_ns_) / 1000.0;
  for (auto& [order, s] : teams_) {
    auto part = [&](std::string name, std::vector<double> v) {
      out.parts.push_back({s.team, std::move(name), summarise(std::move(v))});
    };
    part("world", s.world_us);
    part("coach", s.coach_us);
    for (auto& [id, v] : s.tree_us) part(fmt::format("tree.robot{}", id), v);
    part("rrt_call", s.rrt_call_us);
    part("rrt_tick", s.rrt_tick_us);
    for (auto& [id, v] : s.robot_control_us) part(fmt::format("control.robot{}", id), v);
    part("control", s.control_us);
    part("tick", s.total_us);

    std::sort(s.worst.begin(), s.worst.end(), slower);
    out.worst.insert(out.worst.end(), s.worst.begin(), s.worst.end());
    out.ticks.push_back({s.team, std::move(s.frames), std::move(s.total_us)});
  }
  std::stable_sort(over_budget_.begin(), over_budget_.end(), [](const auto& a, const auto& b) {
    if (a.frame != b.frame) return a.frame < b.frame;
    return team_order(a.team) < team_order(b.team);
  });
  out.over_budget = std::move(over_budget_);
  return out;
}

namespace {

Table breakdown_table(std::string name, std::string description,
                      const std::vector<TickBreakdown>& ticks) {
  int max_robot = -1;
  for (const auto& b : ticks)
    for (const auto& r : b.robots) max_robot = std::max(max_robot, r.robot_id);
  Table t{std::move(name),
          std::move(description),
          {"frame", "time_s", "team", "total_us", "world_us", "coach_us", "trees_us", "rrt_us",
           "rrt_calls", "control_us", "other_us"},
          {}};
  for (int r = 0; r <= max_robot; ++r) {
    t.columns.push_back(fmt::format("tree_robot{}_us", r));
    t.columns.push_back(fmt::format("rrt_robot{}_us", r));
    t.columns.push_back(fmt::format("rrt_calls_robot{}", r));
  }
  for (const auto& b : ticks) {
    double trees = 0, rrt = 0, control = 0;
    std::int64_t calls = 0;
    for (const auto& r : b.robots) {
      trees += r.tree_us;
      rrt += r.rrt_us;
      calls += r.rrt_calls;
      control += r.control_us;
    }
    std::vector<Cell> row{int_cell(b.frame),     real_cell(b.time_s),   team_cell(b.team),
                          real_cell(b.total_us), real_cell(b.world_us), real_cell(b.coach_us),
                          real_cell(trees),      real_cell(rrt),        int_cell(calls),
                          real_cell(control),    real_cell(b.other_us)};
    for (int id = 0; id <= max_robot; ++id) {
      auto r = std::find_if(b.robots.begin(), b.robots.end(),
                            [id](const RobotTiming& x) { return x.robot_id == id; });
      const bool has = r != b.robots.end();
      row.push_back(has ? real_cell(r->tree_us) : Cell{});
      row.push_back(has ? real_cell(r->rrt_us) : Cell{});
      row.push_back(has ? int_cell(r->rrt_calls) : Cell{});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

std::vector<Table> tables(const TimingAnalysis& timing) {
  std::vector<Table> out;
  Table parts{"timing_parts",
              "Duration of each part of a team tick: median, p90, p99 (nearest rank) and max",
              {"team", "part", "samples", "median_us", "p90_us", "p99_us", "max_us", "mean_us",
               "budget_us"},
              {}};
  for (const auto& p : timing.parts)
    parts.rows.push_back(
        {team_cell(p.team), text_cell(p.part), int_cell(static_cast<std::int64_t>(p.us.count)),
         stat_cell(p.us, p.us.median), stat_cell(p.us, p.us.p90), stat_cell(p.us, p.us.p99),
         stat_cell(p.us, p.us.max), stat_cell(p.us, p.us.mean), real_cell(timing.budget_us)});
  out.push_back(std::move(parts));
  out.push_back(breakdown_table(
      "timing_over_budget",
      fmt::format("Every team tick longer than the {} ms budget, with its breakdown",
                  timing.budget_us / 1000.0),
      timing.over_budget));
  out.push_back(breakdown_table("timing_worst_ticks",
                                "The slowest team ticks of each team, worst first, with their "
                                "breakdown",
                                timing.worst));
  Table ticks{"timing_ticks",
              "Duration of every team tick (for the histogram)",
              {"team", "frame", "total_us"},
              {}};
  for (const auto& t : timing.ticks)
    for (std::size_t i = 0; i < t.frames.size(); ++i)
      ticks.rows.push_back({team_cell(t.team), int_cell(t.frames[i]), real_cell(t.total_us[i])});
  out.push_back(std::move(ticks));
  return out;
}

}  // namespace vsss::analysis

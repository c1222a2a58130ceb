#include "analysis/role_analysis.h"

#include <fmt/format.h>

#include <algorithm>

#include "analysis/role_analysis_builder.h"
#include "analysis/table_cells.h"
#include "analysis/team_order.h"

namespace vsss::analysis {

RoleAnalysisBuilder::RoleAnalysisBuilder(const AnalysisOptions& options, double frame_period_s)
    : options_(options), period_s_(frame_period_s) {}

void RoleAnalysisBuilder::add(TeamColor team, const TickTrace& trace) {
  const int order = team_order(team);
  TeamState& t = teams_[order];
  if (!t.any) t.first_s = trace.time_s;
  t.any = true;
  t.last_s = trace.time_s;

  bool changed = false;
  for (const RoleSwitch& s : trace.switches) {
    RoleSwitchRecord r;
    r.frame = trace.frame_number;
    r.time_s = trace.time_s;
    r.team = team;
    r.robot_id = s.robot_id;
    r.from = s.from;
    r.to = s.to;
    r.reason = s.reason;
    r.costs = s.costs;
    r.initial = s.from == s.to;
    changed = changed || !r.initial;
    switches_.push_back(std::move(r));
  }
  if (changed) ++t.switch_ticks;

  for (const RobotTrace& robot : trace.robots) {
    const RobotKey key{order, robot.robot_id};
    auto it = trackers_.try_emplace(key, period_s_).first;
    it->second.add(trace.frame_number, trace.time_s, robot.role, intervals_[key]);
  }
}

RoleAnalysis RoleAnalysisBuilder::finish() {
  RoleAnalysis out;
  for (auto& [key, tracker] : trackers_) tracker.finish(intervals_[key]);

  std::stable_sort(switches_.begin(), switches_.end(), [](const auto& a, const auto& b) {
    if (a.frame != b.frame) return a.frame < b.frame;
    return team_order(a.team) < team_order(b.team);
  });

  // Flicker: the robot's next switch puts it back where it was, soon enough.
  std::map<RobotKey, std::size_t> previous;  // index of the robot's last real switch
  for (std::size_t i = 0; i < switches_.size(); ++i) {
    RoleSwitchRecord& s = switches_[i];
    if (s.initial) continue;
    const RobotKey key{team_order(s.team), s.robot_id};
    if (auto it = previous.find(key); it != previous.end()) {
      RoleSwitchRecord& p = switches_[it->second];
      const double dt = s.time_s - p.time_s;
      if (s.from == p.to && s.to == p.from && dt <= options_.flicker_window_s + 1e-9) {
        p.flicker = true;
        out.flickers.push_back(
            {s.team, s.robot_id, p.from, p.to, p.frame, s.frame, p.time_s, s.time_s, dt});
      }
    }
    previous[key] = i;
  }

  for (const auto& [key, list] : intervals_) {
    std::vector<RoleTime> times(kRoleCount);
    for (int r = 0; r < kRoleCount; ++r) {
      times[r].team = team_of_order(key.first);
      times[r].robot_id = key.second;
      times[r].role = static_cast<Role>(r);
    }
    for (const auto& iv : list) {
      RoleInterval ri{team_of_order(key.first),
                      key.second,
                      iv.key,
                      iv.first_frame,
                      iv.last_frame,
                      iv.start_s,
                      iv.end_s,
                      iv.started_by_change && iv.ended_by_change};
      out.intervals.push_back(ri);
      RoleTime& rt = times[static_cast<int>(iv.key)];
      ++rt.intervals;
      rt.total_s += ri.duration_s();
      if (ri.complete) ++rt.complete_intervals;
    }
    // Longest and shortest over complete intervals when there are any: a truncated one says
    // only how long the match (or the log) lasted around it.
    for (RoleTime& rt : times) {
      bool first = true;
      for (const auto& iv : list) {
        if (iv.key != rt.role) continue;
        const bool complete = iv.started_by_change && iv.ended_by_change;
        if (rt.complete_intervals > 0 && !complete) continue;
        const double d = iv.end_s - iv.start_s;
        rt.longest_s = first ? d : std::max(rt.longest_s, d);
        rt.shortest_s = first ? d : std::min(rt.shortest_s, d);
        first = false;
      }
      out.time_in_role.push_back(rt);
    }
  }

  for (const auto& [order, t] : teams_) {
    TeamSwitchRate rate;
    rate.team = team_of_order(order);
    rate.switch_ticks = t.switch_ticks;
    for (const auto& s : switches_)
      if (s.team == rate.team && !s.initial) {
        ++rate.switches;
        if (s.flicker) ++rate.flickers;
      }
    rate.traced_s = t.last_s - t.first_s + period_s_;
    if (rate.traced_s > 0) {
      rate.switches_per_min = rate.switches * 60.0 / rate.traced_s;
      rate.switch_ticks_per_min = rate.switch_ticks * 60.0 / rate.traced_s;
    }
    out.rates.push_back(rate);
  }
  out.switches = std::move(switches_);
  return out;
}

std::vector<Table> tables(const RoleAnalysis& roles) {
  std::vector<Table> out;

  // The costs of every robot, a pair of columns per robot id seen in any switch.
  int max_robot = -1;
  for (const auto& s : roles.switches)
    for (const auto& c : s.costs) max_robot = std::max(max_robot, c.robot_id);
  Table sw{"role_switches",
           "Every role switch the coach made, with its reason and the costs of every robot",
           {"frame", "time_s", "team", "robot", "from", "to", "initial", "flicker", "reason"},
           {}};
  for (int r = 0; r <= max_robot; ++r) {
    sw.columns.push_back(fmt::format("robot{}_to_ball_s", r));
    sw.columns.push_back(fmt::format("robot{}_to_own_goal_m", r));
  }
  for (const auto& s : roles.switches) {
    std::vector<Cell> row{int_cell(s.frame),    real_cell(s.time_s),  team_cell(s.team),
                          int_cell(s.robot_id), role_cell(s.from),    role_cell(s.to),
                          bool_cell(s.initial), bool_cell(s.flicker), text_cell(s.reason)};
    for (int r = 0; r <= max_robot; ++r) {
      auto c = std::find_if(s.costs.begin(), s.costs.end(),
                            [r](const RoleCosts& k) { return k.robot_id == r; });
      row.push_back(c == s.costs.end() ? Cell{} : real_cell(c->to_ball_s));
      row.push_back(c == s.costs.end() ? Cell{} : real_cell(c->to_own_goal_m));
    }
    sw.rows.push_back(std::move(row));
  }
  out.push_back(std::move(sw));

  Table rates{"role_switch_rates",
              "Role switches per team: how many and how often (initial assignments excluded)",
              {"team", "switches", "switch_ticks", "flickers", "traced_s", "switches_per_min",
               "switch_ticks_per_min"},
              {}};
  for (const auto& r : roles.rates)
    rates.rows.push_back({team_cell(r.team), int_cell(r.switches), int_cell(r.switch_ticks),
                          int_cell(r.flickers), real_cell(r.traced_s),
                          real_cell(r.switches_per_min), real_cell(r.switch_ticks_per_min)});
  out.push_back(std::move(rates));

  Table fl{"role_flickers",
           "Role switches undone within the flicker window: the robot went back to its old role",
           {"team", "robot", "left", "taken", "switch_frame", "undo_frame", "switch_time_s",
            "undo_time_s", "duration_s"},
           {}};
  for (const auto& f : roles.flickers)
    fl.rows.push_back({team_cell(f.team), int_cell(f.robot_id), role_cell(f.left),
                       role_cell(f.taken), int_cell(f.switch_frame), int_cell(f.undo_frame),
                       real_cell(f.switch_time_s), real_cell(f.undo_time_s),
                       real_cell(f.duration_s)});
  out.push_back(std::move(fl));

  Table iv{"role_intervals",
           "The role of each robot over time, one row per stretch of consecutive traced ticks",
           {"team", "robot", "role", "first_frame", "last_frame", "start_s", "end_s", "duration_s",
            "complete"},
           {}};
  for (const auto& i : roles.intervals)
    iv.rows.push_back({team_cell(i.team), int_cell(i.robot_id), role_cell(i.role),
                       int_cell(i.first_frame), int_cell(i.last_frame), real_cell(i.start_s),
                       real_cell(i.end_s), real_cell(i.duration_s()), bool_cell(i.complete)});
  out.push_back(std::move(iv));

  Table rt{"role_time",
           "Time each robot spent in each role, and its longest and shortest stretch in it",
           {"team", "robot", "role", "intervals", "complete_intervals", "total_s", "longest_s",
            "shortest_s"},
           {}};
  for (const auto& t : roles.time_in_role)
    rt.rows.push_back({team_cell(t.team), int_cell(t.robot_id), role_cell(t.role),
                       int_cell(t.intervals), int_cell(t.complete_intervals), real_cell(t.total_s),
                       t.intervals ? real_cell(t.longest_s) : Cell{},
                       t.intervals ? real_cell(t.shortest_s) : Cell{}});
  out.push_back(std::move(rt));
  return out;
}

}  // namespace vsss::analysis

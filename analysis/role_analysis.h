// Role swaps: every switch the coach made and why, how often, how long each robot kept each
// role, the switches undone at once (flicker), and the role of each robot over time.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/table.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"

namespace vsss::analysis {

struct RoleSwitchRecord {
  std::int64_t frame = 0;
  double time_s = 0.0;
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  Role from = Role::Assistant;
  Role to = Role::Assistant;
  std::string reason;
  std::vector<RoleCosts> costs;  // every robot's, as the coach weighed them
  // from == to: the coach's first assignment, listed but not counted as a switch.
  bool initial = false;
  // Undone within AnalysisOptions::flicker_window_s (the robot switched back to `from`).
  bool flicker = false;
};

// A switch and the switch that undid it.
struct RoleFlicker {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  Role left = Role::Assistant;   // the role the robot left, then took back
  Role taken = Role::Assistant;  // the role it held for duration_s
  std::int64_t switch_frame = 0, undo_frame = 0;
  double switch_time_s = 0.0, undo_time_s = 0.0;
  double duration_s = 0.0;  // undo_time_s - switch_time_s
};

// A robot's role over consecutive traced ticks. end_s is the time of the tick that ended the
// interval (a switch) or, at a gap in the traces and at the end, the last tick's time plus one
// frame period, so that intervals tile the traced time.
struct RoleInterval {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  Role role = Role::Assistant;
  std::int64_t first_frame = 0, last_frame = 0;  // inclusive
  double start_s = 0.0, end_s = 0.0;
  // Bounded by a switch at both ends; false for the first interval, the last one and those cut
  // by a gap in the traces, whose true length is unknown.
  bool complete = false;
  double duration_s() const { return end_s - start_s; }
};

// How long one robot kept one role. Longest and shortest are over the complete intervals, or
// over all of them when none is complete; 0 when the robot never had the role.
struct RoleTime {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  Role role = Role::Assistant;
  int intervals = 0;
  int complete_intervals = 0;
  double total_s = 0.0;
  double longest_s = 0.0;
  double shortest_s = 0.0;
};

struct TeamSwitchRate {
  TeamColor team = TeamColor::None;
  int switches = 0;      // robots changing role, initial assignments excluded
  int switch_ticks = 0;  // ticks with at least one switch (a swap of two robots is one)
  int flickers = 0;
  double traced_s = 0.0;  // first traced tick to last, plus one frame period
  double switches_per_min = 0.0;
  double switch_ticks_per_min = 0.0;
};

struct RoleAnalysis {
  std::vector<RoleSwitchRecord> switches;  // in frame order, teams interleaved
  std::vector<RoleFlicker> flickers;       // in frame order
  std::vector<RoleInterval> intervals;     // by team (yellow first), robot, then time
  std::vector<RoleTime> time_in_role;      // by team, robot, role
  std::vector<TeamSwitchRate> rates;       // one per traced team, yellow first
};

// role_switches, role_switch_rates, role_flickers, role_intervals, role_time.
std::vector<Table> tables(const RoleAnalysis& roles);

}  // namespace vsss::analysis

// The timing budget: how long each part of a team tick took (world model, coach, each robot's
// tree, each RRT call, control, the whole tick), the ticks over budget with their breakdown, the
// slowest ticks, and every tick's total for a histogram.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/table.h"
#include "core/trace/timing_summary.h"
#include "core/world/frame.h"

namespace vsss::analysis {

// Parts, by name:
//   "world", "coach", "tick" (the whole team tick),
//   "tree.robot<N>" (robot N's tree tick, its RRT calls included),
//   "control.robot<N>", "control" (all robots' control in one tick),
//   "rrt_call" (each RRT call on its own), "rrt_tick" (all RRT calls of one tick, ticks without
//   a call included as 0).
struct PartTiming {
  TeamColor team = TeamColor::None;
  std::string part;
  TimingSummary us;  // microseconds; count = samples
};

struct RobotTiming {
  int robot_id = 0;
  double tree_us = 0.0;  // RRT calls included
  double rrt_us = 0.0;
  int rrt_calls = 0;
  double control_us = 0.0;
};

struct TickBreakdown {
  std::int64_t frame = 0;
  double time_s = 0.0;
  TeamColor team = TeamColor::None;
  double total_us = 0.0;
  double world_us = 0.0;
  double coach_us = 0.0;
  std::vector<RobotTiming> robots;  // in robot id order
  // total - world - coach - every tree - every control: the team's own bookkeeping.
  double other_us = 0.0;
};

// Every traced tick of one team, in frame order.
struct TeamTickTimes {
  TeamColor team = TeamColor::None;
  std::vector<std::int64_t> frames;
  std::vector<double> total_us;
};

struct TimingAnalysis {
  double budget_us = 0.0;
  std::vector<PartTiming> parts;           // by team (yellow first), then part as listed above
  std::vector<TickBreakdown> over_budget;  // every tick with total > budget, in frame order
  std::vector<TickBreakdown> worst;        // per team the slowest ticks, worst first
  std::vector<TeamTickTimes> ticks;        // one per traced team, yellow first
};

// timing_parts, timing_over_budget, timing_worst_ticks, timing_ticks.
std::vector<Table> tables(const TimingAnalysis& timing);

}  // namespace vsss::analysis

// Planning: the RRT calls of each team by purpose (the behaviour that asked): how many, how many
// found a path, and the distributions of iterations, tree size, path length and duration.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/table.h"
#include "core/trace/timing_summary.h"
#include "core/world/frame.h"

namespace vsss::analysis {

inline constexpr const char* kAllPurposes = "(all)";

struct RrtPurposeStats {
  TeamColor team = TeamColor::None;
  std::string purpose;  // "RRTToBallAimingEnemyGoal", ..., or kAllPurposes for the team's total
  std::int64_t calls = 0;
  std::int64_t solved = 0;
  TimingSummary iterations;     // iterations the planner ran
  TimingSummary tree_vertices;  // vertices of the tree it grew
  TimingSummary path_length_m;  // solved calls only: the returned path's polyline length
  TimingSummary duration_us;
};

struct PlanningAnalysis {
  std::vector<RrtPurposeStats> purposes;  // by team (yellow first); purposes by name, then (all)
};

// planning_rrt.
std::vector<Table> tables(const PlanningAnalysis& planning);

}  // namespace vsss::analysis

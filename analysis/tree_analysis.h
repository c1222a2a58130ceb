// Behaviour trees: for every node of every role's tree, how often it was ticked and with what
// result, how long it took; and which leaf each robot was executing over time.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/table.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"

namespace vsss::analysis {

// One node of the tree of `role` (node ids are the tree's depth-first ids,
// core/bt/tree_definition.h). type, name and path come from the recorded configuration and are
// empty when the log has none, or the id is outside the recorded tree.
struct NodeStats {
  TeamColor team = TeamColor::None;
  Role role = Role::Assistant;
  std::uint16_t node_id = 0;
  std::string type;  // "Selector", "GoalCenter", ...
  std::string name;
  std::string path;   // "MainTree/Selector/Sequence[1]/GoalCenter"
  bool leaf = false;  // an action or a condition
  std::int64_t ticks = 0;
  std::int64_t successes = 0;
  std::int64_t failures = 0;
  std::int64_t running = 0;
  std::int64_t halted = 0;  // times it was halted while RUNNING, because no longer ticked
  double total_us = 0.0;    // its own ticks, children included
  double worst_us = 0.0;
};

// The leaf a robot was executing over consecutive traced ticks. In each tick, the executing leaf
// is the last leaf (action or condition of the recorded tree) ticked that returned RUNNING; if
// none returned RUNNING, the last leaf ticked that returned SUCCESS; otherwise none (node_id
// -1: the tree failed, or the robot was lost). A new interval starts when the leaf or the role
// changes; start_s/end_s tile time as RoleInterval's do.
struct LeafInterval {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  Role role = Role::Assistant;
  int node_id = -1;
  std::string name;                              // the leaf's type ("GoalCenter"), "" for none
  bt::Status status = bt::Status::Failure;       // RUNNING or SUCCESS, as chosen above
  std::int64_t first_frame = 0, last_frame = 0;  // inclusive
  double start_s = 0.0, end_s = 0.0;
  double duration_s() const { return end_s - start_s; }
};

struct TreeAnalysis {
  std::vector<NodeStats> nodes;  // by team (yellow first), role, node id; ticked nodes and, when
                                 // the tree is known, every node of it (never-ticked ones at 0)
  std::vector<LeafInterval> leaves;  // by team, robot, then time
  // Traces of a team without a recorded configuration: leaves cannot be told from composites,
  // so no leaf intervals exist for them.
  bool trees_known = true;
};

// tree_nodes, tree_leaf_intervals.
std::vector<Table> tables(const TreeAnalysis& trees);

}  // namespace vsss::analysis

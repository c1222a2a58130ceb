// Private to analysis/: accumulates TreeAnalysis from each team's traces, in frame order. The
// recorded trees name the nodes and tell leaves from composites.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "analysis/analysis_options.h"
#include "analysis/interval_tracker.h"
#include "analysis/tree_analysis.h"
#include "core/bt/tree_definition.h"

namespace vsss::analysis {

using RoleTrees = std::array<std::shared_ptr<const bt::TreeDefinition>, kRoleCount>;

class TreeAnalysisBuilder {
 public:
  explicit TreeAnalysisBuilder(double frame_period_s);
  // Before the team's first trace; a team without it has unnamed nodes and no leaf intervals.
  void set_trees(TeamColor team, RoleTrees trees);
  void add(TeamColor team, const TickTrace& trace);
  TreeAnalysis finish();

 private:
  // (role, node id) is the leaf key: the same node id means another node in another role.
  struct LeafKey {
    Role role = Role::Assistant;
    int node_id = -1;
    bt::Status status = bt::Status::Failure;
    bool operator==(const LeafKey&) const = default;
  };
  struct TeamState {
    TeamColor team = TeamColor::None;
    RoleTrees trees;
    bool known = false;
    std::array<std::vector<NodeStats>, kRoleCount> nodes;  // by role, then node id
  };
  using RobotKey = std::pair<int, int>;  // (team order, robot id)

  NodeStats& stats(TeamState& t, Role role, std::uint16_t id);

  double period_s_;
  std::map<int, TeamState> teams_;  // by team order
  std::map<RobotKey, IntervalTracker<LeafKey>> trackers_;
  std::map<RobotKey, std::vector<TrackedInterval<LeafKey>>> leaves_;
  bool any_unknown_ = false;
};

}  // namespace vsss::analysis

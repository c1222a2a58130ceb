#include "analysis/tree_analysis.h"

#include <algorithm>

#include "analysis/table_cells.h"
#include "analysis/team_order.h"
#include "analysis/tree_analysis_builder.h"
#include "core/bt/executing_leaf.h"

namespace vsss::analysis {

namespace {

bool is_leaf(bt::NodeKind k) {
  return k == bt::NodeKind::Action || k == bt::NodeKind::Condition;
}

}  // namespace

TreeAnalysisBuilder::TreeAnalysisBuilder(double frame_period_s) : period_s_(frame_period_s) {}

void TreeAnalysisBuilder::set_trees(TeamColor team, RoleTrees trees) {
  TeamState& t = teams_[team_order(team)];
  t.team = team;
  t.trees = std::move(trees);
  t.known = true;
  for (int r = 0; r < kRoleCount; ++r) {
    if (!t.trees[r]) continue;
    for (const bt::NodeDefinition& d : t.trees[r]->nodes) stats(t, static_cast<Role>(r), d.id);
  }
}

NodeStats& TreeAnalysisBuilder::stats(TeamState& t, Role role, std::uint16_t id) {
  auto& v = t.nodes[static_cast<int>(role)];
  if (id >= v.size()) {
    const std::size_t old = v.size();
    v.resize(id + 1u);
    for (std::size_t i = old; i < v.size(); ++i) {
      NodeStats& s = v[i];
      s.team = t.team;
      s.role = role;
      s.node_id = static_cast<std::uint16_t>(i);
      const auto& tree = t.trees[static_cast<int>(role)];
      if (tree && i < tree->nodes.size()) {
        const bt::NodeDefinition& d = tree->nodes[i];
        s.type = d.type;
        s.name = d.name;
        s.path = d.path;
        s.leaf = is_leaf(d.kind);
      }
    }
  }
  return v[id];
}

void TreeAnalysisBuilder::add(TeamColor team, const TickTrace& trace) {
  const int order = team_order(team);
  TeamState& t = teams_[order];
  t.team = team;
  if (!t.known) any_unknown_ = true;
  for (const RobotTrace& r : trace.robots) {
    for (const NodeTick& n : r.nodes) {
      NodeStats& s = stats(t, r.role, n.node_id);
      ++s.ticks;
      switch (n.status) {
        case bt::Status::Success: ++s.successes; break;
        case bt::Status::Failure: ++s.failures; break;
        case bt::Status::Running: ++s.running; break;
      }
      const double d_us = n.duration_ns / 1000.0;
      s.total_us += d_us;
      s.worst_us = std::max(s.worst_us, d_us);
    }
    for (std::uint16_t h : r.halted) ++stats(t, r.role, h).halted;
    if (!t.known) continue;
    // The executing leaf, as bt::executing_leaf defines it (tree_analysis.h).
    LeafKey key{r.role, -1, bt::Status::Failure};
    const auto& tree = t.trees[static_cast<int>(r.role)];
    if (r.present && tree)
      if (const auto leaf = bt::executing_leaf(*tree, r.nodes)) {
        const bool running = std::any_of(r.nodes.begin(), r.nodes.end(), [&](const NodeTick& n) {
          return n.node_id == *leaf && n.status == bt::Status::Running;
        });
        key = {r.role, *leaf, running ? bt::Status::Running : bt::Status::Success};
      }
    const RobotKey rk{order, r.robot_id};
    trackers_.try_emplace(rk, period_s_)
        .first->second.add(trace.frame_number, trace.time_s, key, leaves_[rk]);
  }
}

TreeAnalysis TreeAnalysisBuilder::finish() {
  TreeAnalysis out;
  out.trees_known = !any_unknown_;
  for (auto& [key, tracker] : trackers_) tracker.finish(leaves_[key]);
  for (auto& [order, t] : teams_)
    for (auto& role_nodes : t.nodes)
      for (NodeStats& s : role_nodes) out.nodes.push_back(std::move(s));
  for (const auto& [rk, list] : leaves_) {
    const TeamState& t = teams_[rk.first];
    for (const auto& iv : list) {
      LeafInterval li;
      li.team = team_of_order(rk.first);
      li.robot_id = rk.second;
      li.role = iv.key.role;
      li.node_id = iv.key.node_id;
      li.status = iv.key.status;
      const auto& tree = t.trees[static_cast<int>(iv.key.role)];
      if (tree && iv.key.node_id >= 0 &&
          static_cast<std::size_t>(iv.key.node_id) < tree->nodes.size())
        li.name = tree->nodes[iv.key.node_id].type;
      li.first_frame = iv.first_frame;
      li.last_frame = iv.last_frame;
      li.start_s = iv.start_s;
      li.end_s = iv.end_s;
      out.leaves.push_back(std::move(li));
    }
  }
  return out;
}

std::vector<Table> tables(const TreeAnalysis& trees) {
  std::vector<Table> out;
  Table nodes{"tree_nodes",
              "Every node of each role's behaviour tree: ticks, results and time (its children "
              "included)",
              {"team", "role", "node_id", "type", "name", "path", "leaf", "ticks", "successes",
               "failures", "running", "halted", "total_us", "mean_us", "worst_us"},
              {}};
  for (const auto& n : trees.nodes)
    nodes.rows.push_back({team_cell(n.team), role_cell(n.role), int_cell(n.node_id),
                          text_cell(n.type), text_cell(n.name), text_cell(n.path),
                          bool_cell(n.leaf), int_cell(n.ticks), int_cell(n.successes),
                          int_cell(n.failures), int_cell(n.running), int_cell(n.halted),
                          real_cell(n.total_us),
                          n.ticks ? real_cell(n.total_us / static_cast<double>(n.ticks)) : Cell{},
                          real_cell(n.worst_us)});
  out.push_back(std::move(nodes));

  Table leaves{"tree_leaf_intervals",
               "The leaf each robot was executing over time (last RUNNING leaf, else last "
               "SUCCESS leaf)",
               {"team", "robot", "role", "node_id", "leaf", "status", "first_frame", "last_frame",
                "start_s", "end_s", "duration_s"},
               {}};
  for (const auto& l : trees.leaves)
    leaves.rows.push_back({team_cell(l.team), int_cell(l.robot_id), role_cell(l.role),
                           int_cell(l.node_id), text_cell(l.name),
                           text_cell(l.node_id < 0 ? "" : std::string(bt::to_string(l.status))),
                           int_cell(l.first_frame), int_cell(l.last_frame), real_cell(l.start_s),
                           real_cell(l.end_s), real_cell(l.duration_s())});
  out.push_back(std::move(leaves));
  return out;
}

}  // namespace vsss::analysis

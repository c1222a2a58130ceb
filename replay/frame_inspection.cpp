#include "replay/frame_inspection.h"

#include <fmt/core.h>

#include <chrono>

#include "core/bt/executing_leaf.h"
#include "replay/reexecution.h"

namespace vsss::replay {

namespace {

// Whether some RRT call of the robots asked for grew a tree (a call whose start saw its goal
// grew none: nothing to regenerate, and no reason to re-execute the match for it).
bool needs_trees(const TickTrace& t, int robot) {
  for (const RobotTrace& r : t.robots)
    if (robot < 0 || r.robot_id == robot)
      for (const RrtCall& call : r.rrt_calls)
        if (call.tree_vertices > 0) return true;
  return false;
}

const RobotTrace* robot_in(const std::optional<TickTrace>& t, int id) {
  if (t)
    for (const RobotTrace& r : t->robots)
      if (r.robot_id == id) return &r;
  return nullptr;
}

RobotInspection inspect_robot(const RobotTrace& r, std::shared_ptr<const bt::TreeDefinition> tree,
                              const RobotTrace* regenerated, bool regeneration_ran,
                              const InspectionRequest& request, bool strategy, bool& trees_match) {
  RobotInspection ri;
  ri.trace = r;
  ri.tree = tree;
  std::vector<bool> ticked(tree ? tree->size() : 0, false);
  for (const NodeTick& n : r.nodes) {
    NodeInspection ni{n, ""};
    if (tree && n.node_id < tree->size()) {
      ni.path = tree->nodes[n.node_id].path;
      ticked[n.node_id] = true;
    }
    ri.nodes.push_back(std::move(ni));
  }
  for (std::size_t k = 0; k < ticked.size(); ++k)
    if (!ticked[k]) ri.not_ticked.push_back(static_cast<std::uint16_t>(k));
  if (tree)
    if (const auto id = bt::executing_leaf(*tree, r.nodes)) {
      ri.executing_leaf = tree->nodes[*id].name;
      ri.executing_leaf_id = *id;
    }
  for (std::size_t c = 0; c < r.rrt_calls.size(); ++c) {
    RrtInspection rrt{r.rrt_calls[c], std::nullopt, false};
    if (request.regenerate_trees && strategy) {
      if (regenerated && c < regenerated->rrt_calls.size()) {
        rrt.regenerated = regenerated->rrt_calls[c];
      } else if (!regeneration_ran && rrt.recorded.tree_vertices == 0 &&
                 rrt.recorded.tree_edges == 0) {
        rrt.regenerated = RrtCall{};  // grew no tree: its regeneration is the empty one
      } else {
        rrt.regeneration_missing = true;
      }
      trees_match = trees_match && rrt.matches_recorded();
    }
    ri.rrt.push_back(std::move(rrt));
  }
  return ri;
}

}  // namespace

FrameInspector::FrameInspector(const MatchLogReader& log) : log_(log) {
  for (TeamColor c : strategy_teams(log.metadata())) {
    try {
      configs_[c] = recorded_config(log.metadata(), c);
    } catch (const std::exception&) {
      // A configuration that no longer loads: its nodes are shown without names, and asking for
      // its RRT trees reports why it does not load.
    }
  }
}

std::shared_ptr<const TeamConfig> FrameInspector::config(TeamColor team) const {
  const auto it = configs_.find(team);
  return it == configs_.end() ? nullptr : it->second;
}

FrameInspection FrameInspector::inspect(std::int64_t frame, const InspectionRequest& r) const {
  const auto f = log_.frame(frame);
  if (!f) throw std::runtime_error(fmt::format("the log holds no frame {}", frame));
  FrameInspection fi;
  fi.frame = frame;
  fi.time_s = f->time_s;
  fi.ball = f->ball;
  fi.yellow = f->yellow;
  fi.blue = f->blue;
  fi.referee = log_.referee_at(frame);
  fi.budget_ns = r.budget_ns;
  for (const MatchEvent& e : log_.events())
    if (e.frame == frame) fi.events.push_back(e);
  std::vector<TeamColor> teams = r.teams;
  if (teams.empty())
    for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
      if (log_.trace(c, frame)) teams.push_back(c);
  for (TeamColor c : teams) fi.teams.push_back(inspect_team(c, frame, r, fi.trees_match));
  return fi;
}

TeamInspection FrameInspector::inspect_team(TeamColor color, std::int64_t frame,
                                            const InspectionRequest& r, bool& trees_match) const {
  TeamInspection ti;
  ti.color = color;
  auto recorded = log_.trace(color, frame);
  if (!recorded) {
    ti.has_trace = false;
    return ti;
  }
  const TeamInfo* info = find_team(log_.metadata(), color);
  ti.kind = info ? info->kind.name() : "";
  ti.runs_strategy = info && info->runs_strategy();
  std::shared_ptr<const TeamConfig> config = this->config(color);
  if (ti.runs_strategy && !config && r.regenerate_trees)
    config = recorded_config(log_.metadata(), color);  // throws why it does not load

  // The RRT trees are not stored: re-execute, only when some call of the robots shown grew one.
  std::optional<TickTrace> regenerated;
  if (ti.runs_strategy && r.regenerate_trees && needs_trees(*recorded, r.robot)) {
    const auto t0 = std::chrono::steady_clock::now();
    SteppingClock clock;  // re-executed durations are not reported; the recorded ones are
    if (auto regen = regenerate_at(log_.path(), color, frame, clock)) {
      regenerated = std::move(regen->trace);
      ti.regenerated = Regenerated{regen->from_frame, regen->warm, 0.0};
    }
    if (ti.regenerated)
      ti.regenerated->wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  for (const RobotTrace& robot : recorded->robots) {
    if (r.robot >= 0 && robot.robot_id != r.robot) continue;
    auto tree = config ? config->trees[static_cast<int>(robot.role)] : nullptr;
    ti.robots.push_back(inspect_robot(robot, tree, robot_in(regenerated, robot.robot_id),
                                      regenerated.has_value(), r, ti.runs_strategy, trees_match));
  }
  ti.trace = std::move(*recorded);
  return ti;
}

}  // namespace vsss::replay

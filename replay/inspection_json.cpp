#include "replay/inspection_json.h"

#include <nlohmann/json.hpp>

#include "core/clock/clock.h"

namespace vsss::replay {

namespace {

using nlohmann::ordered_json;

ordered_json vec(Vec2 v) {
  return ordered_json::array({v.x, v.y});
}

ordered_json referee_json(const RefereeCommand& c) {
  return {{"foul", std::string(to_string(c.foul))},
          {"team", to_string(c.team)},
          {"quadrant", static_cast<int>(c.quadrant)},
          {"half", std::string(to_string(c.half))}};
}

ordered_json tree_json(const RrtInspection& r) {
  if (!r.regenerated) return nullptr;
  ordered_json j{{"vertices", r.regenerated->tree_vertex_m.size()},
                 {"edges", r.regenerated->tree_edge.size()},
                 {"matches_recorded", r.matches_recorded()},
                 {"vertex_m", ordered_json::array()},
                 {"edge", ordered_json::array()}};
  for (Vec2 p : r.regenerated->tree_vertex_m) j["vertex_m"].push_back(vec(p));
  for (const RrtEdge& e : r.regenerated->tree_edge) j["edge"].push_back({e.from, e.to});
  return j;
}

ordered_json rrt_json(const RrtInspection& r) {
  const RrtCall& c = r.recorded;
  ordered_json j{{"purpose", c.purpose},
                 {"start_m", vec(c.start_m)},
                 {"goal_m", vec(c.goal_m)},
                 {"start_used_m", vec(c.start_used_m)},
                 {"goal_used_m", vec(c.goal_used_m)},
                 {"seed", c.seed},
                 {"iterations", c.iterations},
                 {"max_iterations", c.max_iterations},
                 {"solved", c.solved},
                 {"tree_vertices", c.tree_vertices},
                 {"tree_edges", c.tree_edges},
                 {"path_m", ordered_json::array()},
                 {"duration_ms", ns_to_ms(c.duration_ns)}};
  for (Vec2 p : c.path_m) j["path_m"].push_back(vec(p));
  j["regenerated_tree"] = tree_json(r);
  return j;
}

ordered_json robot_json(const RobotInspection& ri) {
  const RobotTrace& r = ri.trace;
  ordered_json j{
      {"robot", r.robot_id},
      {"role", to_string(r.role)},
      {"present", r.present},
      {"root_status", std::string(bt::to_string(r.root_status))},
      {"nodes", ordered_json::array()},
      {"halted", r.halted},
      {"target_m", vec(r.target_m)},
      {"command", {{"left_radps", r.command.left_radps}, {"right_radps", r.command.right_radps}}},
      {"timing_ms", {{"tree", ns_to_ms(r.tree_ns)}, {"control", ns_to_ms(r.control_ns)}}}};
  for (const NodeInspection& n : ri.nodes) {
    ordered_json nj{{"id", n.tick.node_id},
                    {"status", std::string(bt::to_string(n.tick.status))},
                    {"duration_ns", n.tick.duration_ns}};
    if (!n.path.empty()) nj["path"] = n.path;
    j["nodes"].push_back(nj);
  }
  j["not_ticked"] = ri.not_ticked;
  j["executing_leaf"] =
      ri.executing_leaf ? ordered_json(*ri.executing_leaf) : ordered_json(nullptr);
  j["executing_leaf_id"] =
      ri.executing_leaf_id ? ordered_json(*ri.executing_leaf_id) : ordered_json(nullptr);
  j["rrt_calls"] = ordered_json::array();
  for (const RrtInspection& c : ri.rrt) j["rrt_calls"].push_back(rrt_json(c));
  return j;
}

ordered_json switch_json(const RoleSwitch& s) {
  ordered_json j{{"robot", s.robot_id},
                 {"from", to_string(s.from)},
                 {"to", to_string(s.to)},
                 {"reason", s.reason},
                 {"costs", ordered_json::array()}};
  for (const RoleCosts& c : s.costs)
    j["costs"].push_back(
        {{"robot", c.robot_id}, {"to_ball_s", c.to_ball_s}, {"to_own_goal_m", c.to_own_goal_m}});
  return j;
}

ordered_json team_json(const TeamInspection& t, std::int64_t budget_ns) {
  const TickTrace& tr = t.trace;
  ordered_json j;
  j["color"] = to_string(t.color);
  j["kind"] = t.kind;
  j["timing_ms"] = {{"world", ns_to_ms(tr.world_ns)},
                    {"coach", ns_to_ms(tr.coach_ns)},
                    {"total", ns_to_ms(tr.total_ns)},
                    {"over_budget", t.over_budget(budget_ns)}};
  j["roles"] = ordered_json::array();
  for (const RobotTrace& r : tr.robots)
    j["roles"].push_back({{"robot", r.robot_id}, {"role", to_string(r.role)}});
  j["switches"] = ordered_json::array();
  for (const RoleSwitch& s : tr.switches) j["switches"].push_back(switch_json(s));
  if (t.regenerated) {
    j["regenerated_from_frame"] = t.regenerated->from_frame;
    j["warm_start"] = t.regenerated->warm;
  }
  j["robots"] = ordered_json::array();
  for (const RobotInspection& r : t.robots) j["robots"].push_back(robot_json(r));
  return j;
}

}  // namespace

std::string inspection_json(const FrameInspection& f, double wall_s) {
  ordered_json j;
  j["frame"] = f.frame;
  j["time_s"] = f.time_s;
  j["referee"] = referee_json(f.referee);
  j["budget_ms"] = ns_to_ms(f.budget_ns);
  // The frame as the camera gave it: the ball (null when not seen) and the events recorded at it.
  j["ball"] = f.ball.seen
                  ? ordered_json{{"position_m", vec(f.ball.position_m)},
                                 {"velocity_mps", f.ball.has_velocity ? vec(f.ball.velocity_mps)
                                                                      : ordered_json(nullptr)}}
                  : ordered_json(nullptr);
  // The robots the camera saw, by team: what a scene drawn from the frame must show.
  j["observed"] = ordered_json::object();
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    ordered_json robots = ordered_json::array();
    for (const RobotObservation& o : team == TeamColor::Yellow ? f.yellow : f.blue)
      if (o.seen)
        robots.push_back({{"robot", o.id},
                          {"position_m", vec(o.pose.position_m)},
                          {"heading_rad", o.pose.heading_rad}});
    j["observed"][to_string(team)] = std::move(robots);
  }
  j["events"] = ordered_json::array();
  for (const MatchEvent& e : f.events)
    j["events"].push_back({{"kind", e.kind},
                           {"team", to_string(e.team)},
                           {"robot", e.robot_id},
                           {"detail", e.detail},
                           {"reason", e.reason}});
  j["teams"] = ordered_json::array();
  for (const TeamInspection& t : f.teams)
    if (t.has_trace) j["teams"].push_back(team_json(t, f.budget_ns));
  j["trees_match"] = f.trees_match;
  j["wall_s"] = wall_s;
  return j.dump();
}

}  // namespace vsss::replay

#include "reports/field_scene_builder.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/planning/ball_prediction.h"
#include "core/world/team_frame.h"
#include "replay/recorded_sides.h"
#include "replay/reexecution.h"

namespace vsss::reports {

namespace {

char role_letter(Role r) {
  switch (r) {
    case Role::Goalkeeper: return 'G';
    case Role::Main: return 'M';
    case Role::Assistant: return 'A';
  }
  return '\0';
}

}  // namespace

struct FieldSceneBuilder::Positioning {
  std::shared_ptr<const DelaunayPositioning> samples;
  TeamSides sides;
};

FieldSceneBuilder::FieldSceneBuilder(const replay::MatchMetadata& meta) : field_(meta.field) {
  for (TeamColor team : replay::strategy_teams(meta)) {
    const auto config = replay::recorded_config(meta, team);
    if (!config->assistant_positions) continue;
    auto p = std::make_shared<Positioning>();
    p->samples = config->assistant_positions;
    p->sides = replay::recorded_sides(meta, team);
    positioning_.emplace(team, std::move(p));
  }
}

TriangulationMark FieldSceneBuilder::triangulation(TeamColor team, const Positioning& p, Half half,
                                                   const std::optional<Vec2>& ball_m) const {
  // The samples are in the team's frame, the field turned by pi for a team defending +x in
  // this frame's half (core/world/team_frame.h).
  const TeamFrame side = TeamFrame::defending_positive_x(p.sides.defends_positive_x(half));
  TriangulationMark mark;
  mark.team = team;
  for (const PositioningSample& s : p.samples->samples())
    mark.vertex_m.push_back(side.to_field(s.ball_m));
  mark.triangles = p.samples->triangles();
  if (!ball_m) return mark;
  const auto where = p.samples->locate(side.to_team(*ball_m));
  if (!where.inside_hull) return mark;
  std::array<int, 3> corners = where.sample;
  std::sort(corners.begin(), corners.end());
  for (std::size_t k = 0; k < mark.triangles.size(); ++k) {
    std::array<int, 3> t = mark.triangles[k];
    std::sort(t.begin(), t.end());
    if (t == corners) mark.ball_triangle = static_cast<int>(k);
  }
  return mark;
}

FieldScene FieldSceneBuilder::build(
    const Frame& frame, const Frame* previous,
    const std::vector<std::pair<TeamColor, const TickTrace*>>& traces, Half half,
    std::string caption) const {
  FieldScene scene;
  scene.field = field_;
  scene.caption = std::move(caption);
  if (frame.ball.seen) {
    scene.ball_m = frame.ball.position_m;
    std::optional<Vec2> velocity;
    if (frame.ball.has_velocity) {
      velocity = frame.ball.velocity_mps;
    } else if (previous && previous->ball.seen && frame.time_s > previous->time_s) {
      velocity =
          (frame.ball.position_m - previous->ball.position_m) / (frame.time_s - previous->time_s);
    }
    if (velocity) {
      // The strategy's own model: constant speed, straight, here with the wall bounces shown.
      scene.ball_prediction_horizon_s = kBallPredictionHorizonS;
      constexpr int kSamples = 48;
      // A ball predicted into a goal rolls on undeflected: the course ends at the goal's back.
      const double back_x_m = field_.half_length_m() + field_.goal_depth_m;
      for (int i = 0; i <= kSamples; ++i) {
        const Vec2 p = predict_ball(field_, frame.ball.position_m, *velocity,
                                    kBallPredictionHorizonS * i / kSamples, 0.0, true)
                           .position_m;
        if (std::abs(p.x) > back_x_m) break;
        scene.ball_prediction_m.push_back(p);
      }
    }
  }

  std::map<TeamColor, const TickTrace*> by_team(traces.begin(), traces.end());
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    const TickTrace* trace = by_team.count(team) ? by_team.at(team) : nullptr;
    for (const RobotObservation& o : frame.team(team)) {
      if (!o.seen) continue;
      RobotMark mark{team, o.id, o.pose, 0};
      if (trace)
        for (const RobotTrace& r : trace->robots)
          if (r.robot_id == o.id && r.present) mark.role = role_letter(r.role);
      scene.robots.push_back(mark);
    }
    if (!trace) continue;
    for (const RobotTrace& r : trace->robots) {
      if (!r.present) continue;
      for (std::size_t k = 0; k < r.rrt_calls.size(); ++k) {
        const RrtCall& c = r.rrt_calls[k];
        scene.plans.push_back({team, r.robot_id, c.path_m, k + 1 == r.rrt_calls.size(),
                               c.tree_vertex_m, c.tree_edge, static_cast<int>(k)});
      }
      scene.targets.push_back({team, r.robot_id, r.target_m});
    }
    const auto found = positioning_.find(team);
    if (found == positioning_.end()) continue;
    scene.triangulations.push_back(triangulation(team, *found->second, half, scene.ball_m));
  }
  return scene;
}

std::string frame_caption(const Frame& frame, const RefereeCommand& referee) {
  return fmt::format("t = {:.2f} s   frame {}   {}{}{}", frame.time_s, frame.number,
                     to_string(referee.foul), referee.team == TeamColor::None ? "" : " for ",
                     referee.team == TeamColor::None ? "" : to_string(referee.team));
}

std::vector<TrailMark> trails_of(const replay::MatchLogReader& log, std::int64_t from,
                                 std::int64_t to) {
  std::map<std::pair<TeamColor, int>, TrailMark> robots;
  TrailMark ball;
  for (std::int64_t n = from; n <= to; ++n) {
    const auto f = log.frame(n);
    if (!f) continue;
    for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
      for (const RobotObservation& r : f->team(team)) {
        if (!r.seen) continue;
        TrailMark& t = robots[{team, r.id}];
        t.team = team;
        t.id = r.id;
        t.time_s.push_back(f->time_s);
        t.position_m.push_back(r.pose.position_m);
      }
    if (f->ball.seen) {
      ball.time_s.push_back(f->time_s);
      ball.position_m.push_back(f->ball.position_m);
    }
  }
  std::vector<TrailMark> out;
  for (auto& [key, t] : robots) out.push_back(std::move(t));
  if (!ball.position_m.empty()) out.push_back(std::move(ball));
  return out;
}

}  // namespace vsss::reports

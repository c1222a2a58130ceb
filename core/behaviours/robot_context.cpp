#include "core/behaviours/robot_context.h"

namespace vsss {

void RobotContext::plan_and_follow(Vec2 goal_m, const char* purpose, const PathOptions& o) {
  const RobotState& me = self();
  MotionRequest m;
  m.kind = MotionRequest::Kind::FollowPath;
  m.final_heading_rad = o.final_heading_rad;
  m.speed_mps = o.speed_mps;
  if (rrt_calls >= settings->max_rrt_calls_per_robot || !planner) {
    // Over this tick's planning budget: head straight for the goal.
    m.kind = MotionRequest::Kind::GoTo;
    m.target_m = goal_m;
    motion = m;
    return;
  }
  PlanningProblem problem;
  problem.start_m = me.pose.position_m;
  problem.goal_m = goal_m;
  problem.clearance_m = settings->robot_clearance_m;
  for (const RobotState& r : world->allies)
    if (r.present && r.id != me.id)
      problem.circles.push_back({r.pose.position_m, settings->obstacle_radius_m});
  for (const RobotState& r : world->opponents)
    if (r.present) problem.circles.push_back({r.pose.position_m, settings->obstacle_radius_m});
  if (o.avoid_ball && world->ball.present)
    problem.circles.push_back({world->ball.position_m, settings->ball_obstacle_radius_m});
  if (o.avoid_own_goal_area) {
    const FieldGeometry& f = field();
    problem.boxes.push_back({{-f.half_length_m() - f.goal_depth_m, -f.goal_area_width_m / 2},
                             {-f.half_length_m() + f.goal_area_depth_m, f.goal_area_width_m / 2}});
  }
  RrtCall call;
  call.purpose = purpose;
  const std::uint64_t seed = rrt_seed(match_seed, world->frame, me.id, rrt_calls);
  const std::int64_t t0 = clock->now_ns();
  planner->plan(problem, seed, settings->keep_rrt_trees, call);
  call.duration_ns = clock->now_ns() - t0;
  ++rrt_calls;
  m.path_m = call.path_m;
  m.target_m = call.path_m.empty() ? goal_m : call.path_m.back();
  if (m.path_m.empty()) m.kind = MotionRequest::Kind::Stop;
  motion = m;
  if (trace) trace->rrt_calls.push_back(std::move(call));
}

}  // namespace vsss

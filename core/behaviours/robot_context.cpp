#include "core/behaviours/robot_context.h"

#include <algorithm>
#include <cmath>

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
  // Boxed in (robots round it, each grown by the clearance, and a wall): the planner found no way
  // out, and the path ends where the robot stands, so following it would only turn the robot on
  // the spot toward the final heading, which the robots and the wall hold still. Where the caller
  // asks, it waits instead, until the robots move and a way opens.
  constexpr double kWhereItStandsM = 0.02;
  if (o.wait_when_boxed_in && !call.solved && !call.path_m.empty() &&
      distance(call.path_m.back(), me.pose.position_m) < kWhereItStandsM)
    m = MotionRequest::stop();
  motion = m;
  if (trace) trace->rrt_calls.push_back(std::move(call));
}

void RobotContext::approach(Vec2 target_m, double approach_rad, double speed_mps,
                            const ApproachOptions& o) {
  const bool avoid_own_goal_area = o.avoid_own_goal_area;
  const RobotState& me = self();
  const FieldGeometry& f = field();
  const double hx = f.half_length_m();
  // Rules: a second defender in the own goal area with the ball in it is a penalty. The target
  // is kept out of the area grown by the keep-out margin (to the nearest point outside it), and
  // the area's nearest point is an obstacle to the field.
  const double area_x = -hx + f.goal_area_depth_m, area_y = f.goal_area_width_m / 2.0;
  const double keep_out = settings->own_goal_area_keep_out_m;
  if (avoid_own_goal_area && target_m.x < area_x + keep_out &&
      std::abs(target_m.y) < area_y + keep_out) {
    const double out_x = area_x + keep_out - target_m.x;
    const double out_y = area_y + keep_out - std::abs(target_m.y);
    if (out_x < out_y)
      target_m.x = area_x + keep_out;
    else
      target_m.y = std::copysign(area_y + keep_out, target_m.y == 0.0 ? 1.0 : target_m.y);
  }
  MotionRequest m = MotionRequest::approach(target_m, approach_rad, speed_mps);
  m.velocity_mps = me.velocity_mps;
  const Vec2 ball = world->ball.position_m;
  auto add = [&](const RobotState& r) {
    if (!r.present || distance(r.pose.position_m, ball) < settings->contest_radius_m) return;
    m.obstacles.push_back({r.pose.position_m, r.velocity_mps});
  };
  for (const RobotState& r : world->allies)
    if (r.id != me.id) add(r);
  for (const RobotState& r : world->opponents) add(r);
  if (o.avoid_ball && world->ball.present)
    m.obstacles.push_back({world->ball.position_m, world->ball.velocity_mps, f.ball_radius_m});
  const Vec2 p = me.pose.position_m;
  if (avoid_own_goal_area) {
    if (p.x > area_x || std::abs(p.y) > area_y)
      m.obstacles.push_back({{std::min(p.x, area_x), std::clamp(p.y, -area_y, area_y)}, {}});
    m.keep_out = KeepOutBox{{-hx - f.goal_depth_m, -area_y},
                            {area_x, area_y},
                            f.robot_size_m / 2.0 + settings->own_goal_area_exit_margin_m};
  }
  append_wall_obstacles(p, target_m, f, settings->wall_obstacle_m, m.obstacles);
  motion = std::move(m);
}

int RobotContext::opponents_near_ball(double radius_m) const {
  int near = 0;
  for (const RobotState& o : world->opponents)
    near += o.present && distance(o.pose.position_m, ball().position_m) < radius_m;
  return near;
}

}  // namespace vsss

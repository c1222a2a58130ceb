// What a behaviour leaf sees and does: the world in the team's frame, its robot, the team's
// planner and positioning, and this tick's outputs (the motion for control, the trace).
#pragma once
#include <cstdint>

#include "core/behaviours/progress_monitor.h"
#include "core/clock/clock.h"
#include "core/control/motion_request.h"
#include "core/planning/planning.h"
#include "core/positioning/positioning.h"
#include "core/trace/tick_trace.h"
#include "core/world/world_state.h"

namespace vsss {

// Team-wide numbers the behaviours share (leaf-specific numbers are leaf parameters).
struct BehaviourSettings {
  double robot_clearance_m = 0.04;       // the robot's radius for planning
  double obstacle_radius_m = 0.045;      // another robot's radius as an obstacle
  double ball_obstacle_radius_m = 0.03;  // keeps a path from hitting the ball from the wrong side
  int max_rrt_calls_per_robot = 3;       // per tick; a further request reuses the last path
  // Non-goalkeepers never aim into the own goal area grown by this (half the robot diagonal and
  // a margin); one found inside leaves to a point this much further out.
  double own_goal_area_keep_out_m = 0.08;
  double own_goal_area_exit_margin_m = 0.005;
  // Approaches steered by the univector field leave out the robots this near the ball (the
  // robot contests the ball instead of shying away from an opponent at it), and take a wall as
  // an obstacle unless the target is this near it (a ball at a wall is pushed along it).
  double contest_radius_m = 0.12;
  double wall_obstacle_m = 0.12;
  // The field leads to this far behind the ball, times how far the robot is from lined up
  // behind it (its centre is 0.059 m behind the ball when they touch): its last turn onto the
  // line ends before its body meets the ball. Lined up, it charges at the ball itself. Within
  // approach_slow_m it slows to approach_min_share of its speed unless lined up: circling the
  // ball at full speed it cannot turn tightly enough and meets it from the side.
  double contact_offset_m = 0.06;
  double wall_clearance_m = 0.0175;  // beyond the robot's half width: room to turn at a wall
  double approach_slow_m = 0.15;
  double approach_min_share = 0.4;
  double ball_avoid_angle_rad = 0.0;  // further off the line, the ball is an obstacle (0: never)
  ProgressSettings progress;          // when a robot counts as stuck, and how long it backs off
  bool keep_rrt_trees = false;        // replay: regenerate every vertex of every tree
};

struct RobotContext {
  // Set by the team before each tick.
  const WorldState* world = nullptr;
  int robot_index = 0;  // into world->allies
  std::uint64_t match_seed = 0;
  RrtPlanner* planner = nullptr;
  const DelaunayPositioning* assistant_positions = nullptr;
  const DelaunayPositioning* main_wait_positions = nullptr;
  const Clock* clock = nullptr;
  const BehaviourSettings* settings = nullptr;
  ProgressMonitor* progress = nullptr;  // this robot's, kept by the team across ticks

  // Outputs of this tick.
  MotionRequest motion;
  RobotTrace* trace = nullptr;
  int rrt_calls = 0;

  const RobotState& self() const { return world->allies[robot_index]; }
  const FieldGeometry& field() const { return world->field; }
  const BallState& ball() const { return world->ball; }
  // The opponents present within `radius_m` of the ball (OpponentNearBall, GoalClear's contest).
  int opponents_near_ball(double radius_m) const;

  struct PathOptions {
    bool avoid_ball = false;
    bool avoid_own_goal_area = true;  // every robot but the goalkeeper
    std::optional<double> final_heading_rad;
    double speed_mps = 0.0;
    // Stop, rather than turn on the spot, when the planner finds no way out (a robot holding a
    // place: against chasers at a wall it would turn its wheels for seconds and not move).
    bool wait_when_boxed_in = false;
  };
  // Plans with RRT from the robot to `goal_m` (recording the call in the trace) and sets this
  // tick's motion to follow the path.
  void plan_and_follow(Vec2 goal_m, const char* purpose, const PathOptions& options);
  // Sets this tick's motion to arrive at `target_m` moving along `approach_rad`, steered by the
  // univector field round the other robots, the walls and, as told, the ball and the own goal
  // area.
  struct ApproachOptions {
    bool avoid_ball = false;
    bool avoid_own_goal_area = true;  // every robot but the goalkeeper
  };
  void approach(Vec2 target_m, double approach_rad, double speed_mps,
                const ApproachOptions& options);
};

}  // namespace vsss

// The trace of one team tick (docs/architecture.md, contract 3): everything the core decided and
// how long each part took. The recorder writes it; nothing in core knows about files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/bt/node_tick.h"
#include "core/control/wheel_command.h"
#include "core/geometry/vec2.h"
#include "core/trace/role.h"

namespace vsss {

struct RrtEdge {
  std::int32_t from = 0;
  std::int32_t to = 0;
  bool operator==(const RrtEdge&) const = default;
};

struct RrtCall {
  std::string purpose;  // the behaviour that asked, e.g. "RRTToBallAimingEnemyGoal"
  Vec2 start_m;         // as requested
  Vec2 goal_m;          // as requested
  Vec2 start_used_m;    // after projection onto free space
  Vec2 goal_used_m;
  std::uint64_t seed = 0;
  std::int32_t max_iterations = 0;
  std::int32_t iterations = 0;  // iterations the planner actually ran
  bool solved = false;
  std::vector<Vec2> path_m;
  std::int32_t tree_vertices = 0;
  std::int32_t tree_edges = 0;
  std::int64_t duration_ns = 0;
  // The whole tree: filled only when the caller asks for it (replay regenerates it).
  std::vector<Vec2> tree_vertex_m;
  std::vector<RrtEdge> tree_edge;
};

// The costs the coach weighed for one robot, so that a switch can say why.
struct RoleCosts {
  int robot_id = 0;
  double to_ball_s = 0.0;      // estimated time to get behind the ball, aimed at the enemy goal
  double to_own_goal_m = 0.0;  // distance to the own goal centre
  bool operator==(const RoleCosts&) const = default;
};

struct RoleSwitch {
  int robot_id = 0;
  Role from = Role::Assistant;
  Role to = Role::Assistant;
  std::string reason;
  std::vector<RoleCosts> costs;
  bool operator==(const RoleSwitch&) const = default;
};

struct RobotTrace {
  int robot_id = 0;
  Role role = Role::Assistant;
  bool present = true;  // false when the world model has lost the robot (nothing was ticked)
  bt::Status root_status = bt::Status::Failure;
  std::vector<NodeTick> nodes;
  std::vector<std::uint16_t> halted;  // RUNNING nodes halted this tick, because no longer ticked
  std::vector<RrtCall> rrt_calls;
  Vec2 target_m;  // where control drove the robot this tick
  WheelCommand command;
  std::int64_t tree_ns = 0;  // the whole tree tick, RRT calls included
  std::int64_t control_ns = 0;
};

struct TickTrace {
  std::int64_t frame_number = 0;
  double time_s = 0.0;
  std::vector<RoleSwitch> switches;
  std::vector<RobotTrace> robots;  // in robot id order
  std::int64_t world_ns = 0;       // world model update
  std::int64_t coach_ns = 0;
  std::int64_t total_ns = 0;  // the whole team tick
};

}  // namespace vsss

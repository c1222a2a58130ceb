// The conditions the source design leaves implicit, as named leaves: each only looks at the
// world and returns SUCCESS or FAILURE. Parameters come from the tree file or the team's
// parameter file.
#pragma once
#include "core/behaviours/robot_context.h"
#include "core/bt/bt.h"

namespace vsss {

// Registers every condition leaf in `factory`.
void register_conditions(bt::Factory<RobotContext>& factory);

// Where a robot should push the ball: toward the enemy goal, or away from its own goal.
enum class Aim { EnemyGoal, FarFromAllyGoal };
Vec2 aim_direction(const WorldState& w, Aim aim);

// The robot is behind the ball on the line of `aim`, close enough, and facing along it (either
// end, the robot is symmetric): a shot now goes where it should.
bool aligned_with_ball(const RobotState& robot, const BallState& ball, Vec2 aim,
                       double angle_tolerance_rad, double lateral_tolerance_m,
                       double max_distance_m);

}  // namespace vsss

// The goalkeeper's actions (source design, section II.A): Get Back to Goal, Goal Center, Goal
// Predict, Goal Spin, Goal Catch. The goalkeeper moves along a line just in front of its goal,
// facing along it, so it can slide to either side at once.
#pragma once
#include "core/behaviours/robot_context.h"
#include "core/bt/bt.h"

namespace vsss {

void register_goalkeeper_behaviours(bt::Factory<RobotContext>& factory);

// The sign of the spin that pushes a ball touching the robot toward `push` (counter-clockwise
// positive): the contact point moves along the perpendicular of robot-to-ball.
double spin_sign_toward(Vec2 robot, Vec2 ball, Vec2 push);

}  // namespace vsss

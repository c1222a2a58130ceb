// The main player's actions (source design, section II.B): Wait for Ball to leave Ally Goalie
// Area, RRT to Ball aiming to Enemy Goal, Predictive RRT to Ball, Shoot to Goal, Free Ball Foul
// Follow Line, Spin Principal, RRT to Ball aiming to far from Ally Goal, Shoot to Far from Ally
// Goal.
#pragma once
#include "core/behaviours/robot_context.h"
#include "core/bt/bt.h"

namespace vsss {

void register_main_behaviours(bt::Factory<RobotContext>& factory);

}  // namespace vsss

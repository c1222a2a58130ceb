// The assistant's one action (source design, section II.C): position at the optimal place, from
// a Delaunay triangulation of trained ball positions with a robot pose at each vertex,
// interpolated inside the triangle (Akiyama and Noda, 2007).
#pragma once
#include "core/behaviours/robot_context.h"
#include "core/bt/bt.h"

namespace vsss {

void register_assistant_behaviours(bt::Factory<RobotContext>& factory);

}  // namespace vsss

// Progress monitoring and recovery (not in the source design; see docs/tree-format.md): Stuck, a
// robot told to drive that has not moved for about a second, and BackOff, which backs it away
// from what blocks it so that its tree can try another way.
#pragma once
#include "core/behaviours/robot_context.h"
#include "core/bt/bt.h"

namespace vsss {

void register_recovery_behaviours(bt::Factory<RobotContext>& factory);

}  // namespace vsss

// The strategy's leaves (core/behaviours): every behaviour and condition of the source design,
// registered by name in one factory so tree files can use them.
#pragma once
#include "core/behaviours/robot_context.h"
#include "core/bt/bt.h"

namespace vsss {

// The factory with every leaf of the strategy.
bt::Factory<RobotContext> make_strategy_factory();

}  // namespace vsss

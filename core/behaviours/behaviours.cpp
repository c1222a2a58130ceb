#include "core/behaviours/behaviours.h"

#include "core/behaviours/assistant_behaviours.h"
#include "core/behaviours/conditions.h"
#include "core/behaviours/goalkeeper_behaviours.h"
#include "core/behaviours/main_behaviours.h"
#include "core/behaviours/recovery_behaviours.h"

namespace vsss {

bt::Factory<RobotContext> make_strategy_factory() {
  bt::Factory<RobotContext> f;
  register_conditions(f);
  register_goalkeeper_behaviours(f);
  register_main_behaviours(f);
  register_assistant_behaviours(f);
  register_recovery_behaviours(f);
  return f;
}

}  // namespace vsss

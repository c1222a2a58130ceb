#include "core/behaviours/assistant_behaviours.h"

#include "core/behaviours/action.h"

namespace vsss {

namespace {

class PositionAtOptimalPlace final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const Pose p = ctx().assistant_positions->query(ctx().ball().position_m);
    ctx().plan_and_follow(
        p.position_m, "PositionAtOptimalPlace",
        {.avoid_ball = true, .final_heading_rad = p.heading_rad, .wait_when_boxed_in = true});
    return bt::Status::Running;
  }
};

}  // namespace

void register_assistant_behaviours(bt::Factory<RobotContext>& f) {
  register_action<PositionAtOptimalPlace>(f, "PositionAtOptimalPlace", {},
                                          "hold the trained position for this ball position");
}

}  // namespace vsss

#include "core/behaviours/recovery_behaviours.h"

#include <cmath>

#include "core/behaviours/action.h"

namespace vsss {

namespace {

// Stuck: the robot's ProgressMonitor says it was told to drive and did not move, or with
// `held_spins` told to spin and did not turn (or a back-off is running, so that the tree keeps to
// it until it ends).
class Stuck final : public bt::ConditionNode {
 public:
  Stuck(const bt::Params& p, RobotContext& ctx)
      : ctx_(ctx), held_spins_(p.get_bool("held_spins")) {}

 protected:
  bool check() override {
    const ProgressSettings& s = ctx_.settings->progress;
    return ctx_.progress->recovering(ctx_.world->time_s) || ctx_.progress->stuck(s, held_spins_);
  }

 private:
  RobotContext& ctx_;
  bool held_spins_;
};

// BackOff: drive back the way the robot came, against the direction it was blocked in (away from
// the ball after a blocked spin), for the configured time, turning toward the open field (away
// from the walls, where most jams are).
class BackOff final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    RobotContext& c = ctx();
    c.progress->start_recovery(c.world->time_s, c.settings->progress);
    const Pose& me = c.self().pose;
    Vec2 blocked = c.progress->recovery_direction();
    // A spin that the robots around it hold still commands no travel: it was at the ball, so
    // the robot backs away from the ball.
    if (blocked == Vec2{}) blocked = (c.ball().position_m - me.position_m).normalized();
    // Backwards relative to the blocked travel: the robot is symmetric, either end may lead.
    const double forward = blocked == Vec2{} ? 0.0 : blocked.dot(me.forward()) > 0 ? 1.0 : -1.0;
    const Vec2 to_centre = Vec2{0.0, 0.0} - me.position_m;
    const double turn = me.forward().cross(to_centre) >= 0.0 ? 1.0 : -1.0;
    MotionRequest m;
    m.kind = MotionRequest::Kind::Drive;
    m.v_mps = -forward * param("speed_mps");
    m.w_radps = turn * forward * param("turn_radps");
    return run(m);
  }
};

}  // namespace

void register_recovery_behaviours(bt::Factory<RobotContext>& f) {
  f.register_builder(
      {"Stuck",
       bt::NodeKind::Condition,
       {{.name = "held_spins",
         .type = bt::ParamType::Bool,
         .description = "a spin that did not turn counts too (a ball held by a jam of robots)",
         .fallback = "false"}},
       "told to drive for about a second and hardly moved, or with held_spins spun and hardly "
       "turned (or backing off)"},
      [](const bt::Params& p, RobotContext& ctx) { return std::make_unique<Stuck>(p, ctx); });
  register_action<BackOff>(
      f, "BackOff",
      {number_param("speed_mps", "backing-off speed", "0.4"),
       number_param("turn_radps", "turn toward the open field while backing off", "3.0")},
      "back away from what blocks the robot, toward the open field");
}

}  // namespace vsss

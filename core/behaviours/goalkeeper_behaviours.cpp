#include "core/behaviours/goalkeeper_behaviours.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/behaviours/action.h"

namespace vsss {

double spin_sign_toward(Vec2 robot, Vec2 ball, Vec2 push) {
  return (ball - robot).perpendicular().dot(push) >= 0.0 ? 1.0 : -1.0;
}

namespace {

constexpr double kAlongGoalLine = std::numbers::pi / 2;

// The point of the goalkeeper's line at height `y`, kept between the posts (plus a margin).
MotionRequest on_goal_line(const RobotContext& c, double line_offset_m, double y, double max_y_m,
                           double speed_mps = 0.0) {
  const FieldGeometry& f = c.field();
  MotionRequest m = MotionRequest::go_to(
      {-f.half_length_m() + line_offset_m, std::clamp(y, -max_y_m, max_y_m)}, speed_mps);
  m.final_heading_rad = kAlongGoalLine;
  return m;
}

// Get Back to Goal: back to the goal line, if for some reason the keeper is outside it. Planned
// around the ball and the robots: driving straight back could push the ball into the own goal.
class GetBackToGoal final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const double y = ctx().self().pose.position_m.y;
    const MotionRequest line =
        on_goal_line(ctx(), param("line_offset_m"), y, ctx().field().goal_width_m / 2);
    ctx().plan_and_follow(line.target_m, "GetBackToGoal",
                          {.avoid_ball = true,
                           .avoid_own_goal_area = false,
                           .final_heading_rad = line.final_heading_rad});
    return bt::Status::Running;
  }
};

// Goal Center: in the middle of the goal while the ball is far, ready to go either way.
class GoalCenter final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    return run(on_goal_line(ctx(), param("line_offset_m"), 0.0, 1.0));
  }
};

// Goal Predict: the ball is fast and far; go to the height where its line crosses the goal line
// (the goal mouth is what must be covered; the keeper's body, 7.5 cm wide, covers the few
// millimetres the ball's line drifts between the goal line and the keeper's line).
class GoalPredict final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const BallState& b = ctx().ball();
    const auto crossing =
        ball_line_crossing(b.position_m, b.velocity_mps, -ctx().field().half_length_m());
    const double y = crossing ? crossing->first : b.position_m.y;
    return run(on_goal_line(ctx(), param("line_offset_m"), y, param("max_y_m")));
  }
};

// Goal Spin: near the ball with no opponent near it: spin to throw it away from the goal.
class GoalSpin final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const double sign =
        spin_sign_toward(ctx().self().pose.position_m, ctx().ball().position_m, {1.0, 0.0});
    return run(MotionRequest::spin(sign * param("spin_radps")));
  }
};

// Goal Catch: otherwise follow the ball along the goal line. A ball resting in the own goal area
// is the keeper's to clear (docs/vsss-rules.md: kept there it is a penalty, and the main may not
// come in): the keeper comes to the ball's goal side, close enough for Goal Spin to take over. From
// the field side it goes round the ball, planned: straight at the goal side it would push the
// ball into its own goal.
class GoalCatch final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const BallState& b = ctx().ball();
    const FieldGeometry& f = ctx().field();
    const Vec2 me = ctx().self().pose.position_m;
    if (f.in_own_goal_area(b.position_m) && b.velocity_mps.norm() < param("clear_speed_mps") &&
        distance(me, b.position_m) > param("clear_distance_m")) {
      const Vec2 toward_goal = (f.own_goal_centre() - b.position_m).normalized();
      const Vec2 rel = me - b.position_m;
      if (rel.dot(toward_goal) > 0.5 * rel.norm()) {
        // On the goal side (within 60 degrees): straight in, kept inside the walls.
        const double half = f.robot_size_m / 2;
        Vec2 t = b.position_m + toward_goal * param("clear_distance_m");
        t.x = std::max(t.x, -f.half_length_m() + half);
        t.y = std::clamp(t.y, -f.half_width_m() + half, f.half_width_m() - half);
        return run(MotionRequest::go_to(t));
      }
      ctx().plan_and_follow(
          b.position_m + toward_goal * param("round_distance_m"), "GoalCatch",
          {.avoid_ball = true, .avoid_own_goal_area = false, .final_heading_rad = {}});
      return bt::Status::Running;
    }
    // Lead the ball a little: where it will be shortly, not where it was.
    const double y = b.position_m.y + b.velocity_mps.y * param("lead_s");
    return run(on_goal_line(ctx(), param("line_offset_m"), y, param("max_y_m")));
  }
};

}  // namespace

void register_goalkeeper_behaviours(bt::Factory<RobotContext>& f) {
  const auto line =
      number_param("line_offset_m", "the goalkeeper's line, in front of the end wall");
  const auto max_y = number_param("max_y_m", "how far from the centre along the line");
  register_action<GetBackToGoal>(f, "GetBackToGoal", {line}, "back to the goal line");
  register_action<GoalCenter>(f, "GoalCenter", {line}, "centred in the goal");
  register_action<GoalPredict>(f, "GoalPredict", {line, max_y}, "to where the ball will cross");
  register_action<GoalSpin>(f, "GoalSpin", {number_param("spin_radps", "spin speed")},
                            "spin the ball away from the goal");
  register_action<GoalCatch>(
      f, "GoalCatch",
      {line, max_y, number_param("lead_s", "look-ahead"),
       number_param("clear_speed_mps", "a ball in the own goal area slower than this is cleared"),
       number_param("clear_distance_m", "from the ball's centre, to clear it (spin reach)"),
       number_param("round_distance_m", "from the ball's centre, going round it")},
      "follow the ball along the goal line; clear a ball resting in the goal area");
}

}  // namespace vsss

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

// Goal Clear: a ball in the own goal area is the keeper's to clear (docs/vsss-rules.md: kept
// there more than 3 s it is a penalty, and no other robot may come in), whoever stands near it. The
// keeper comes round to the side of the ball that faces its goal, planned around the ball (straight
// at it from the field side would push it into the goal), and spins once it touches, throwing the
// ball away from the goal; a ball against the end wall has no room behind it and is thrown along
// the wall, to the nearer side.
class GoalClear final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  double speed() const {
    return param("field_speed_mps") > 0.0 ? param("field_speed_mps") : param("approach_speed_mps");
  }

  bt::Status tick(bt::TickRecorder*) override {
    const BallState& b = ctx().ball();
    const FieldGeometry& f = ctx().field();
    const Vec2 me = ctx().self().pose.position_m;
    Vec2 push = (b.position_m - f.own_goal_centre()).normalized();
    const bool at_end_wall = b.position_m.x < -f.half_length_m() + param("end_wall_m");
    if (at_end_wall || push == Vec2{}) push = {0.0, b.position_m.y >= 0.0 ? 1.0 : -1.0};
    const double d = distance(me, b.position_m);
    // From the goal side only (or beside the ball): a spin from the field side would throw the
    // ball toward the goal. Not at the end wall when no opponent contests the ball: a robot
    // beside a ball there stands nearer the wall than its half diagonal and cannot turn (it spun
    // on the spot, held, until the 3 s were up), and the ball can only go along the wall, where
    // the approach below pushes it. An opponent on the ball's other side would hold that push,
    // and a keeper that gave way let it through to the goal: it spins there and keeps its place
    // between the ball and the goal.
    const bool goal_side = (me - b.position_m).dot(push) < 0.0;
    // Contested as the approaches count it (behaviour.contest_radius_m).
    const bool contested = ctx().opponents_near_ball(ctx().settings->contest_radius_m) > 0;
    if (d < param("spin_distance_m") && goal_side && (!at_end_wall || contested))
      return run(
          MotionRequest::spin(spin_sign_toward(me, b.position_m, push) * param("spin_radps")));
    const Vec2 contact = b.position_m - push * param("approach_m");
    // Along the end wall the keeper drives on the line its centre can keep (half its size and a
    // margin off the wall), which meets the ball: on the ball's own line it ran into the goal
    // post coming out of the goal mouth, and stayed there until the 3 s were up.
    const double line_x = -f.half_length_m() + 0.6 * f.robot_size_m;
    const bool push_along_wall = at_end_wall && !contested;
    // From the goal mouth, first out to that line (the field would join it too late).
    if (at_end_wall && me.x < line_x - 0.005 && std::abs(me.y) < std::abs(b.position_m.y))
      return run(MotionRequest::go_to({line_x, me.y + push.y * 0.02}, speed()));
    // Steered by the univector field, the keeper comes round the ball and meets it moving along
    // the push, at speed: it pushes the ball out instead of arriving beside it to spin.
    if (param("field_speed_mps") > 0.0) {
      const Vec2 aim{at_end_wall ? std::max(b.position_m.x, line_x) : b.position_m.x,
                     b.position_m.y};
      ctx().approach(aim, push.angle_rad(), param("field_speed_mps"),
                     {.avoid_own_goal_area = false});
      return bt::Status::Running;
    }
    // Near the ball the planner, which keeps clear of it, cannot bring the keeper into reach:
    // the last stretch is driven straight, slowly (against a wall the robot stops on it, close
    // enough to spin; along the end wall, uncontested, on through the ball).
    if (d < param("direct_m") && goal_side)
      return run(MotionRequest::go_to(
          push_along_wall ? Vec2{line_x, b.position_m.y} + push * param("approach_m") : contact,
          param("approach_speed_mps")));
    ctx().plan_and_follow(
        contact, "GoalClear",
        {.avoid_ball = true, .avoid_own_goal_area = false, .final_heading_rad = push.angle_rad()});
    return bt::Status::Running;
  }
};

// Goal Catch: otherwise follow the ball along the goal line, leading it a little: where it will
// be shortly, not where it was.
class GoalCatch final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const BallState& b = ctx().ball();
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
  register_action<GoalClear>(
      f, "GoalClear",
      {number_param("spin_distance_m", "spin once the ball is this close (it touches)", "0.08"),
       number_param("spin_radps", "spin speed", "25"),
       number_param("approach_m", "the point behind the ball, from its centre", "0.06"),
       number_param("direct_m", "within this of the ball, the keeper drives straight", "0.15"),
       number_param("approach_speed_mps", "speed of that last stretch", "0.3"),
       number_param("end_wall_m",
                    "a ball this close to the end wall is thrown along it (pushed when no opponent "
                    "is within behaviour.contest_radius_m of it, else spun)",
                    "0.05"),
       number_param("field_speed_mps",
                    "steer to the ball by the univector field at this speed (0: plan, then drive "
                    "straight the last stretch)",
                    "0")},
      "clear a ball out of the own goal area (the 3 s rule)");
  register_action<GoalCatch>(f, "GoalCatch", {line, max_y, number_param("lead_s", "look-ahead")},
                             "follow the ball along the goal line");
}

}  // namespace vsss

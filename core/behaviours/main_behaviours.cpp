#include "core/behaviours/main_behaviours.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/behaviours/action.h"
#include "core/behaviours/conditions.h"
#include "core/behaviours/goalkeeper_behaviours.h"
#include "core/geometry/angle.h"

namespace vsss {

namespace {

// How far the robot's axis is from `heading` (either end may lead: the robot is symmetric).
double axis_error_rad(double robot_heading_rad, double heading_rad) {
  const double e = std::abs(angle_difference_rad(heading_rad, robot_heading_rad));
  return std::min(e, std::numbers::pi - e);
}

// The last stretch to a ball at `ball_m`, within field_radius_m of it: steered by the univector
// field so that the robot arrives behind the ball already moving along `aim` (the design's "behind
// the ball with direction pointing to the goal"), instead of stopping at the point behind it and
// turning there, which a pressing opponent never leaves time for.
void approach_ball(RobotContext& c, Vec2 ball_m, Vec2 aim, double speed_mps) {
  const BehaviourSettings& s = *c.settings;
  const FieldGeometry& f = c.field();
  // Where the robot's centre can be: a ball against a wall is met from beside it.
  const double reach_y = f.half_width_m() - f.robot_size_m / 2.0 - s.wall_clearance_m;
  ball_m.y = std::clamp(ball_m.y, -reach_y, reach_y);
  const double approach = aim.angle_rad();
  const Vec2 to_ball = ball_m - c.self().pose.position_m;
  const double lined_up =
      std::max(0.0, std::cos(angle_difference_rad(to_ball.angle_rad(), approach)));
  if (to_ball.norm() < s.approach_slow_m)
    speed_mps *= s.approach_min_share + (1.0 - s.approach_min_share) * lined_up;
  // Not yet lined up behind the ball (more than ball_avoid_angle_rad off the approach line), the
  // robot should not meet it on its way round: the ball is an obstacle too (0: never).
  const bool ahead = s.ball_avoid_angle_rad > 0.0 && lined_up < std::cos(s.ball_avoid_angle_rad);
  c.approach(ball_m - Vec2::from_polar(s.contact_offset_m * (1.0 - lined_up), approach), approach,
             speed_mps, {.avoid_ball = ahead});
}

// Whether the field steers this tick: within field_radius_m of the ball (0: never), held out to
// 1.25 times that once in, so that the hand-over between path and field does not flicker.
// Not for a ball at the own goal area (within the keep-out margin and the contact offset of it):
// coming round it there would take the robot into the area, and the RRT keeps out of it.
bool in_field_reach(const RobotContext& c, double radius_m, bool held) {
  const FieldGeometry& f = c.field();
  const Vec2 ball = c.ball().position_m;
  const double near_area_m = c.settings->own_goal_area_keep_out_m + c.settings->contact_offset_m;
  const bool at_area = ball.x < -f.half_length_m() + f.goal_area_depth_m + near_area_m &&
                       std::abs(ball.y) < f.goal_area_width_m / 2.0 + near_area_m;
  return radius_m > 0.0 && !at_area &&
         distance(c.self().pose.position_m, ball) < radius_m * (held ? 1.25 : 1.0);
}

// Wait for Ball to leave Ally Goalie Area: hold the user-calibrated position for this ball
// position (Delaunay-interpolated, main_wait.txt), outside the area: a second defender inside it
// is a penalty.
class WaitForBallToLeaveAllyGoalieArea final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const Pose p = ctx().main_wait_positions->query(ctx().ball().position_m);
    ctx().plan_and_follow(
        p.position_m, "WaitForBallToLeaveAllyGoalieArea",
        {.avoid_ball = false, .avoid_own_goal_area = true, .final_heading_rad = p.heading_rad});
    return bt::Status::Running;
  }
};

// RRT to Ball (aiming at the enemy goal or away from the own goal): plan to the point behind the
// ball on the aim line; SUCCESS once close to it (or already aligned), so the sequence goes on.
// Aiming away from the own goal, the next step shoots at once, so "close" also needs the robot to
// face along the aim: otherwise the shot's alignment check fails, the clearance fails, and the
// robot stops for good beside the ball. Aiming at the enemy goal, Predictive RRT to Ball turns it.
class RrtToBall final : public StrategyAction {
 public:
  RrtToBall(const bt::Params& p, RobotContext& c, Aim aim, const char* purpose,
            bool near_needs_heading)
      : StrategyAction(p, c),
        aim_(aim),
        purpose_(purpose),
        near_needs_heading_(near_needs_heading) {}

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const Vec2 aim = aim_direction(*ctx().world, aim_);
    const Vec2 behind = ctx().ball().position_m - aim * param("behind_m");
    const RobotState& me = ctx().self();
    const bool arrived = latch([&](bool held) {
      // Once there, the robot stays "there" while the shot that follows runs, unless it is
      // clearly off: it rocks and the ball moves as the shot starts.
      if (held)
        return aligned_with_ball(me, ctx().ball(), aim, param("hold_angle_rad"),
                                 param("hold_lateral_m"), param("hold_distance_m"));
      const bool near =
          distance(me.pose.position_m, behind) < param("near_m") &&
          (!near_needs_heading_ ||
           axis_error_rad(me.pose.heading_rad, aim.angle_rad()) <= param("aligned_angle_rad"));
      return near ||
             aligned_with_ball(me, ctx().ball(), aim, param("aligned_angle_rad"),
                               param("aligned_lateral_m"), param("behind_m") + param("near_m"));
    });
    if (arrived) return bt::Status::Success;
    field_ = in_field_reach(ctx(), param("field_radius_m"), field_);
    if (field_) {
      approach_ball(ctx(), ctx().ball().position_m, aim, param("field_speed_mps"));
      return bt::Status::Running;
    }
    ctx().plan_and_follow(behind, purpose_,
                          {.avoid_ball = true, .final_heading_rad = aim.angle_rad()});
    return bt::Status::Running;
  }

 private:
  Aim aim_;
  const char* purpose_;
  bool near_needs_heading_;
  bool field_ = false;
};

// Predictive RRT to Ball: like RRT to Ball, but toward where the ball will be when the robot
// gets there (linear prediction: the ball keeps its velocity); SUCCESS when aligned behind it.
class PredictiveRrtToBall final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const RobotState& me = ctx().self();
    const BallState& b = ctx().ball();
    const Vec2 aim = aim_direction(*ctx().world, Aim::EnemyGoal);
    const bool aligned = latch([&](bool held) {
      return held ? aligned_with_ball(me, b, aim, param("hold_angle_rad"), param("hold_lateral_m"),
                                      param("hold_distance_m"))
                  : aligned_with_ball(me, b, aim, param("aligned_angle_rad"),
                                      param("aligned_lateral_m"), param("max_distance_m"));
    });
    if (aligned) return bt::Status::Success;
    const double eta_s =
        std::min(param("max_horizon_s"),
                 distance(me.pose.position_m, b.position_m) / param("approach_speed_mps"));
    const BallPrediction pred =
        predict_ball(ctx().field(), b.position_m, b.velocity_mps, eta_s, 0.0, false);
    field_ = in_field_reach(ctx(), param("field_radius_m"), field_);
    if (field_) {
      approach_ball(ctx(), pred.position_m, aim, param("field_speed_mps"));
      return bt::Status::Running;
    }
    const Vec2 behind = pred.position_m - aim * param("behind_m");
    ctx().plan_and_follow(behind, "PredictiveRRTToBall",
                          {.avoid_ball = true, .final_heading_rad = aim.angle_rad()});
    return bt::Status::Running;
  }

 private:
  bool field_ = false;
};

// Shoot (to the goal, or far from the own goal): already aligned; accelerate in a straight line
// through the ball.
class Shoot final : public StrategyAction {
 public:
  Shoot(const bt::Params& p, RobotContext& c, Aim aim) : StrategyAction(p, c), aim_(aim) {}

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const Vec2 aim = aim_direction(*ctx().world, aim_);
    return run(MotionRequest::go_to(ctx().ball().position_m + aim * param("through_m"),
                                    param("speed_mps")));
  }

 private:
  Aim aim_;
};

// Free Ball Foul Follow Line: at a free-ball restart, race straight at the ball along the line
// toward the enemy goal, to own it before the opponent does.
class FreeBallFoulFollowLine final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const Vec2 aim = aim_direction(*ctx().world, Aim::EnemyGoal);
    return run(MotionRequest::go_to(ctx().ball().position_m + aim * param("through_m"),
                                    param("speed_mps")));
  }
};

// Penalty Shot: our penalty kick has just started. The kicker was placed behind the ball on the
// line to one side of the goal (the placement chooses the side); it drives through the ball at
// the goal point on that side, inside the post, at full speed: from a run-up the ball leaves
// faster than a keeper standing at the centre can cross to it (a push from the ball's side, the
// usual attack, is saved).
class PenaltyShot final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const FieldGeometry& f = ctx().field();
    const Vec2 ball = ctx().ball().position_m;
    const Vec2 me = ctx().self().pose.position_m;
    const double side = ball.y >= me.y ? 1.0 : -1.0;
    const double y = side * std::max(0.0, f.goal_width_m / 2.0 - param("post_margin_m"));
    return run(MotionRequest::go_to({f.half_length_m(), y}, param("speed_mps")));
  }
};

// Spin Principal: the ball is in a corner. Come to it, then spin: in a defensive corner the spin
// throws the ball forward; in an attacking corner, toward the centre of the field.
class SpinPrincipal final : public StrategyAction {
 public:
  using StrategyAction::StrategyAction;

 protected:
  bt::Status tick(bt::TickRecorder*) override {
    const Vec2 ball = ctx().ball().position_m;
    const Vec2 me = ctx().self().pose.position_m;
    if (distance(me, ball) > param("spin_distance_m"))
      return run(MotionRequest::go_to(ball, param("approach_speed_mps")));
    // A ball against a side wall between the corners is thrown along the wall toward the enemy
    // goal: an opponent pinning it there presses it into the wall, and a throw off the wall
    // would go straight into that opponent.
    const bool attacking_corner = ball.x > ctx().field().half_length_m() - param("corner_m");
    const Vec2 push = attacking_corner ? Vec2{0.0, ball.y > 0 ? -1.0 : 1.0} : Vec2{1.0, 0.0};
    return run(MotionRequest::spin(spin_sign_toward(me, ball, push) * param("spin_radps")));
  }
};

}  // namespace

void register_main_behaviours(bt::Factory<RobotContext>& f) {
  const auto behind = number_param("behind_m", "distance behind the ball");
  const auto near = number_param("near_m", "close enough to the point behind the ball");
  const auto a_angle = number_param("aligned_angle_rad", "heading tolerance of 'aligned'");
  const auto a_lat = number_param("aligned_lateral_m", "lateral tolerance of 'aligned'");
  // Once arrived or aligned, it holds within these (hysteresis, conditions.cpp).
  const auto h_angle =
      number_param("hold_angle_rad", "once there, heading tolerance that still holds", "0.6");
  const auto h_lat =
      number_param("hold_lateral_m", "once there, lateral tolerance that still holds", "0.06");
  const auto h_dist =
      number_param("hold_distance_m", "once there, distance behind the ball that holds", "0.30");
  const auto field_radius = number_param(
      "field_radius_m", "this near the ball, steer by the univector field (0: never)", "0.3");
  const auto field_speed =
      number_param("field_speed_mps", "cruise when steered by the univector field", "0.9");
  register_action<WaitForBallToLeaveAllyGoalieArea>(f, "WaitForBallToLeaveAllyGoalieArea", {},
                                                    "hold outside the own goal area");
  register_action<RrtToBall>(
      f, "RRTToBallAimingEnemyGoal",
      {behind, near, a_angle, a_lat, h_angle, h_lat, h_dist, field_radius, field_speed},
      "get behind the ball, aiming at the enemy goal", Aim::EnemyGoal, "RRTToBallAimingEnemyGoal",
      false);
  register_action<RrtToBall>(
      f, "RRTToBallAimingFarFromAllyGoal",
      {behind, near, a_angle, a_lat, h_angle, h_lat, h_dist, field_radius, field_speed},
      "get behind the ball, aiming away from the own goal", Aim::FarFromAllyGoal,
      "RRTToBallAimingFarFromAllyGoal", true);
  register_action<PredictiveRrtToBall>(
      f, "PredictiveRRTToBall",
      {behind, a_angle, a_lat, h_angle, h_lat, h_dist, field_radius, field_speed,
       number_param("max_distance_m", "aligned at most this far"),
       number_param("approach_speed_mps", "for the time to reach the ball"),
       number_param("max_horizon_s", "longest prediction")},
      "get behind where the ball will be");
  const auto speed = number_param("speed_mps", "shot speed");
  const auto through = number_param("through_m", "aim this far past the ball");
  register_action<Shoot>(f, "ShootToGoal", {speed, through}, "shoot at the enemy goal",
                         Aim::EnemyGoal);
  register_action<Shoot>(f, "ShootToFarFromAllyGoal", {speed, through},
                         "clear away from the own goal", Aim::FarFromAllyGoal);
  register_action<FreeBallFoulFollowLine>(f, "FreeBallFoulFollowLine", {speed, through},
                                          "race for the ball at a free-ball restart");
  register_action<PenaltyShot>(
      f, "PenaltyShot",
      {number_param("speed_mps", "shot speed", "1.1"),
       number_param("post_margin_m", "aim this far inside the post", "0.05")},
      "take our penalty kick: through the ball at the side of the goal the kicker lines up with");
  register_action<SpinPrincipal>(
      f, "SpinPrincipal",
      {number_param("spin_distance_m", "spin when this close to the ball"),
       number_param("spin_radps", "spin speed"),
       number_param("approach_speed_mps", "approach speed"),
       number_param("corner_m", "an attacking corner: the ball within this of the end wall",
                    "0.75")},
      "spin the ball out of a corner");
}

}  // namespace vsss

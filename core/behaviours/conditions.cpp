#include "core/behaviours/conditions.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "core/geometry/angle.h"

namespace vsss {

using bt::NodeKind;
using bt::ParamType;

namespace {

// How far the opponents stand from the segment ball -> target: the open shot scores highest.
double shot_clearance_m(const WorldState& w, Vec2 ball, Vec2 target) {
  const Vec2 d = target - ball;
  const double len2 = d.squared_norm();
  double clearance = 1e9;
  for (const RobotState& o : w.opponents) {
    if (!o.present) continue;
    const double t =
        len2 > 0 ? std::clamp((o.pose.position_m - ball).dot(d) / len2, 0.0, 1.0) : 0.0;
    clearance = std::min(clearance, distance(ball + d * t, o.pose.position_m));
  }
  return clearance;
}

}  // namespace

Vec2 aim_direction(const WorldState& w, Aim aim) {
  const Vec2 ball = w.ball.position_m;
  // A ball against a side wall cannot be got behind on a line to the goal (that point is in
  // the wall): push it along the wall instead, forward in both aims.
  constexpr double kAgainstWall_m = 0.06;  // ball centre to the wall line
  if (w.field.half_width_m() - std::abs(ball.y) < kAgainstWall_m &&
      std::abs(ball.x) < w.field.half_length_m() - w.field.corner_triangle_m)
    return {1.0, 0.0};
  Vec2 d;
  if (aim == Aim::EnemyGoal) {
    // Aim at the centre of the goal unless an opponent (the goalkeeper, say) stands on that
    // line; then at a third of the way to the post that is more open.
    constexpr double kBlocked_m = 0.08;  // robot half-diagonal + ball radius, and a margin
    const Vec2 centre = w.field.enemy_goal_centre();
    const double third = w.field.goal_width_m / 3.0;
    Vec2 best = centre;
    double best_clearance = shot_clearance_m(w, ball, centre);
    if (best_clearance < kBlocked_m) {
      for (const double y : {third, -third}) {
        const Vec2 target{centre.x, y};
        const double c = shot_clearance_m(w, ball, target);
        if (c > best_clearance) best = target, best_clearance = c;
      }
    }
    d = best - ball;
  } else {
    d = ball - w.field.own_goal_centre();
  }
  const Vec2 n = d.normalized();
  return n == Vec2{} ? Vec2{1.0, 0.0} : n;
}

bool aligned_with_ball(const RobotState& robot, const BallState& ball, Vec2 aim,
                       double angle_tolerance_rad, double lateral_tolerance_m,
                       double max_distance_m) {
  if (!robot.present || !ball.present) return false;
  const Vec2 to_ball = ball.position_m - robot.pose.position_m;
  const double along = to_ball.dot(aim);
  const double lateral = std::abs(to_ball.cross(aim));
  if (along <= 0.0 || along > max_distance_m || lateral > lateral_tolerance_m) return false;
  double heading_error = angle_difference_rad(aim.angle_rad(), robot.pose.heading_rad);
  if (std::abs(heading_error) > std::numbers::pi / 2)
    heading_error = wrap_angle_rad(heading_error + std::numbers::pi);
  return std::abs(heading_error) <= angle_tolerance_rad;
}

namespace {

// A condition whose check is a function of the context, its parameters and whether it held at
// the previous frame. Every threshold has hysteresis: a condition that holds is let go of only
// beyond a margin, so that a robot rocking on a threshold (as on slow motors, with a frame or two
// of dead time) does not flip between two behaviours from one frame to the next. The memory is
// one frame long: a condition not checked at the previous frame starts afresh.
class Predicate final : public bt::ConditionNode {
 public:
  using Fn = std::function<bool(const RobotContext&, const bt::Params&, bool held)>;
  Predicate(const bt::Params& p, RobotContext& ctx, Fn fn)
      : params_(p), ctx_(ctx), fn_(std::move(fn)) {}

 protected:
  bool check() override {
    const std::int64_t frame = ctx_.world->frame;
    const bool held = held_ && frame == last_frame_ + 1;
    held_ = fn_(ctx_, params_, held);
    last_frame_ = frame;
    return held_;
  }

 private:
  bt::Params params_;
  RobotContext& ctx_;
  Fn fn_;
  bool held_ = false;
  std::int64_t last_frame_ = -2;
};

void add(bt::Factory<RobotContext>& f, std::string name, std::vector<bt::ParamSpec> params,
         std::string description, Predicate::Fn fn) {
  f.register_builder(
      {std::move(name), NodeKind::Condition, std::move(params), std::move(description)},
      [fn = std::move(fn)](const bt::Params& p, RobotContext& ctx) {
        return std::make_unique<Predicate>(p, ctx, fn);
      });
}

// The margin a condition that held keeps before it lets go ("hysteresis_m" and the like).
double held_margin(const bt::Params& p, const char* name, bool held) {
  return held ? p.get_double(name) : 0.0;
}

// Play resumed (GAME_ON) less than the leaf's window_s ago, and the set piece it resumed was
// `piece`.
bool resumed_after(const RobotContext& c, const bt::Params& p, Foul piece) {
  const GameState& g = c.world->game;
  return g.foul == Foul::GameOn && g.last_set_piece == piece &&
         g.since_command_s < p.get_double("window_s");
}

}  // namespace

void register_conditions(bt::Factory<RobotContext>& f) {
  const auto hyst_m = [](const char* fallback) {
    return bt::number_param("hysteresis_m",
                            "once true, stays true until this far past the threshold", fallback);
  };
  add(f, "BallFar",
      {bt::number_param("distance_m", "ball farther than this from the own goal centre"),
       hyst_m("0.05")},
      "the ball is far from the own goal",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        return c.ball().present &&
               distance(c.ball().position_m, c.field().own_goal_centre()) >
                   p.get_double("distance_m") - held_margin(p, "hysteresis_m", held);
      });
  add(f, "BallFast",
      {bt::number_param("speed_mps", "ball faster than this"),
       bt::number_param("hysteresis_mps", "once true, stays true until this much slower", "0.05")},
      "the ball moves fast", [](const RobotContext& c, const bt::Params& p, bool held) {
        return c.ball().present &&
               c.ball().velocity_mps.norm() >
                   p.get_double("speed_mps") - held_margin(p, "hysteresis_mps", held);
      });
  add(f, "BallTowardOwnGoal",
      {bt::number_param("margin_m", "beyond the goal posts that still counts"), hyst_m("0.03")},
      "the ball's line crosses the own goal line between the posts",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        const BallState& b = c.ball();
        if (!b.present) return false;
        const auto crossing =
            ball_line_crossing(b.position_m, b.velocity_mps, -c.field().half_length_m());
        return crossing && std::abs(crossing->first) <= c.field().goal_width_m / 2 +
                                                            p.get_double("margin_m") +
                                                            held_margin(p, "hysteresis_m", held);
      });
  add(f, "BallNearRobot",
      {bt::number_param("distance_m", "ball closer than this to the robot"), hyst_m("0.02")},
      "the ball is near this robot", [](const RobotContext& c, const bt::Params& p, bool held) {
        return c.ball().present &&
               distance(c.ball().position_m, c.self().pose.position_m) <
                   p.get_double("distance_m") + held_margin(p, "hysteresis_m", held);
      });
  add(f, "OpponentNearBall",
      {bt::number_param("distance_m", "an opponent closer than this to the ball"),
       hyst_m("0.03"),
       {.name = "count",
        .type = bt::ParamType::Int,
        .description = "at least this many opponents (2: a scrum at the ball)",
        .fallback = "1",
        .min = 1,
        .max = 11}},
      "at least `count` opponents are near the ball",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        if (!c.ball().present) return false;
        const double d = p.get_double("distance_m") + held_margin(p, "hysteresis_m", held);
        return c.opponents_near_ball(d) >= p.get_int("count");
      });
  add(f, "BallInAllyGoalArea", {bt::number_param("margin_m", "grows the area"), hyst_m("0.03")},
      "the ball is inside the own goal area (a second defender there is a penalty)",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        return c.ball().present &&
               c.field().in_own_goal_area(
                   c.ball().position_m,
                   p.get_double("margin_m") + held_margin(p, "hysteresis_m", held));
      });
  add(f, "BallInCornerQuadrant",
      {bt::number_param("depth_m", "from the end wall"),
       bt::number_param("width_m", "from the side wall"), hyst_m("0.03")},
      "the ball is in one of the four corners of the field",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        const Vec2 b = c.ball().position_m;
        const double h = held_margin(p, "hysteresis_m", held);
        return c.ball().present &&
               std::abs(b.x) > c.field().half_length_m() - p.get_double("depth_m") - h &&
               std::abs(b.y) > c.field().half_width_m() - p.get_double("width_m") - h;
      });
  add(f, "BallAgainstSideWall",
      {bt::number_param("distance_m", "ball centre at most this far from a side wall", "0.05"),
       bt::number_param("corner_m",
                        "not within this of an end wall (a corner: BallInCornerQuadrant)", "0.15"),
       hyst_m("0.02")},
      "the ball is pinned against a side wall, away from the corners",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        const Vec2 b = c.ball().position_m;
        const FieldGeometry& f = c.field();
        return c.ball().present &&
               f.half_width_m() - std::abs(b.y) <
                   p.get_double("distance_m") + held_margin(p, "hysteresis_m", held) &&
               std::abs(b.x) < f.half_length_m() - p.get_double("corner_m");
      });
  add(f, "BallInDefence",
      {[] {
         // A coordinate, not a distance: either half of the field.
         bt::ParamSpec line =
             bt::number_param("line_x_m", "the ball is behind this line (team frame)");
         line.min = -line.max;
         return line;
       }(),
       hyst_m("0.05")},
      "the ball is in the team's defensive zone",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        return c.ball().present && c.ball().position_m.x < p.get_double("line_x_m") +
                                                               held_margin(p, "hysteresis_m", held);
      });
  add(f, "RobotInGoal",
      {bt::number_param("depth_m", "from the own end wall"),
       bt::number_param("margin_m", "beyond the goal posts"), hyst_m("0.02")},
      "the robot is in front of its own goal",
      [](const RobotContext& c, const bt::Params& p, bool held) {
        const Vec2 r = c.self().pose.position_m;
        const double h = held_margin(p, "hysteresis_m", held);
        return r.x < -c.field().half_length_m() + p.get_double("depth_m") + h &&
               std::abs(r.y) < c.field().goal_width_m / 2 + p.get_double("margin_m") + h;
      });
  const std::vector<bt::ParamSpec> alignment = {
      bt::number_param("angle_tolerance_rad", "heading off the aim line"),
      bt::number_param("lateral_tolerance_m", "ball off the robot's line"),
      bt::number_param("max_distance_m", "robot at most this far behind the ball"),
      // A shot once aligned goes on until it clearly fails: the robot is let go of only beyond
      // these wider bounds (it rocks, and the ball moves, as the shot starts).
      bt::number_param("hold_angle_rad", "once aligned, heading off the aim line that still holds",
                       "0.6"),
      bt::number_param("hold_lateral_m", "once aligned, ball off the robot's line that still holds",
                       "0.06"),
      bt::number_param("hold_distance_m", "once aligned, distance behind the ball that still holds",
                       "0.30")};
  for (const auto& [name, aim] :
       {std::pair{"AlignedWithBallAndGoal", Aim::EnemyGoal},
        std::pair{"AlignedWithBallAndFarFromAllyGoal", Aim::FarFromAllyGoal}}) {
    add(f, name, alignment, "behind the ball, facing the aim",
        [aim = aim](const RobotContext& c, const bt::Params& p, bool held) {
          const char* angle = held ? "hold_angle_rad" : "angle_tolerance_rad";
          const char* lateral = held ? "hold_lateral_m" : "lateral_tolerance_m";
          const char* dist = held ? "hold_distance_m" : "max_distance_m";
          return c.ball().present &&
                 aligned_with_ball(c.self(), c.ball(), aim_direction(*c.world, aim),
                                   p.get_double(angle), p.get_double(lateral), p.get_double(dist));
        });
  }
  add(f, "FreeBallRestart",
      {bt::number_param("window_s", "how long after GAME_ON the restart lasts")},
      "play has just resumed after a FREE_BALL",
      [](const RobotContext& c, const bt::Params& p, bool) {
        return resumed_after(c, p, Foul::FreeBall);
      });
  add(f, "PenaltyRestart",
      {bt::number_param("window_s", "how long after GAME_ON the kick lasts", "0.8")},
      "play has just resumed after a PENALTY_KICK of ours",
      [](const RobotContext& c, const bt::Params& p, bool) {
        return resumed_after(c, p, Foul::PenaltyKick) && c.world->game.last_set_piece_ours;
      });
}

}  // namespace vsss

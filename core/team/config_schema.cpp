#include "core/team/config_schema.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsss {

namespace {

using Type = ConfigKey::Type;

// The accessors: `Access` is a captureless generic lambda giving the field of a StrategyValues
// (const or not), so one line per key names where its value lives.
template <class T, class Access>
ConfigKey make_key(std::string_view section, std::string_view key, Type type, std::string_view unit,
                   double min, double max, bool min_exclusive, std::string_view meaning, Access) {
  ConfigKey k{section, key, type, unit, min, max, min_exclusive, meaning};
  k.get = [](const StrategyValues& v) -> ConfigValue { return T(Access{}(v)); };
  k.set = [](StrategyValues& v, const ConfigValue& x) {
    using Field = std::remove_reference_t<decltype(Access{}(v))>;
    Access{}(v) = static_cast<Field>(std::get<T>(x));
  };
  return k;
}

// A number in [min, max].
template <class Access>
ConfigKey number(std::string_view section, std::string_view key, std::string_view unit, double min,
                 double max, std::string_view meaning, Access a) {
  return make_key<double>(section, key, Type::Number, unit, min, max, false, meaning, a);
}
// A number in (0, max]: a size, a speed or a gain that must not be zero.
template <class Access>
ConfigKey positive(std::string_view section, std::string_view key, std::string_view unit,
                   double max, std::string_view meaning, Access a) {
  return make_key<double>(section, key, Type::Number, unit, 0.0, max, true, meaning, a);
}
template <class Access>
ConfigKey integer(std::string_view section, std::string_view key, std::string_view unit,
                  std::int64_t min, std::int64_t max, std::string_view meaning, Access a) {
  return make_key<std::int64_t>(section, key, Type::Integer, unit, static_cast<double>(min),
                                static_cast<double>(max), false, meaning, a);
}
template <class Access>
ConfigKey boolean(std::string_view section, std::string_view key, std::string_view meaning,
                  Access a) {
  return make_key<bool>(section, key, Type::Boolean, "", 0, 0, false, meaning, a);
}

// A file name, relative to the configuration directory.
template <class Access>
ConfigKey file_name(std::string_view section, std::string_view key, std::string_view meaning,
                    Access a) {
  return make_key<std::string>(section, key, Type::FileName, "", 0, 0, false, meaning, a);
}

std::vector<ConfigKey> make_schema() {
  // Ranges: what can make sense on a VSSS field (1.5 x 1.3 m, robots 7.5 cm, camera 60 Hz),
  // generous enough for any experiment, tight enough that nonsense (a zero wheel, a 10 m
  // obstacle) is refused before it plays.
  std::vector<ConfigKey> s = {
      file_name(
          "trees", "goalkeeper", "the goalkeeper's tree (docs/tree-format.md)",
          [](auto& v) -> auto& { return v.goalkeeper_tree; }),
      file_name(
          "trees", "main", "the main attacker's tree",
          [](auto& v) -> auto& { return v.main_tree; }),
      file_name(
          "trees", "assistant", "the assistant's tree",
          [](auto& v) -> auto& { return v.assistant_tree; }),
      file_name(
          "positioning", "assistant",
          "the assistant's trained positions (docs/positioning-format.md)",
          [](auto& v) -> auto& { return v.assistant_positions; }),
      file_name(
          "positioning", "main_wait", "where the main waits while it may not touch the ball",
          [](auto& v) -> auto& { return v.main_wait_positions; }),
  };
  ConfigKey formation{
      "coach",     "formation",
      Type::Roles, "",
      1,           kMaxFormationRoles,
      false,       "the roles to fill, by priority; any mix (three mains is allowed)"};
  formation.get = [](const StrategyValues& v) -> ConfigValue {
    std::vector<std::string> names;
    for (const Role r : v.coach.formation) names.emplace_back(to_string(r));
    return names;
  };
  formation.set = [](StrategyValues& v, const ConfigValue& x) {
    v.coach.formation.clear();
    for (const std::string& name : std::get<std::vector<std::string>>(x))
      v.coach.formation.push_back(*role_from_string(name));  // check() accepted every name
  };
  s.push_back(formation);
  const std::vector<ConfigKey> coach = {
      number(
          "coach", "switch_margin_s", "s", 0, 10,
          "a challenger must get behind the ball this much sooner to take the main role",
          [](auto& v) -> auto& { return v.coach.switch_margin_s; }),
      number(
          "coach", "goalkeeper_switch_margin_m", "m", 0, 2,
          "... or be this much nearer the own goal to take the goalkeeper's",
          [](auto& v) -> auto& { return v.coach.goalkeeper_switch_margin_m; }),
      number(
          "coach", "min_role_time_s", "s", 0, 60, "no robot changes role again sooner than this",
          [](auto& v) -> auto& { return v.coach.min_role_time_s; }),
      positive(
          "coach", "cruise_speed_mps", "m/s", 5, "the speed of the time-to-ball estimate",
          [](auto& v) -> auto& { return v.coach.cruise_speed_mps; }),
      positive(
          "coach", "turn_speed_radps", "rad/s", 100, "the turn rate of the time-to-ball estimate",
          [](auto& v) -> auto& { return v.coach.turn_speed_radps; }),
      number(
          "coach", "approach_behind_ball_m", "m", 0, 1,
          "the estimate measures the way to this point behind the ball on its line to the "
          "enemy goal",
          [](auto& v) -> auto& { return v.coach.approach_behind_ball_m; }),
      number(
          "coach", "around_ball_detour_m", "m", 0, 2,
          "added for a robot ahead of the ball, which must go around it",
          [](auto& v) -> auto& { return v.coach.around_ball_detour_m; }),
  };
  const std::vector<ConfigKey> control = {
      positive(
          "control", "wheel_radius_m", "m", 0.1, "converts wheel surface speed to rad/s",
          [](auto& v) -> auto& { return v.control.wheel_radius_m; }),
      positive(
          "control", "half_track_m", "m", 0.1, "wheel to centre",
          [](auto& v) -> auto& { return v.control.half_track_m; }),
      positive(
          "control", "max_wheel_radps", "rad/s", 1000,
          "each wheel's command saturates here (both scaled alike, keeping the curvature)",
          [](auto& v) -> auto& { return v.control.max_wheel_radps; }),
      positive(
          "control", "max_speed_mps", "m/s", 5, "cruising speed when a leaf names none",
          [](auto& v) -> auto& { return v.control.max_speed_mps; }),
      positive(
          "control", "heading_gain", "1/s", 100, "turn rate per radian of heading error",
          [](auto& v) -> auto& { return v.control.heading_gain; }),
      positive(
          "control", "max_turn_radps", "rad/s", 100, "the turn rate control commands at most",
          [](auto& v) -> auto& { return v.control.max_turn_radps; }),
      positive(
          "control", "lookahead_m", "m", 1, "pure-pursuit look-ahead along a path",
          [](auto& v) -> auto& { return v.control.lookahead_m; }),
      positive(
          "control", "arrive_radius_m", "m", 0.5, "within this a target is reached",
          [](auto& v) -> auto& { return v.control.arrive_radius_m; }),
      number(
          "control", "slow_radius_m", "m", 0, 2,
          "slow down inside this distance of the final target",
          [](auto& v) -> auto& { return v.control.slow_radius_m; }),
      positive(
          "control", "align_tolerance_rad", "rad", std::numbers::pi,
          "a final heading is reached within this (either end of the robot)",
          [](auto& v) -> auto& { return v.control.align_tolerance_rad; }),
      // The univector field of approaches (core/control/univector_field.h, Lim et al. 2008).
      positive(
          "control", "field_de_m", "m", 0.5,
          "univector field: radius of the spirals' limit circles (de)",
          [](auto& v) -> auto& { return v.control.field.de_m; }),
      positive(
          "control", "field_kr_m", "m", 0.5,
          "univector field: how gently a spiral turns in from far away (Kr)",
          [](auto& v) -> auto& { return v.control.field.kr_m; }),
      number(
          "control", "field_k0_s", "s", 0, 2,
          "univector field: how far ahead an obstacle's relative motion counts (K0)",
          [](auto& v) -> auto& { return v.control.field.k0_s; }),
      number(
          "control", "field_dmin_m", "m", 0, 0.5,
          "univector field: within this of an obstacle, only avoid it",
          [](auto& v) -> auto& { return v.control.field.dmin_m; }),
      positive(
          "control", "field_delta_m", "m", 0.5,
          "univector field: width of the Gaussian that blends avoidance in beyond dmin",
          [](auto& v) -> auto& { return v.control.field.delta_m; }),
      number(
          "control", "field_lookahead_s", "s", 0, 1,
          "the field is read where the robot will be this long ahead (camera and radio delays)",
          [](auto& v) -> auto& { return v.control.field_lookahead_s; }),
      positive(
          "control", "curvature_step_m", "m", 0.2,
          "the field's bend, fed forward into the turn rate, is measured over this step",
          [](auto& v) -> auto& { return v.control.curvature_step_m; }),
      positive(
          "control", "min_turn_radius_m", "m", 1,
          "the bend fed forward is at most that of a circle of this radius",
          [](auto& v) -> auto& { return v.control.min_turn_radius_m; }),
      number(
          "control", "moving_mps", "m/s", 0, 5,
          "a robot moving faster than this one way (forwards or backwards; every approach, and the "
          "goalkeeper's and the assistant's paths and targets) ...",
          [](auto& v) -> auto& { return v.control.moving_mps; }),
      number(
          "control", "reverse_hysteresis_rad", "rad", 0, std::numbers::pi / 2,
          "... keeps that way until the field, its path or its target is this far past its side",
          [](auto& v) -> auto& { return v.control.reverse_hysteresis_rad; }),
  };
  ConfigKey algorithm{"planning",
                      "algorithm",
                      Type::Choice,
                      "",
                      0,
                      0,
                      false,
                      "\"RRT\" (LaValle 1998) or \"RRTConnect\" (Kuffner and LaValle 2000)",
                      "RRT|RRTConnect"};
  algorithm.get = [](const StrategyValues& v) -> ConfigValue {
    return std::string(v.planning.algorithm == PlannerSettings::Algorithm::Rrt ? "RRT"
                                                                               : "RRTConnect");
  };
  algorithm.set = [](StrategyValues& v, const ConfigValue& x) {
    v.planning.algorithm = std::get<std::string>(x) == "RRT"
                               ? PlannerSettings::Algorithm::Rrt
                               : PlannerSettings::Algorithm::RrtConnect;
  };
  const std::vector<ConfigKey> planning = {
      algorithm,
      integer(
          "planning", "max_iterations", "", 1, 1'000'000,
          "cap per call: an iteration count, never a time, so a slow machine decides the same",
          [](auto& v) -> auto& { return v.planning.max_iterations; }),
      positive(
          "planning", "range_m", "m", 2, "longest edge one extension adds",
          [](auto& v) -> auto& { return v.planning.range_m; }),
      number(
          "planning", "goal_bias", "", 0, 1, "RRT only: probability of sampling the goal",
          [](auto& v) -> auto& { return v.planning.goal_bias; }),
      positive(
          "planning", "goal_tolerance_m", "m", 0.5,
          "RRT only: a vertex this close reaches the goal",
          [](auto& v) -> auto& { return v.planning.goal_tolerance_m; }),
      boolean(
          "planning", "shortcut", "greedy line-of-sight shortcut of the path",
          [](auto& v) -> auto& { return v.planning.shortcut; }),
  };
  const std::vector<ConfigKey> behaviour = {
      number(
          "behaviour", "robot_clearance_m", "m", 0, 0.2, "the robot's radius for planning",
          [](auto& v) -> auto& { return v.behaviour.robot_clearance_m; }),
      number(
          "behaviour", "obstacle_radius_m", "m", 0, 0.2, "another robot's radius as an obstacle",
          [](auto& v) -> auto& { return v.behaviour.obstacle_radius_m; }),
      number(
          "behaviour", "ball_obstacle_radius_m", "m", 0, 0.2,
          "keeps a path from hitting the ball from the wrong side",
          [](auto& v) -> auto& { return v.behaviour.ball_obstacle_radius_m; }),
      integer(
          "behaviour", "max_rrt_calls_per_robot", "", 0, 20,
          "per tick; a further request reuses the last path",
          [](auto& v) -> auto& { return v.behaviour.max_rrt_calls_per_robot; }),
      number(
          "behaviour", "own_goal_area_keep_out_m", "m", 0, 0.3,
          "non-goalkeepers never aim into the own goal area grown by this (a second defender "
          "inside is a penalty, docs/vsss-rules.md)",
          [](auto& v) -> auto& { return v.behaviour.own_goal_area_keep_out_m; }),
      number(
          "behaviour", "own_goal_area_exit_margin_m", "m", 0, 0.3,
          "one found inside leaves to a point this far beyond the grown area",
          [](auto& v) -> auto& { return v.behaviour.own_goal_area_exit_margin_m; }),
      number(
          "behaviour", "contest_radius_m", "m", 0, 0.5,
          "approaches by the univector field leave out robots this near the ball (contest it); an "
          "opponent this near a ball at the end wall makes GoalClear spin there, not push",
          [](auto& v) -> auto& { return v.behaviour.contest_radius_m; }),
      number(
          "behaviour", "wall_obstacle_m", "m", 0, 0.5,
          "... and take a wall as an obstacle unless the target is this near it",
          [](auto& v) -> auto& { return v.behaviour.wall_obstacle_m; }),
      number(
          "behaviour", "contact_offset_m", "m", 0, 0.3,
          "the field leads this far behind the ball, times how far from lined up the robot is",
          [](auto& v) -> auto& { return v.behaviour.contact_offset_m; }),
      number(
          "behaviour", "wall_clearance_m", "m", 0, 0.2,
          "a ball at a side wall is met this far beyond the robot's half width from the wall",
          [](auto& v) -> auto& { return v.behaviour.wall_clearance_m; }),
      number(
          "behaviour", "approach_slow_m", "m", 0, 1,
          "within this of the ball an approach slows down unless lined up behind it ...",
          [](auto& v) -> auto& { return v.behaviour.approach_slow_m; }),
      number(
          "behaviour", "approach_min_share", "", 0, 1,
          "... to this share of its speed when beside or ahead of the ball",
          [](auto& v) -> auto& { return v.behaviour.approach_min_share; }),
      number(
          "behaviour", "ball_avoid_angle_rad", "rad", 0, std::numbers::pi,
          "an approach further than this off the line behind the ball keeps off it (0: never)",
          [](auto& v) -> auto& { return v.behaviour.ball_avoid_angle_rad; }),
      positive(
          "behaviour", "stuck_window_s", "s", 10,
          "the Stuck condition: over this long (core/behaviours/progress_monitor.h) ...",
          [](auto& v) -> auto& { return v.behaviour.progress.window_s; }),
      number(
          "behaviour", "stuck_travel_m", "m", 0, 1,
          "... the robot stayed within this of where it was ...",
          [](auto& v) -> auto& { return v.behaviour.progress.max_travel_m; }),
      number(
          "behaviour", "stuck_turn_rad", "rad", 0, std::numbers::pi,
          "... (a held spin, where a tree's Stuck asks for it: and its heading within this) ...",
          [](auto& v) -> auto& { return v.behaviour.progress.max_turn_rad; }),
      number(
          "behaviour", "stuck_drive_radps", "rad/s", 0, 1000,
          "... while its mean wheel speed (a held spin: its faster wheel's) was above this ...",
          [](auto& v) -> auto& { return v.behaviour.progress.min_drive_radps; }),
      number(
          "behaviour", "stuck_driving_share", "", 0, 1, "... in this share of the window's frames",
          [](auto& v) -> auto& { return v.behaviour.progress.min_driving_share; }),
      number(
          "behaviour", "recovery_s", "s", 0, 10,
          "how long a BackOff lasts once started (the robot counts as stuck meanwhile)",
          [](auto& v) -> auto& { return v.behaviour.progress.recovery_s; }),
  };
  // The world model: docs/world-model.md says what each model and number is for. Sigmas are
  // standard deviations: measurement noise is what vision reports, process noise the white
  // acceleration the filters allow between two frames.
  const std::vector<ConfigKey> world = {
      integer(
          "world", "max_frames_unseen", "frames", 0, 600,
          "a track without a usable detection is predicted this long, then the object is absent",
          [](auto& v) -> auto& { return v.world.max_frames_unseen; }),
      number(
          "world", "field_margin_m", "m", 0, 1,
          "a coordinate this far beyond the walls (the back of the goals for x) is rejected as "
          "invalid, like NaN",
          [](auto& v) -> auto& { return v.world.field_margin_m; }),
      integer(
          "world", "vision_latency_frames", "frames", 0, kMaxHorizonFrames,
          "frames between the image and its delivery (our simulator: `--noise latency=K`; real "
          "cameras 1 to 4)",
          [](auto& v) -> auto& { return v.world.vision_latency_frames; }),
      integer(
          "world", "command_delay_frames", "frames", 0, kMaxHorizonFrames,
          "frames between sending a wheel command and its first effect, 0 for a command that "
          "moves the robot in the next frame (FIRASim and our simulator's `firasim` profile: 1, "
          "their first motion in the second frame after; `legacy`: 0); the shipped 2 is that 1 "
          "and a frame of lead, which played better (docs/world-model.md)",
          [](auto& v) -> auto& { return v.world.command_delay_frames; }),
      boolean(
          "world", "estimate_delay",
          "measure the horizon (latency plus dead time) from the own robots' response to their "
          "commands, the two figures above its prior (core/world/delay_estimator.h)",
          [](auto& v) -> auto& { return v.world.delay.estimate; }),
      integer(
          "world", "delay_max_frames", "frames", 0, kMaxHorizonFrames,
          "the estimate's candidates: 0 to this many frames",
          [](auto& v) -> auto& { return v.world.delay.max_frames; }),
      integer(
          "world", "delay_window_frames", "frames", 1, 600,
          "the estimate weighs the evidence of this many frames",
          [](auto& v) -> auto& { return v.world.delay.window_frames; }),
      number(
          "world", "delay_prior_cost", "", 0, 1000,
          "the estimate's cost per frame away from the configured horizon (what keeps it without "
          "evidence)",
          [](auto& v) -> auto& { return v.world.delay.prior_cost; }),
      integer(
          "world", "delay_lead_frames", "frames", 0, kMaxHorizonFrames,
          "the state is predicted this many frames past the measured delay",
          [](auto& v) -> auto& { return v.world.delay.lead_frames; }),
      integer(
          "world", "filter_memory_frames", "frames", 10, 3600,
          "each of a track's two filters restarts this often (the memory bound of "
          "docs/world-model.md)",
          [](auto& v) -> auto& { return v.world.filter_memory_frames; }),
      integer(
          "world", "confirm_frames", "detections", 1, 30,
          "consistent detections outside the gate that make a jump real",
          [](auto& v) -> auto& { return v.world.confirm_frames; }),
      positive(
          "world", "ball_position_sigma_m", "m", 1,
          "measurement noise of the ball's position, per coordinate",
          [](auto& v) -> auto& { return v.world.ball_position_sigma_m; }),
      positive(
          "world", "ball_velocity_sigma_mps", "m/s", 10,
          "measurement noise of a reported ball velocity",
          [](auto& v) -> auto& { return v.world.ball_velocity_sigma_mps; }),
      positive(
          "world", "ball_accel_sigma_mps2", "m/s^2", 1000,
          "process noise: the ball's unmodelled acceleration (pushes, dribbles)",
          [](auto& v) -> auto& { return v.world.ball_accel_sigma_mps2; }),
      positive(
          "world", "ball_initial_speed_sigma_mps", "m/s", 100,
          "the speed a filter started on one detection allows for",
          [](auto& v) -> auto& { return v.world.ball_initial_speed_sigma_mps; }),
      positive(
          "world", "ball_gate_chi2", "", 1e6,
          "the gate: squared Mahalanobis distance of the position innovation (2 degrees of "
          "freedom; about 4 sigma, 3.4e-4 of good detections)",
          [](auto& v) -> auto& { return v.world.ball_gate_chi2; }),
      number(
          "world", "ball_decel_mps2", "m/s^2", 0, 10, "rolling deceleration (FIRASim, measured)",
          [](auto& v) -> auto& { return v.world.ball_decel_mps2; }),
      number(
          "world", "ball_wall_restitution", "", 0, 1,
          "the ball's speed across a wall after a bounce, as a fraction (FIRASim, measured)",
          [](auto& v) -> auto& { return v.world.ball_wall_restitution; }),
      positive(
          "world", "robot_position_sigma_m", "m", 1, "measurement noise of a robot's position",
          [](auto& v) -> auto& { return v.world.robot_position_sigma_m; }),
      positive(
          "world", "robot_heading_sigma_rad", "rad", std::numbers::pi, "... of its heading",
          [](auto& v) -> auto& { return v.world.robot_heading_sigma_rad; }),
      positive(
          "world", "robot_velocity_sigma_mps", "m/s", 10, "... of a reported velocity",
          [](auto& v) -> auto& { return v.world.robot_velocity_sigma_mps; }),
      positive(
          "world", "robot_turn_rate_sigma_radps", "rad/s", 100, "... of a reported turn rate",
          [](auto& v) -> auto& { return v.world.robot_turn_rate_sigma_radps; }),
      positive(
          "world", "robot_accel_sigma_mps2", "m/s^2", 1000,
          "process noise: unmodelled acceleration (the drive: 1.26 up, 6 braking; collisions)",
          [](auto& v) -> auto& { return v.world.robot_accel_sigma_mps2; }),
      positive(
          "world", "robot_angular_accel_sigma_radps2", "rad/s^2", 10000,
          "process noise of the turn rate",
          [](auto& v) -> auto& { return v.world.robot_angular_accel_sigma_radps2; }),
      positive(
          "world", "robot_initial_speed_sigma_mps", "m/s", 100,
          "what a filter started on one detection allows for",
          [](auto& v) -> auto& { return v.world.robot_initial_speed_sigma_mps; }),
      positive(
          "world", "robot_initial_turn_rate_sigma_radps", "rad/s", 1000, "... for the turn rate",
          [](auto& v) -> auto& { return v.world.robot_initial_turn_rate_sigma_radps; }),
      positive(
          "world", "robot_gate_chi2", "", 1e6,
          "the gate on position and heading (3 degrees of freedom; about 1.7e-4 of good "
          "detections)",
          [](auto& v) -> auto& { return v.world.robot_gate_chi2; }),
      positive(
          "world", "robot_accel_mps2", "m/s^2", 100,
          "own robots, predicted ahead: a wheel's ground speed approaching its commanded one "
          "(FIRASim, measured)",
          [](auto& v) -> auto& { return v.world.robot_accel_mps2; }),
      positive(
          "world", "robot_brake_mps2", "m/s^2", 100, "... slowing down",
          [](auto& v) -> auto& { return v.world.robot_brake_mps2; }),
  };
  ConfigKey smoothing = number(
      "world", "velocity_smoothing", "", 0, 1,
      "replaced by the Kalman filters; accepted for old match logs",
      [](auto& v) -> auto& { return v.velocity_smoothing; });
  smoothing.obsolete = true;
  for (const auto* part : {&coach, &control, &planning, &behaviour, &world})
    s.insert(s.end(), part->begin(), part->end());
  s.push_back(smoothing);
  return s;
}

std::string number_text(double x) {
  return fmt::format("{}", x);
}

}  // namespace

std::span<const ConfigKey> config_schema() {
  static const std::vector<ConfigKey> schema = make_schema();  // immutable once built
  return schema;
}

std::vector<std::string_view> config_sections() {
  std::vector<std::string_view> out;
  for (const ConfigKey& k : config_schema())
    if (std::find(out.begin(), out.end(), k.section) == out.end()) out.push_back(k.section);
  return out;
}

const ConfigKey* find_config_key(std::string_view section, std::string_view key) {
  for (const ConfigKey& k : config_schema())
    if (k.section == section && k.key == key) return &k;
  return nullptr;
}

std::string config_value_text(const ConfigValue& v) {
  struct Text {
    std::string operator()(double x) const { return number_text(x); }
    std::string operator()(std::int64_t x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return "\"" + x + "\""; }
    std::string operator()(const std::vector<std::string>& xs) const {
      std::string out = "[";
      for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", \"" : "\"") + xs[i] + "\"";
      return out + "]";
    }
  };
  return std::visit(Text{}, v);
}

std::string ConfigKey::rule() const {
  const std::string u = unit.empty() ? std::string() : fmt::format(" {}", unit);
  switch (type) {
    case Type::Number:
      if (min_exclusive)
        return fmt::format("a number > {} and <= {}{}", number_text(min), number_text(max), u);
      return fmt::format("a number from {} to {}{}", number_text(min), number_text(max), u);
    case Type::Integer:
      return fmt::format("an integer from {} to {}{}", number_text(min), number_text(max), u);
    case Type::Boolean: return "true or false";
    case Type::FileName: return "a file name in the configuration directory";
    case Type::Choice: {
      std::string out = "one of";
      std::string_view rest = choices;
      for (bool first = true; !rest.empty(); first = false) {
        const auto bar = rest.find('|');
        out += fmt::format("{} \"{}\"", first ? "" : ",", rest.substr(0, bar));
        rest = bar == std::string_view::npos ? std::string_view() : rest.substr(bar + 1);
      }
      return out;
    }
    case Type::Roles:
      return fmt::format(
          "a list of 1 to {} roles (\"goalkeeper\", \"main\", \"assistant\"), at most one "
          "goalkeeper",
          kMaxFormationRoles);
  }
  return "";
}

std::string ConfigKey::check(const ConfigValue& v) const {
  const auto bad = [&] { return "must be " + rule() + " (is " + config_value_text(v) + ")"; };
  switch (type) {
    case Type::Number: {
      const double x = std::get<double>(v);
      const bool ok = std::isfinite(x) && (min_exclusive ? x > min : x >= min) && x <= max;
      return ok ? "" : bad();
    }
    case Type::Integer: {
      const std::int64_t x = std::get<std::int64_t>(v);
      return static_cast<double>(x) >= min && static_cast<double>(x) <= max ? "" : bad();
    }
    case Type::Boolean: return "";
    case Type::FileName: {
      const std::string& name = std::get<std::string>(v);
      // The trees and samples are copied into every match log by name: a name must stay inside
      // the directory for that copy to be the team's whole configuration.
      const bool ok = !name.empty() && name.front() != '/' &&
                      name.find("..") == std::string::npos && name.find('\\') == std::string::npos;
      return ok ? "" : bad();
    }
    case Type::Choice: {
      const std::string& x = std::get<std::string>(v);
      std::string_view rest = choices;
      while (!rest.empty()) {
        const auto bar = rest.find('|');
        if (rest.substr(0, bar) == x) return "";
        rest = bar == std::string_view::npos ? std::string_view() : rest.substr(bar + 1);
      }
      return bad();
    }
    case Type::Roles: {
      const auto& names = std::get<std::vector<std::string>>(v);
      int goalkeepers = 0;
      for (const std::string& n : names) {
        const auto role = role_from_string(n);
        if (!role) return "has an unknown role \"" + n + "\": " + bad();
        goalkeepers += *role == Role::Goalkeeper;
      }
      const bool ok = !names.empty() && names.size() <= kMaxFormationRoles && goalkeepers <= 1;
      return ok ? "" : bad();
    }
  }
  return "";
}

std::string config_reference(const StrategyValues& shipped, bool markdown) {
  const StrategyValues defaults;
  std::string out;
  std::string_view section;
  for (const ConfigKey& k : config_schema()) {
    if (k.obsolete) continue;
    // A file name has no default: the key is required.
    const std::string d = k.type == ConfigKey::Type::FileName ? std::string("required")
                                                              : config_value_text(k.get(defaults));
    const std::string value = config_value_text(k.get(shipped));
    if (!markdown) {
      const std::string given = d == "required" ? d : "default " + d;
      out += fmt::format("{} = {} ({}): {}\n  {}\n", k.path(), value, given, k.rule(), k.meaning);
      continue;
    }
    if (k.section != section) {
      section = k.section;
      out += fmt::format(
          "{}## `{}`\n\n| key | default | shipped | valid | meaning |\n"
          "|---|---|---|---|---|\n",
          out.empty() ? "" : "\n", section);
    }
    const auto code = [](const std::string& x) { return x == "required" ? x : "`" + x + "`"; };
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", k.key, code(d), code(value), k.rule(),
                       k.meaning);
  }
  return out;
}

}  // namespace vsss

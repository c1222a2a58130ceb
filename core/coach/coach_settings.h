// The Coach's numbers (strategy.json, section "coach"): the formation it fills and the margins
// that keep roles from flickering.
#pragma once
#include <vector>

#include "core/trace/role.h"

namespace vsss {

struct CoachSettings {
  std::vector<Role> formation = {Role::Goalkeeper, Role::Main, Role::Assistant};
  double switch_margin_s = 0.25;             // a challenger must reach the ball this much sooner
  double goalkeeper_switch_margin_m = 0.15;  // ... or be this much nearer the own goal
  double min_role_time_s = 0.5;              // no robot changes role again sooner than this
  double cruise_speed_mps = 0.6;             // for the time-to-ball estimate
  double turn_speed_radps = 6.0;
  // The time-to-ball estimate measures the way to this point behind the ball on its line to
  // the enemy goal (where the main's approach ends), plus this detour for a robot that stands
  // ahead of the ball and must go around it.
  double approach_behind_ball_m = 0.08;
  double around_ball_detour_m = 0.15;
};

}  // namespace vsss

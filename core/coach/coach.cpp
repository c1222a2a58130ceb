#include "core/coach/coach.h"

#include <fmt/core.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/behaviours/conditions.h"
#include "core/geometry/angle.h"

namespace vsss {

RoleCosts Coach::costs_of(const WorldState& w, const RobotState& r) const {
  RoleCosts c;
  c.robot_id = r.id;
  c.to_own_goal_m = distance(r.pose.position_m, w.field.own_goal_centre());
  if (!w.ball.present) {
    c.to_ball_s = distance(r.pose.position_m, {0, 0}) / settings_.cruise_speed_mps;
    return c;
  }
  // Time to get behind the ball, aimed at the enemy goal: the drive plus the turn onto the
  // approach line (either end of the robot may lead).
  const Vec2 aim = aim_direction(w, Aim::EnemyGoal);
  const Vec2 behind = w.ball.position_m - aim * settings_.approach_behind_ball_m;
  const Vec2 to_behind = behind - r.pose.position_m;
  double turn = std::abs(angle_difference_rad(to_behind.angle_rad(), r.pose.heading_rad));
  turn = std::min(turn, std::numbers::pi - turn);
  // A robot ahead of the ball must go around it.
  const double detour =
      (r.pose.position_m - w.ball.position_m).dot(aim) > 0 ? settings_.around_ball_detour_m : 0.0;
  c.to_ball_s =
      (to_behind.norm() + detour) / settings_.cruise_speed_mps + turn / settings_.turn_speed_radps;
  return c;
}

void Coach::resume(const std::vector<RoleSince>& roles) {
  role_.clear();
  changed_at_.clear();
  for (const RoleSince& r : roles) {
    role_[r.robot_id] = r.role;
    changed_at_[r.robot_id] = r.since_s;
  }
}

bool Coach::may_switch(int robot_id, double now_s) const {
  const auto it = changed_at_.find(robot_id);
  return it == changed_at_.end() || now_s - it->second >= settings_.min_role_time_s;
}

void Coach::set_role(int robot_id, Role role, double now_s, std::string reason,
                     const std::vector<RoleCosts>& costs, std::vector<RoleSwitch>& switches) {
  const auto it = role_.find(robot_id);
  const bool known = it != role_.end();
  if (known && it->second == role) return;
  switches.push_back({robot_id, known ? it->second : role, role, std::move(reason), costs});
  role_[robot_id] = role;
  changed_at_[robot_id] = now_s;
}

std::vector<Role> Coach::assign(const WorldState& w, std::vector<RoleSwitch>& switches) {
  const double now = w.time_s;
  std::vector<const RobotState*> present;
  for (const RobotState& r : w.allies)
    if (r.present) present.push_back(&r);
  std::vector<RoleCosts> costs;
  for (const RobotState* r : present) costs.push_back(costs_of(w, *r));
  auto cost = [&](int id) -> const RoleCosts& {
    for (const RoleCosts& c : costs)
      if (c.robot_id == id) return c;
    return costs.front();
  };
  auto current = [&](int id) -> std::optional<Role> {
    const auto it = role_.find(id);
    return it == role_.end() ? std::nullopt : std::optional<Role>(it->second);
  };

  // The roles to fill, in priority order: the formation's first entries, one per robot present.
  std::vector<Role> wanted = settings_.formation;
  std::stable_sort(wanted.begin(), wanted.end(),
                   [](Role a, Role b) { return static_cast<int>(a) < static_cast<int>(b); });
  if (wanted.size() > present.size()) wanted.resize(present.size());
  const int goalkeepers =
      static_cast<int>(std::count(wanted.begin(), wanted.end(), Role::Goalkeeper));
  const int mains = static_cast<int>(std::count(wanted.begin(), wanted.end(), Role::Main));

  std::vector<int> free_ids;
  for (const RobotState* r : present) free_ids.push_back(r->id);
  std::map<int, std::string> reasons;
  std::map<int, Role> decided;
  auto take = [&](int id, Role role, std::string reason) {
    decided[id] = role;
    reasons[id] = std::move(reason);
    free_ids.erase(std::find(free_ids.begin(), free_ids.end(), id));
  };

  // Goalkeeper: the robot nearest the own goal; the current one stays unless another is nearer
  // by the margin.
  for (int g = 0; g < goalkeepers; ++g) {
    int best = free_ids.front();
    for (int id : free_ids)
      if (cost(id).to_own_goal_m < cost(best).to_own_goal_m) best = id;
    int keeper = best;
    for (int id : free_ids) {
      if (current(id) != Role::Goalkeeper || id == best) continue;
      const bool clearly_better =
          cost(best).to_own_goal_m + settings_.goalkeeper_switch_margin_m < cost(id).to_own_goal_m;
      if (!clearly_better || !may_switch(id, now) || !may_switch(best, now)) keeper = id;
    }
    take(keeper, Role::Goalkeeper,
         fmt::format("robot {} is {:.2f} m from the own goal, the nearest", keeper,
                     cost(keeper).to_own_goal_m));
  }

  // Mains: the robots that get behind the ball soonest; a current main keeps the role unless a
  // challenger is sooner by the margin.
  std::vector<int> by_time = free_ids;
  std::stable_sort(by_time.begin(), by_time.end(),
                   [&](int a, int b) { return cost(a).to_ball_s < cost(b).to_ball_s; });
  std::vector<int> chosen;
  for (int id : by_time)
    if (current(id) == Role::Main && static_cast<int>(chosen.size()) < mains) chosen.push_back(id);
  for (int id : by_time)
    if (static_cast<int>(chosen.size()) < mains &&
        std::find(chosen.begin(), chosen.end(), id) == chosen.end())
      chosen.push_back(id);
  for (int challenger : by_time) {
    if (std::find(chosen.begin(), chosen.end(), challenger) != chosen.end()) continue;
    // The slowest chosen main is the one a challenger may replace.
    auto slowest = std::max_element(chosen.begin(), chosen.end(), [&](int a, int b) {
      return cost(a).to_ball_s < cost(b).to_ball_s;
    });
    if (slowest == chosen.end()) break;
    if (cost(challenger).to_ball_s + settings_.switch_margin_s < cost(*slowest).to_ball_s &&
        may_switch(challenger, now) && may_switch(*slowest, now))
      *slowest = challenger;
  }
  for (int id : chosen) {
    std::string why =
        fmt::format("robot {} gets behind the ball in {:.2f} s", id, cost(id).to_ball_s);
    for (int other : free_ids)
      if (other != id && std::find(chosen.begin(), chosen.end(), other) == chosen.end())
        why += fmt::format(", robot {} in {:.2f} s", other, cost(other).to_ball_s);
    take(id, Role::Main, why);
  }
  for (int id : std::vector<int>(free_ids))
    take(id, Role::Assistant,
         fmt::format("robot {} is left to support (behind the ball in {:.2f} s)", id,
                     cost(id).to_ball_s));

  for (const auto& [id, role] : decided) {
    const auto before = current(id);
    std::string reason = reasons[id];
    if (!before) reason = "initial assignment: " + reason;
    set_role(id, role, now, reason, costs, switches);
  }
  // A robot the world model has lost gives its role up (the robots present share the roles
  // above): shown as an assistant, the role without a duty, so that no role is held twice, and
  // the switch is recorded both when it is lost and when it is back.
  for (const RobotState& r : w.allies) {
    const auto role = current(r.id);
    if (r.present || !role || *role == Role::Assistant) continue;
    set_role(r.id, Role::Assistant, now,
             fmt::format("robot {} is lost (not seen for {} frames): its role goes to the robots "
                         "present",
                         r.id, r.frames_unseen),
             costs, switches);
  }

  std::vector<Role> out;
  for (const RobotState& r : w.allies) {
    const auto it = role_.find(r.id);
    out.push_back(it == role_.end() ? Role::Assistant : it->second);
  }
  return out;
}

}  // namespace vsss

// The Coach (the source design's "Técnico"): at every tick it chooses which tree each robot runs,
// from the game situation and per-robot costs, with hysteresis so roles do not flicker. Roles are
// never fixed to robots; any mix the formation names is allowed (three mains included). Every
// switch is recorded with the costs that decided it.
#pragma once
#include <map>
#include <vector>

#include "core/coach/coach_settings.h"
#include "core/trace/tick_trace.h"
#include "core/world/world_state.h"

namespace vsss {

// A robot's role and since when it has held it, match time.
struct RoleSince {
  int robot_id = 0;
  Role role = Role::Assistant;
  double since_s = 0.0;
};

class Coach {
 public:
  explicit Coach(CoachSettings settings) : settings_(std::move(settings)) {}

  // One role per ally (world.allies order; a robot the world model has lost gives its role up
  // and is shown as an assistant);
  // switches made this tick are appended to `switches`.
  std::vector<Role> assign(const WorldState& world, std::vector<RoleSwitch>& switches);

  // Continue a match begun by another coach: the roles it had given and when each robot last
  // changed role (its whole state). Replay's warm start calls it before the first assign().
  void resume(const std::vector<RoleSince>& roles);
  // The costs this coach weighs for one robot.
  RoleCosts costs_of(const WorldState& world, const RobotState& robot) const;

 private:
  bool may_switch(int robot_id, double now_s) const;
  void set_role(int robot_id, Role role, double now_s, std::string reason,
                const std::vector<RoleCosts>& costs, std::vector<RoleSwitch>& switches);

  CoachSettings settings_;
  std::map<int, Role> role_;          // by robot id
  std::map<int, double> changed_at_;  // when each robot last changed role, match time
};

}  // namespace vsss

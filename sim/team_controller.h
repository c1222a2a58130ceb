// Who plays a team in a simulated match: the strategy (`vsss`) or a baseline. The match runner
// sees only this interface, and gives each controller exactly what a live team would get: the
// vision frame and the referee command.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/referee/referee_command.h"
#include "core/referee/team_sides.h"
#include "core/team/team.h"
#include "core/team/team_kind.h"
#include "core/world/frame.h"

namespace vsss::sim {

class TeamController {
 public:
  virtual ~TeamController() = default;
  // One tick: a wheel command per robot id.
  virtual std::vector<std::pair<int, WheelCommand>> tick(const Frame& frame,
                                                         const RefereeCommand& referee) = 0;
  // The team's placement for a set piece; empty = let the referee place it.
  virtual std::vector<PlacedRobot> placement(const RefereeCommand& command, const Frame& frame) = 0;
  // The trace of the last tick, for teams that have one (the strategy).
  virtual const TickTrace* last_trace() const { return nullptr; }
  virtual const Team* team() const { return nullptr; }
  virtual TeamKind kind() const = 0;
};

// Makes a controller of `kind` (the registry of core/team/team_kind.h) playing on `sides` (each
// tick on the side of the referee command's half); `config` is used by the strategy only. Throws
// std::invalid_argument on a kind the simulator cannot play.
std::unique_ptr<TeamController> make_team_controller(const TeamKind& kind, TeamColor color,
                                                     TeamSides sides,
                                                     std::shared_ptr<const TeamConfig> config,
                                                     std::uint64_t match_seed, const Clock& clock);

}  // namespace vsss::sim

// The referee state the core receives with every tick: the VSSReferee command set
// (docs/protocols.md), with the same numeric values as the wire enums.
#pragma once
#include <optional>
#include <string_view>

#include "core/geometry/field_geometry.h"
#include "core/referee/team_color.h"

namespace vsss {

enum class Foul : int {
  FreeKick = 0,
  PenaltyKick = 1,
  GoalKick = 2,
  FreeBall = 3,
  Kickoff = 4,
  Stop = 5,
  GameOn = 6,
  Halt = 7,
};

enum class Half : int {
  None = 0,
  First = 1,
  Second = 2,
  OvertimeFirst = 3,
  OvertimeSecond = 4,
  PenaltyShootouts = 5,
};

struct RefereeCommand {
  Foul foul = Foul::Halt;
  TeamColor team = TeamColor::None;  // the team the foul is for (who kicks), or None
  Quadrant quadrant = Quadrant::None;
  double timestamp_s = 0.0;
  Half half = Half::None;

  bool operator==(const RefereeCommand&) const = default;
};

// Whether `next` is another command than `previous` or the same one sent again: the referee may
// stamp every packet of a command anew, so the timestamp does not count.
inline bool same_command(const RefereeCommand& previous, const RefereeCommand& next) {
  return previous.foul == next.foul && previous.team == next.team &&
         previous.quadrant == next.quadrant && previous.half == next.half;
}
// A set piece: a command that restarts play after a foul (not GAME_ON, STOP or HALT).
inline bool is_set_piece(Foul f) {
  return f != Foul::GameOn && f != Foul::Stop && f != Foul::Halt;
}

std::string_view to_string(Foul f);
std::string_view to_string(Half h);
std::optional<Foul> foul_from_string(std::string_view s);

}  // namespace vsss

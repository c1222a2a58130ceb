// The score as the referee implies it. VSSRef_Command carries no score and FIRASim's goals are
// unreliable (docs/protocols.md), but after a goal VSSReferee restarts with a KICKOFF for the team
// that conceded: a KICKOFF within a half, after that half's first, is a goal for the other
// team.
#pragma once
#include <optional>

#include "core/referee/referee_command.h"

namespace vsss::live {

class RefereeScore {
 public:
  // Feed each new command; returns the team that scored when `c` implies a goal.
  std::optional<TeamColor> update(const RefereeCommand& c);
  int yellow() const { return yellow_; }
  int blue() const { return blue_; }

 private:
  int yellow_ = 0, blue_ = 0;
  Half half_ = Half::None;
  bool kicked_off_this_half_ = false;
};

}  // namespace vsss::live

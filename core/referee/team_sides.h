// Which goal a team defends in which half. The rules (docs/vsss-rules.md) have the teams change
// ends at half time and again between the two overtime halves, so the side a team defends is a
// function of the half: the first half's side, turned round in SECOND_HALF and
// OVERTIME_SECOND_HALF when the match swaps. The overtime's first half is played on the first
// half's ends (the ends were changed back for it), and so are NO_HALF (no referee, or before
// it has named a half: the side the team was set up with) and PENALTY_SHOOTOUTS (the referee
// names no ends for them; the side the team was set up with is the one it knows).
#pragma once
#include "core/referee/referee_command.h"

namespace vsss {

// Whether `half` is played at the other ends than the first half in a match that swaps sides.
constexpr bool is_swapped_half(Half half) {
  return half == Half::Second || half == Half::OvertimeSecond;
}

struct TeamSides {
  bool first_half_defends_positive_x = false;  // the goal at +x in the first half
  bool swap_at_half = false;                   // the rules' change of ends, or one side throughout

  // The goal at +x (true) or at -x in `half`.
  constexpr bool defends_positive_x(Half half) const {
    return first_half_defends_positive_x != (swap_at_half && is_swapped_half(half));
  }
  bool operator==(const TeamSides&) const = default;
};

}  // namespace vsss

// Which goal each team of a recorded match defended at each frame. A team's sides are in its
// teams row (the first half's side and whether it changed ends at half time); the half of a
// frame is the half of the referee command in force at it, the one the teams played by. A sim
// log also marks each half's end with an event of kind "half" at the same frame; a live log has
// only the commands (VSSReferee's gameHalf), so they are what counts.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/referee/team_sides.h"
#include "replay/match_log.h"

namespace vsss::replay {

// The sides of `color` as the log records them; a colour the log has no team for gets FIRASim's
// default side (blue -x, yellow +x) throughout.
TeamSides recorded_sides(const MatchMetadata& meta, TeamColor color);

class RecordedSides {
 public:
  // `referee`: the log's commands in frame order (MatchLogReader::referee_commands()).
  RecordedSides(const MatchMetadata& meta,
                const std::vector<std::pair<std::int64_t, RefereeCommand>>& referee);

  // The half of the command in force at `frame`; NO_HALF before the first command.
  Half half_at(std::int64_t frame) const;
  bool defends_positive_x(TeamColor team, std::int64_t frame) const;
  // The team whose goal is at +x at `frame`, or in `half` (yellow or blue).
  TeamColor defender_of_positive_x(std::int64_t frame) const;
  TeamColor defender_of_positive_x_in(Half half) const;
  const TeamSides& sides(TeamColor team) const { return team == TeamColor::Blue ? blue_ : yellow_; }
  // Some team changes ends at half time and the log reaches a half played at the other ends.
  bool any_swapped_frames() const;

 private:
  TeamSides yellow_, blue_;
  std::vector<std::pair<std::int64_t, Half>> halves_;  // the frames where the half changes
};

}  // namespace vsss::replay

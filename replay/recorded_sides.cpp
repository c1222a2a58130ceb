#include "replay/recorded_sides.h"

#include <algorithm>

#include "replay/reexecution.h"

namespace vsss::replay {

TeamSides recorded_sides(const MatchMetadata& meta, TeamColor color) {
  const TeamInfo* t = find_team(meta, color);
  return t ? t->sides() : TeamSides{color == TeamColor::Yellow, false};
}

RecordedSides::RecordedSides(const MatchMetadata& meta,
                             const std::vector<std::pair<std::int64_t, RefereeCommand>>& referee)
    : yellow_(recorded_sides(meta, TeamColor::Yellow)),
      blue_(recorded_sides(meta, TeamColor::Blue)) {
  for (const auto& [frame, command] : referee)
    if (halves_.empty() || halves_.back().second != command.half)
      halves_.emplace_back(frame, command.half);
}

Half RecordedSides::half_at(std::int64_t frame) const {
  const auto it =
      std::upper_bound(halves_.begin(), halves_.end(), frame,
                       [](std::int64_t f, const auto& entry) { return f < entry.first; });
  return it == halves_.begin() ? Half::None : std::prev(it)->second;
}

bool RecordedSides::defends_positive_x(TeamColor team, std::int64_t frame) const {
  return sides(team).defends_positive_x(half_at(frame));
}

TeamColor RecordedSides::defender_of_positive_x(std::int64_t frame) const {
  return defender_of_positive_x_in(half_at(frame));
}

TeamColor RecordedSides::defender_of_positive_x_in(Half half) const {
  return yellow_.defends_positive_x(half) ? TeamColor::Yellow : TeamColor::Blue;
}

bool RecordedSides::any_swapped_frames() const {
  if (!yellow_.swap_at_half && !blue_.swap_at_half) return false;
  return std::any_of(halves_.begin(), halves_.end(),
                     [](const auto& entry) { return is_swapped_half(entry.second); });
}

}  // namespace vsss::replay

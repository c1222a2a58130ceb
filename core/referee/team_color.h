// The two teams of a match by colour, with the referee protocol's values (VSSRef Color: BLUE 0,
// YELLOW 1, NONE 2), and their one text form ("blue", "yellow").
#pragma once
#include <optional>
#include <string_view>

namespace vsss {

enum class TeamColor : int { Blue = 0, Yellow = 1, None = 2 };

inline TeamColor opponent_of(TeamColor c) {
  return c == TeamColor::Yellow ? TeamColor::Blue : TeamColor::Yellow;
}
// "blue", "yellow", "none".
const char* to_string(TeamColor c);
// "yellow" or "blue" (what a user types for a team); nullopt for anything else, "none" included.
std::optional<TeamColor> team_color_from_string(std::string_view s);

}  // namespace vsss

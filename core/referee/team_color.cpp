#include "core/referee/team_color.h"

namespace vsss {

const char* to_string(TeamColor c) {
  switch (c) {
    case TeamColor::Blue: return "blue";
    case TeamColor::Yellow: return "yellow";
    case TeamColor::None: break;
  }
  return "none";
}

std::optional<TeamColor> team_color_from_string(std::string_view s) {
  if (s == "yellow") return TeamColor::Yellow;
  if (s == "blue") return TeamColor::Blue;
  return std::nullopt;
}

}  // namespace vsss

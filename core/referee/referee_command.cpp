#include "core/referee/referee_command.h"

#include <array>

namespace vsss {

namespace {
constexpr std::array<std::string_view, 8> kFoulNames = {
    "FREE_KICK", "PENALTY_KICK", "GOAL_KICK", "FREE_BALL", "KICKOFF", "STOP", "GAME_ON", "HALT"};
constexpr std::array<std::string_view, 6> kHalfNames = {
    "NO_HALF",          "FIRST_HALF", "SECOND_HALF", "OVERTIME_FIRST_HALF", "OVERTIME_SECOND_HALF",
    "PENALTY_SHOOTOUTS"};
}  // namespace

std::string_view to_string(Foul f) {
  const auto i = static_cast<std::size_t>(f);
  return i < kFoulNames.size() ? kFoulNames[i] : "UNKNOWN";
}

std::string_view to_string(Half h) {
  const auto i = static_cast<std::size_t>(h);
  return i < kHalfNames.size() ? kHalfNames[i] : "UNKNOWN";
}

std::optional<Foul> foul_from_string(std::string_view s) {
  for (std::size_t i = 0; i < kFoulNames.size(); ++i)
    if (kFoulNames[i] == s) return static_cast<Foul>(i);
  return std::nullopt;
}

}  // namespace vsss

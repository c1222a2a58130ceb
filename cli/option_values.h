// The values several commands take, parsed one way everywhere: a team colour and a team kind.
// Each throws std::runtime_error naming the option and what it accepts.
#pragma once
#include <string>

#include "core/referee/team_color.h"
#include "core/team/team_kind.h"

namespace vsss::cli {

// "yellow" | "blue".
TeamColor parse_team_color(const std::string& value, const std::string& option = "--team");
// A kind the simulator plays (TeamKind::names()).
TeamKind parse_team_kind(const std::string& value, const std::string& option);

}  // namespace vsss::cli

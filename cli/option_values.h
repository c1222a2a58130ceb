// The values several commands take, parsed one way everywhere: a team colour and a team kind,
// each throwing std::runtime_error naming the option and what it accepts; and --force, which
// every command that writes an output takes (platform/output_path.h has its rule).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "core/referee/team_color.h"
#include "core/team/team_kind.h"

namespace vsss::cli {

// "yellow" | "blue".
TeamColor parse_team_color(const std::string& value, const std::string& option = "--team");
// A kind the simulator plays (TeamKind::names()).
TeamKind parse_team_kind(const std::string& value, const std::string& option);

// A check for a number option: a finite number (not nan, not inf) within [lo, hi], `unit` for the
// message and --help ("s", "ms", ""): CLI11's own range checks let NaN through.
CLI::Validator finite_in(double lo, double hi, const std::string& unit);
// The longest match or recording time an option takes (live --duration, video --from/--to):
// about 115 days, past any real use, so that a typo cannot ask for forever.
inline constexpr double kMaxTimeOptionS = 1e7;

// A check for a seed: a whole number from 0 to 2^64 - 1, digits only ("-1" would otherwise wrap
// round to 2^64 - 1).
CLI::Validator seed_value();

// --force: `replaced` (for --help, "an existing --out file") may be replaced; never anything
// but a regular file.
CLI::Option* add_force_flag(CLI::App& cmd, bool& force, const std::string& replaced);

}  // namespace vsss::cli

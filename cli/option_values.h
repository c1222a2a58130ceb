// The values several commands take, parsed one way everywhere: a team colour and a team kind,
// each throwing std::runtime_error naming the option and what it accepts; and --force, which
// every command that writes an output takes (platform/output_path.h has its rule).
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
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

// A check for a whole-number option within [lo, hi]: digits only (an optional leading '-' when
// lo is negative), so that a value beyond the option's type is refused in the project's words
// ("'99999999999' is not a whole number from 0 to 2147483647"), not CLI11's "Could not convert".
CLI::Validator whole_number_in(std::int64_t lo, std::int64_t hi);

// --force: `replaced` (for --help, "an existing --out file") may be replaced; never anything
// but a regular file.
CLI::Option* add_force_flag(CLI::App& cmd, bool& force, const std::string& replaced);

}  // namespace vsss::cli

// The SQL side of the match log: the schema (docs/log-format.md documents every table), the
// page size, the meta keys and the names the small tables use for enums.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/referee/referee_command.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"

namespace vsss::replay::detail {

// 8 KiB pages keep every table of a match at two b-tree levels (one root page written at the
// start of the file, leaves after it): a file cut short then loses only the rows cut off,
// whereas with deeper trees the late interior pages take earlier leaves with them. Format 1 had
// 32 KiB, which format 2's chunks (about 23 KB compressed, one to a page) would waste a fifth of.
inline constexpr int kPageSize = 8192;

// The whole schema (format 2), run once by the writer in one transaction.
extern const char* const kSchemaSql;

// Commands and robot ids kept as plain columns for the first robots of a tick; the rest (5 vs 5)
// live in the trace blob only.
inline constexpr int kRobotColumnSlots = 3;

// The key of a (team, frame) row in the tables that have one row per team tick; nullopt for a
// frame number whose key would overflow (only a damaged or forged row holds one: the reader
// compares a row's key with this, and a nullopt matches no key).
inline std::optional<std::int64_t> team_frame_id(std::int64_t frame, TeamColor team) {
  std::int64_t twice = 0;
  if (__builtin_mul_overflow(frame, 2, &twice)) return std::nullopt;
  return twice + static_cast<std::int64_t>(team);  // twice is even, so below INT64_MAX
}

// A REAL column keeps a double exactly unless it is NaN (stored as NULL) or -0.0 (stored as 0).
bool column_exact(double v);

std::optional<TeamColor> team_from_code(std::int64_t code);
std::optional<Role> role_from_code(std::int64_t code);
std::optional<Role> role_from_name(std::string_view name);
std::optional<Half> half_from_name(std::string_view name);

}  // namespace vsss::replay::detail

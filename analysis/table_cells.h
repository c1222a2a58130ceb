// Private to analysis/: short constructors for table cells, so that a row reads as a list of
// values and an int never silently becomes a double (or the reverse).
#pragma once
#include <cstdint>
#include <string>

#include "analysis/table.h"
#include "core/trace/tick_trace.h"
#include "core/trace/timing_summary.h"
#include "core/world/frame.h"

namespace vsss::analysis {

inline Cell int_cell(std::int64_t v) {
  return Cell{v};
}
inline Cell real_cell(double v) {
  return Cell{v};
}
inline Cell text_cell(std::string v) {
  return Cell{std::move(v)};
}
inline Cell bool_cell(bool v) {
  return Cell{std::int64_t{v ? 1 : 0}};
}
inline Cell team_cell(TeamColor c) {
  return Cell{std::string(to_string(c))};
}
inline Cell role_cell(Role r) {
  return Cell{std::string(to_string(r))};
}
// A summary statistic, empty when there was no sample.
inline Cell stat_cell(const TimingSummary& s, double v) {
  return s.count ? Cell{v} : Cell{std::monostate{}};
}

// Yellow first, then blue: the order of every per-team list of results.
inline int team_order(TeamColor c) {
  return c == TeamColor::Yellow ? 0 : c == TeamColor::Blue ? 1 : 2;
}

}  // namespace vsss::analysis

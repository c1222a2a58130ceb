// What a match log holds, as plain data: `vsss replay info` renders it as text or JSON, the
// viewer's /api/match serves it. Reading it scans the traces once, or reads the summary a format
// 2 log stores at close.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/clock/match_timing.h"
#include "replay/match_log.h"
#include "replay/match_log_reader.h"

namespace vsss::replay {

struct FinalScore {
  int yellow = 0;
  int blue = 0;
};
// The score the writer set at the end of the match; nullopt when absent (a log cut short) or
// damaged (not two whole numbers).
std::optional<FinalScore> recorded_final_score(const MatchLogReader& log);

// One team's traces, counted.
struct TraceCounts {
  std::int64_t traces = 0, switches = 0, rrt_calls = 0, rrt_trees = 0, over_budget = 0;
  std::int64_t last_tree_frame = -1;  // the last frame with an RRT call that grew a tree
};

struct LogSummary {
  std::string path;
  MatchMetadata meta;
  std::optional<FinalScore> score;
  std::int64_t frames = 0, first_frame = 0, last_frame = -1;
  double duration_s = 0.0;
  std::int64_t budget_ns = kTickBudgetNs;
  std::map<TeamColor, TraceCounts> traces;  // per team of the metadata
  std::int64_t referee_commands = 0;
  std::int64_t events = 0;
  std::map<std::string, int> events_by_kind;
  std::vector<std::string> damage;
};

LogSummary summarize_log(const MatchLogReader& log, std::int64_t budget_ns = kTickBudgetNs);
// The same, reading only the metadata, the small tables and the summary a format 2 log stores
// at close (under 0.1 s for a full match); a log without one (format 1, cut short, written with
// replaced items) or asked about another budget is read whole. Damage is then only what the
// metadata and small tables show: the chunks are not read (`vsss replay verify` reads them).
LogSummary summarize_log_file(const std::string& path, std::int64_t budget_ns = kTickBudgetNs);

std::string log_summary_text(const LogSummary& s);
std::string log_summary_json(const LogSummary& s);

}  // namespace vsss::replay

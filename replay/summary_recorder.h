// The summary a format 2 log stores at close (meta "summary", docs/log-format.md): the counts
// `vsss replay info` prints, so that info reads the metadata and this instead of every chunk.
// The writer counts what it wrote; apply_recorded_summary fills a LogSummary with what
// summarize_log would count on the whole log. Referee commands and events are small tables,
// which info reads anyway.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/trace/tick_trace.h"
#include "replay/log_summary.h"

namespace vsss::replay::detail {

class SummaryRecorder {
 public:
  void frame(std::int64_t number);
  void trace(TeamColor team, const TickTrace& t);
  // The JSON to store; nullopt when an item replaced an earlier one (frames or traces out of
  // order), which a reader's count would see differently: info then scans the log instead.
  std::optional<std::string> json() const;

 private:
  struct TraceFacts {
    std::int64_t frame;
    std::int64_t switches, rrt_calls, rrt_trees, last_tree_frame;
    bool over_budget;
  };
  std::vector<std::int64_t> frames_;
  std::vector<TraceFacts> traces_[2];
  bool in_order_ = true;
};

// Fills the counts of `s` that need every frame (frames, first and last frame, duration, the
// traces of each team s.traces has) from a stored summary; false, leaving `s` alone, when the
// JSON is not one the writer makes or was counted against another budget than s.budget_ns.
bool apply_recorded_summary(const std::string& json, LogSummary& s);

}  // namespace vsss::replay::detail

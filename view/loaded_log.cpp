#include "view/loaded_log.h"

#include <utility>

namespace vsss::view {

std::shared_ptr<const LoadedLog> LoadedLog::open(const std::string& path, std::int64_t budget_ns) {
  return std::make_shared<const LoadedLog>(replay::MatchLogReader::open(path), budget_ns);
}

LoadedLog::LoadedLog(replay::MatchLogReader reader, std::int64_t budget_ns)
    : reader_(std::move(reader)),
      inspector_(reader_),
      budget_ns_(budget_ns),
      timeline_(build_timeline(reader_, budget_ns)),
      summary_(replay::summarize_log(reader_, budget_ns)) {}

std::shared_ptr<const LogSnapshot> LogSnapshot::of(std::shared_ptr<const LoadedLog> log) {
  auto s = std::make_shared<LogSnapshot>();
  s->first_frame = log->reader().first_frame();
  s->last_frame = log->reader().last_frame();
  s->frame_count = log->reader().frame_count();
  // The log's own timeline, kept alive by the log.
  s->timeline = std::shared_ptr<const MatchTimeline>(log, &log->timeline());
  s->base = std::move(log);
  return s;
}

}  // namespace vsss::view

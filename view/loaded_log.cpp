#include "view/loaded_log.h"

#include <future>
#include <utility>

namespace vsss::view {

std::shared_ptr<const LoadedLog> LoadedLog::open(const std::string& path, std::int64_t budget_ns) {
  return std::make_shared<const LoadedLog>(replay::MatchLogReader::open(path), budget_ns);
}

LoadedLog::LoadedLog(replay::MatchLogReader reader, std::int64_t budget_ns)
    : reader_(std::move(reader)), inspector_(reader_), budget_ns_(budget_ns) {
  // The timeline and the summary each scan every trace of the match (0.3 s for a full one):
  // on threads of their own, side by side, on a reader that is immutable and so may be read
  // from several, while frames are already served.
  derived_ = std::async(std::launch::async, [this] {
               auto summary = std::async(std::launch::async, [this] {
                 return replay::summarize_log(reader_, budget_ns_);
               });
               timeline_ = build_timeline(reader_, budget_ns_);
               summary_ = summary.get();
             }).share();
}

LoadedLog::LoadedLog(replay::MatchLogReader reader, const LoadedLog& base)
    : reader_(std::move(reader)),
      inspector_(reader_, base.inspector_),
      budget_ns_(base.budget_ns_),
      // Built here, on the poll's thread, which merges it into the snapshot's at once.
      timeline_(build_timeline(reader_, budget_ns_)) {
  std::promise<void> built;
  built.set_value();
  derived_ = built.get_future().share();
}

LoadedLog::~LoadedLog() {
  derived_.wait();
}

const MatchTimeline& LoadedLog::timeline() const {
  derived_.wait();
  return timeline_;
}

const replay::LogSummary& LoadedLog::summary() const {
  derived_.wait();
  return summary_;
}

std::shared_ptr<const LogSnapshot> LogSnapshot::of(std::shared_ptr<const LoadedLog> log) {
  auto s = std::make_shared<LogSnapshot>();
  s->first_frame = log->reader().first_frame();
  s->last_frame = log->reader().last_frame();
  s->frame_count = log->reader().frame_count();
  s->base = std::move(log);
  return s;
}

const std::string& LogSnapshot::timeline_body() const {
  std::call_once(timeline_once_, [this] { timeline_body_ = timeline_json(timeline()); });
  return timeline_body_;
}

const std::string& LogSnapshot::timing_body() const {
  std::call_once(timing_once_, [this] { timing_body_ = timing_json(timeline()); });
  return timing_body_;
}

}  // namespace vsss::view

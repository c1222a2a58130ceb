// One opened match log and what the viewer derives from it once: the inspector (frames on
// demand), the timeline and the summary. Immutable once built, so every request thread reads it
// without locks; a followed log is replaced by a newer LoadedLog, never changed in place.
#pragma once
#include <cstdint>
#include <memory>

#include "core/clock/match_timing.h"
#include "replay/replay.h"
#include "view/match_timeline.h"

namespace vsss::view {

class LoadedLog {
 public:
  // Throws std::runtime_error when the log cannot be opened (replay::MatchLogReader::open).
  static std::shared_ptr<const LoadedLog> open(const std::string& path,
                                               std::int64_t budget_ns = kTickBudgetNs);

  explicit LoadedLog(replay::MatchLogReader reader, std::int64_t budget_ns = kTickBudgetNs);
  LoadedLog(const LoadedLog&) = delete;
  LoadedLog& operator=(const LoadedLog&) = delete;

  const replay::MatchLogReader& reader() const { return reader_; }
  const replay::FrameInspector& inspector() const { return inspector_; }
  const MatchTimeline& timeline() const { return timeline_; }
  const replay::LogSummary& summary() const { return summary_; }
  std::int64_t budget_ns() const { return budget_ns_; }

 private:
  replay::MatchLogReader reader_;
  replay::FrameInspector inspector_;  // refers to reader_
  std::int64_t budget_ns_;
  MatchTimeline timeline_;
  replay::LogSummary summary_;
};

// Where the viewer's API takes the log from: one fixed log, or a followed one that grows.
class LogSource {
 public:
  virtual ~LogSource() = default;
  // The newest loaded state; never null.
  virtual std::shared_ptr<const LoadedLog> current() const = 0;
  // Whether the log may still grow (--follow).
  virtual bool follows() const { return false; }
};

class FixedLog final : public LogSource {
 public:
  explicit FixedLog(std::shared_ptr<const LoadedLog> log) : log_(std::move(log)) {}
  std::shared_ptr<const LoadedLog> current() const override { return log_; }

 private:
  std::shared_ptr<const LoadedLog> log_;
};

}  // namespace vsss::view

// One opened match log and what the viewer derives from it once: the inspector (frames on
// demand), the timeline and the summary. Immutable once built, so every request thread reads it
// without locks; a followed log is replaced by a newer LoadedLog, never changed in place.
#pragma once
#include <cstdint>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/clock/match_timing.h"
#include "replay/replay.h"
#include "view/match_timeline.h"

namespace vsss::view {

class LoadedLog {
 public:
  // Throws std::runtime_error when the log cannot be opened (replay::MatchLogReader::open).
  static std::shared_ptr<const LoadedLog> open(const std::string& path,
                                               std::int64_t budget_ns = kTickBudgetNs);

  // Returns once the log is read; the timeline and the summary are built meanwhile on other
  // threads, and their accessors wait for them.
  explicit LoadedLog(replay::MatchLogReader reader, std::int64_t budget_ns = kTickBudgetNs);
  // The frames of a followed log after `base` (a window of the same log): the team
  // configurations are base's, and there is no summary of its own (summary() is empty): only
  // the log loaded whole has one.
  LoadedLog(replay::MatchLogReader reader, const LoadedLog& base);
  ~LoadedLog();
  LoadedLog(const LoadedLog&) = delete;
  LoadedLog& operator=(const LoadedLog&) = delete;

  const replay::MatchLogReader& reader() const { return reader_; }
  const replay::FrameInspector& inspector() const { return inspector_; }
  const MatchTimeline& timeline() const;
  const replay::LogSummary& summary() const;
  std::int64_t budget_ns() const { return budget_ns_; }

 private:
  replay::MatchLogReader reader_;
  replay::FrameInspector inspector_;  // refers to reader_
  std::int64_t budget_ns_;
  MatchTimeline timeline_;      // set by derived_'s task (a tail's: when constructed)
  replay::LogSummary summary_;  // likewise
  std::shared_future<void> derived_;
};

// What the API answers from at one moment: the loaded log and, when following a log still being
// written, the frames recorded after it: settled segments (each read once, when it had grown to
// a second or so, and kept) and the tail after them (read again at each poll, so kept short),
// with the timeline of all. Immutable: a newer moment is a new snapshot.
struct LogSnapshot {
  std::shared_ptr<const LoadedLog> base;
  // Oldest first, each over the frames after the one before (after base's for the first).
  std::vector<std::shared_ptr<const LoadedLog>> segments;
  std::shared_ptr<const LoadedLog> tail;  // null, or the frames after the last segment's
  // Of base and segments; null when there are none.
  std::shared_ptr<const MatchTimeline> settled_timeline;
  // Of base, segments and tail; null for the base's own (built while frames are already served).
  std::shared_ptr<const MatchTimeline> merged_timeline;
  std::int64_t first_frame = 0, last_frame = -1, frame_count = 0;
  bool follows = false;

  // The last of base and segments: what a new tail follows.
  const LoadedLog& settled() const { return segments.empty() ? *base : *segments.back(); }
  // The loaded log that holds `frame`.
  const LoadedLog& holding(std::int64_t frame) const {
    if (tail && frame > settled().reader().last_frame()) return *tail;
    for (std::size_t i = segments.size(); i-- > 0;) {
      const LoadedLog& before = i == 0 ? *base : *segments[i - 1];
      if (frame > before.reader().last_frame()) return *segments[i];
    }
    return *base;
  }
  const MatchTimeline& timeline() const {
    return merged_timeline ? *merged_timeline : base->timeline();
  }
  // The timeline of base and segments.
  const MatchTimeline& settled_timeline_or_base() const {
    return settled_timeline ? *settled_timeline : base->timeline();
  }
  // One log, whole.
  static std::shared_ptr<const LogSnapshot> of(std::shared_ptr<const LoadedLog> log);

  // /api/timeline's and /api/timing's bodies, made on first use (the tick times of a full match
  // are 70,000 numbers) and then kept with the snapshot.
  const std::string& timeline_body() const;
  const std::string& timing_body() const;

 private:
  mutable std::once_flag timeline_once_, timing_once_;
  mutable std::string timeline_body_, timing_body_;
};

// Where the viewer's API takes the log from: one fixed log, or a followed one that grows.
class LogSource {
 public:
  virtual ~LogSource() = default;
  // The newest snapshot; never null.
  virtual std::shared_ptr<const LogSnapshot> snapshot() const = 0;
  // Returns once the log holds a frame after `frame`, or after `timeout_ms`, with the newest
  // snapshot. A log that does not grow returns at once.
  virtual std::shared_ptr<const LogSnapshot> wait_for_frame_after(std::int64_t frame,
                                                                  int timeout_ms) const {
    (void)frame;
    (void)timeout_ms;
    return snapshot();
  }
};

class FixedLog final : public LogSource {
 public:
  explicit FixedLog(std::shared_ptr<const LoadedLog> log)
      : snapshot_(LogSnapshot::of(std::move(log))) {}
  std::shared_ptr<const LogSnapshot> snapshot() const override { return snapshot_; }

 private:
  std::shared_ptr<const LogSnapshot> snapshot_;
};

}  // namespace vsss::view

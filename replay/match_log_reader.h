// Reads a .vsslog file (replay/match_log.h): metadata, frames, traces, referee commands, events
// and latency, by frame or in bulk. A damaged file (cut short, a page overwritten) never makes
// a call throw or crash once open() has succeeded: what can be read is read, unreadable rows
// are skipped and damage() says what was lost.
// open() reads the whole file (or the window of frames asked for), read-only, and keeps the rows
// that decode in memory in their encoded form (about the file's size, 40 MB for a full match;
// for format 2, the decompressed blobs of its chunks, about 18 MB);
// every later call answers from there, consistently with what open() found, and the file is closed
// again. Opened during a live recording, a reader sees what had been committed by then. A reader is
// immutable after open(): its const methods may be called from several threads.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/referee/referee_command.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/match_log.h"

namespace vsss::replay {

// The frames a reader loads, inclusive: every frame by default. A reader opened on a window
// behaves as if the log held only the frames and traces in it (first_frame(), last_frame() and
// the bulk iterations stay inside it); metadata, referee commands, events and latency are
// always read whole. inspect opens a few seconds of a match this way instead of all of it.
struct ReadWindow {
  std::int64_t first_frame = std::numeric_limits<std::int64_t>::min();
  std::int64_t last_frame = std::numeric_limits<std::int64_t>::max();
};

class MatchLogReader {
 public:
  // Throws std::runtime_error naming the path when the file cannot be read, is not a match log
  // or too damaged to be a database, or has a newer major format version ("log format 3.x is
  // newer than this program reads (1.x)").
  static MatchLogReader open(const std::string& path, const ReadWindow& window = {});

  MatchLogReader(MatchLogReader&&) noexcept;
  MatchLogReader& operator=(MatchLogReader&&) noexcept;
  ~MatchLogReader();

  const std::string& path() const;
  const MatchMetadata& metadata() const;

  // The frames from first_frame() to last_frame(), the last COMPLETE frame: its frame row and
  // the trace of every team that has traces in the log can be read. frame_count() counts the
  // readable frames in that range; all three are 0, -1, 0 for a log without a complete frame.
  std::int64_t frame_count() const;
  std::int64_t first_frame() const;
  std::int64_t last_frame() const;

  // The smallest and largest frame number of any frame or trace read, complete or not (-1 and
  // -2 when none): the whole range frame() and trace() answer for.
  std::int64_t first_recorded_frame() const;
  std::int64_t last_recorded_frame() const;

  // Any frame or trace the file holds, complete frame or not; nullopt when absent or damaged.
  // RRT trees (tree_vertex_m, tree_edge) come back empty: replay regenerates them.
  std::optional<Frame> frame(std::int64_t number) const;
  std::optional<TickTrace> trace(TeamColor team, std::int64_t frame) const;

  // In frame order.
  std::vector<std::pair<std::int64_t, RefereeCommand>> referee_commands() const;
  // The last command applied at or before `frame`; a default (HALT) command before the first.
  RefereeCommand referee_at(std::int64_t frame) const;
  std::vector<MatchEvent> events() const;
  std::vector<LatencySample> latency(TeamColor team) const;  // live recordings only

  // Bulk iteration for verify and analysis, one query each: every readable frame (trace) from
  // first_frame() to last_frame(), in frame order.
  void for_each_frame(const std::function<void(const Frame&)>& f) const;
  void for_each_trace(TeamColor team, const std::function<void(const TickTrace&)>& f) const;

  // Whether the log says that `team`'s ticks were recorded: meta traced.<colour> (written with
  // the team's first tick), or tick rows of it were read.
  bool traced(TeamColor team) const;
  // The traces of `team` read (inside the window), on complete frames or not.
  std::int64_t trace_count(TeamColor team) const;

  // What was found damaged or unreadable, by open() and by later calls; empty when clean.
  std::vector<std::string> damage() const;
  // A value set with MatchLogWriter::set_final, or "" when absent.
  std::string final_value(const std::string& key) const;
  // Every value set with MatchLogWriter::set_final, by key.
  const std::map<std::string, std::string>& final_values() const;
  // The summary the writer stored at close (format 2: meta "summary", JSON, read by
  // summarize_log_file); empty for a log cut short or of format 1.
  const std::string& recorded_summary() const;

 private:
  struct Impl;
  explicit MatchLogReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::replay

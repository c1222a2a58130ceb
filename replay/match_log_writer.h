// Records a match into a .vsslog file (replay/match_log.h) without ever making the tick wait
// for the disk: add_* move the item into a queue and return; a background thread encodes and
// writes batches in SQLite transactions, committing at least every 0.5 s of match time (or 30
// frames, or 0.25 s of wall time when frames stop coming), so a recording killed with SIGKILL
// still holds everything up to about its last half second.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/referee/referee_command.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/match_log.h"

namespace vsss::replay {

class MatchLogWriter {
 public:
  // Creates (overwrites) the file and writes the metadata before returning; throws
  // std::runtime_error naming the path when the file cannot be created.
  MatchLogWriter(const std::string& path, const MatchMetadata& meta);
  ~MatchLogWriter();  // close(), swallowing its error
  MatchLogWriter(const MatchLogWriter&) = delete;
  MatchLogWriter& operator=(const MatchLogWriter&) = delete;

  // Call in match order: a frame, then the traces (and latency) of that frame. An item for a
  // (team, frame) already recorded replaces it. Adding after close() throws std::logic_error.
  void add_frame(const Frame& f);
  void add_referee(std::int64_t frame, const RefereeCommand& c);  // in force from `frame` on
  // The RRT trees (tree_vertex_m, tree_edge) are not stored: replay regenerates them.
  void add_trace(TeamColor team, TickTrace trace);
  void add_event(const MatchEvent& e);
  void add_latency(TeamColor team, std::int64_t frame, std::int64_t arrival_to_command_ns,
                   int frames_skipped);
  // A meta value written at the end, e.g. the score ("final.<key>" in the meta table).
  void set_final(const std::string& key, const std::string& value);

  // Writes everything queued, checkpoints the WAL into the file, joins the thread; idempotent.
  // Throws std::runtime_error (once) when the background thread failed to write.
  void close();

  // Items handed over and not yet written (for monitoring a live recording).
  std::size_t pending() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::replay

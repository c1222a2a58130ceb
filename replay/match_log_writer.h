// Records a match into a .vsslog file (replay/match_log.h) without ever making the tick wait
// for the disk: add_* move the item into a queue and return; a background thread encodes, inserts
// the rows and gathers the blobs into chunks of 60 frames or 1 s of match (replay/log_chunk.h),
// committing each chunk with its rows (or after 0.25 s of wall time when frames stop coming), so
// a recording killed with SIGKILL still holds everything up to the chunk being filled, at most
// its last second. At close it stores the summary `replay info` reads (meta "summary").
// Nothing at the path is ever destroyed (platform/output_path.h): an existing log is replaced
// only with LogWriterOptions::replace, and only when it is a regular file. A log is written as
// PATH.partial and renamed onto PATH when closed, so that PATH never holds a log cut short and an
// old log is replaced only by a complete one; a live recording, which must be readable while it
// grows, is written under PATH from the start instead (readable_while_recording).
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/referee/referee_command.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/match_log.h"

namespace vsss::replay {

struct LogWriterOptions {
  // What named the path, for messages ("--out"); the path alone when empty.
  std::string option;
  // A regular file at the path (or at PATH.partial, left by an interrupted recording) and its
  // SQLite companions (-wal, -shm, -journal) are replaced (--force); anything else is refused.
  bool replace = false;
  // Written under PATH from the start, so that a reader can open it during the match (live
  // play); a recording killed midway then leaves its log, cut short, at PATH.
  bool readable_while_recording = false;
};

class MatchLogWriter {
 public:
  // Claims the file (PATH.partial, or PATH when readable while recording) and writes the
  // metadata before returning; throws std::runtime_error naming the option and the path when
  // something is at the path that may not be replaced, or the file cannot be created.
  MatchLogWriter(const std::string& path, const MatchMetadata& meta,
                 const LogWriterOptions& options = {});
  // close(), swallowing its error; while an exception unwinds the stack, closes without
  // renaming: the log stays PATH.partial, and a failed run never replaces an old log.
  ~MatchLogWriter();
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

  // Writes everything queued, checkpoints the WAL into the file, joins the thread, renames
  // PATH.partial onto PATH; idempotent. Throws std::runtime_error (once) when the background
  // thread failed to write or the rename failed; the log then stays PATH.partial (the message
  // names it).
  void close();

  // Where the log is: PATH.partial until close() renamed it, or PATH from the start when
  // readable while recording.
  const std::string& file_path() const;

  // Items handed over and not yet written (for monitoring a live recording).
  std::size_t pending() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::replay

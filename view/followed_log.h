// `vsss view --follow`: a log still being written (live play, or a simulation's LOG.partial).
// The log is loaded whole once; then it is polled, and what was committed since is loaded as a
// small second log over the frames after the first one's (a window: replay::ReadWindow), so that
// a new frame costs a read of the new rows only; a tail a second long is kept as it is (a settled
// segment) and a new one begins after it. When the frames after the loaded log grow many, the
// whole log is loaded again on a thread of its own and takes the first one's place.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "view/loaded_log.h"

namespace vsss::view {

struct FollowOptions {
  int poll_ms = 10;  // how often the file is looked at (its size and time, and its -wal's)
  // The tail's length, in frames, at which it is kept as a settled segment and a new tail begins
  // after it (a second of play): a poll reads at most about this many frames again.
  std::int64_t segment_frames = 60;
  // The frames after the loaded log, in frames, at which the whole log is loaded again (10 s of
  // play), so that segments stay few.
  std::int64_t reload_after_frames = 600;
};

class FollowedLog final : public LogSource {
 public:
  // Loads `path` (throws as LoadedLog::open does) and starts polling it.
  FollowedLog(std::string path, std::int64_t budget_ns, FollowOptions options = {});
  ~FollowedLog() override;
  FollowedLog(const FollowedLog&) = delete;
  FollowedLog& operator=(const FollowedLog&) = delete;

  std::shared_ptr<const LogSnapshot> snapshot() const override;
  std::shared_ptr<const LogSnapshot> wait_for_frame_after(std::int64_t frame,
                                                          int timeout_ms) const override;
  // Stops polling and wakes every waiting request (before the server stops: they hold its
  // threads); returns once the log is no longer open.
  void stop();

 private:
  void poll();
  // Loads what was committed after the settled frames and publishes the new snapshot.
  void load_tail();
  // The frames after `after`'s last, with `base`'s team configurations; null when none.
  std::shared_ptr<const LoadedLog> tail_after(const LoadedLog& after, const LoadedLog& base) const;
  // Makes `s` (its extent and merged timeline filled in here) the snapshot served, unless it is
  // older than the one served, or (unless `new_base`) its base is no longer the one served.
  // Returns whether it did.
  bool publish(std::shared_ptr<LogSnapshot> s, bool new_base);

  const std::string path_;
  const std::int64_t budget_ns_;
  const FollowOptions options_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::shared_ptr<const LogSnapshot> snapshot_;
  bool stopped_ = false;
  std::mutex stop_mutex_;
  std::atomic<bool> reloading_{false};
  std::thread reload_;  // the whole log loaded again
  std::thread poller_;
};

}  // namespace vsss::view

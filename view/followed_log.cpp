#include "view/followed_log.h"

#include <sys/stat.h>

#include <chrono>
#include <limits>
#include <utility>
#include <vector>

namespace vsss::view {

namespace {

// What changes when a writer commits: the log's size and time, or its -wal's.
struct FileSignature {
  long long size = -1, mtime_ns = -1, wal_size = -1, wal_mtime_ns = -1;
  bool operator==(const FileSignature&) const = default;
};

FileSignature signature_of(const std::string& path) {
  FileSignature s;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    s.size = st.st_size;
    s.mtime_ns = st.st_mtim.tv_sec * 1'000'000'000LL + st.st_mtim.tv_nsec;
  }
  if (::stat((path + "-wal").c_str(), &st) == 0) {
    s.wal_size = st.st_size;
    s.wal_mtime_ns = st.st_mtim.tv_sec * 1'000'000'000LL + st.st_mtim.tv_nsec;
  }
  return s;
}

// A file system may keep times coarser than the polls: the log is read again at least this
// often even when nothing seems to have changed.
constexpr auto kForcedReload = std::chrono::milliseconds(500);

}  // namespace

FollowedLog::FollowedLog(std::string path, std::int64_t budget_ns, FollowOptions options)
    : path_(std::move(path)), budget_ns_(budget_ns), options_(options) {
  auto s = std::make_shared<LogSnapshot>();
  s->base = LoadedLog::open(path_, budget_ns_);
  publish(std::move(s), true);
  poller_ = std::thread([this] { poll(); });
}

FollowedLog::~FollowedLog() {
  stop();
}

void FollowedLog::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  changed_.notify_all();
  // Once this returns the log is not open: a writer may close it (stop_mutex_: from any thread).
  const std::lock_guard<std::mutex> lock(stop_mutex_);
  if (poller_.joinable()) poller_.join();
  if (reload_.joinable()) reload_.join();
}

std::shared_ptr<const LogSnapshot> FollowedLog::snapshot() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

std::shared_ptr<const LogSnapshot> FollowedLog::wait_for_frame_after(std::int64_t frame,
                                                                     int timeout_ms) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                    [&] { return stopped_ || snapshot_->last_frame > frame; });
  return snapshot_;
}

bool FollowedLog::publish(std::shared_ptr<LogSnapshot> s, bool new_base) {
  s->follows = true;
  const auto frames = [](const LoadedLog& l) { return l.reader().frame_count(); };
  std::vector<const LoadedLog*> parts{s->base.get()};
  for (const auto& seg : s->segments) parts.push_back(seg.get());
  if (s->tail) parts.push_back(s->tail.get());
  s->frame_count = 0;
  s->first_frame = 0;
  bool first = true;
  for (const LoadedLog* p : parts) {
    if (frames(*p) == 0) continue;
    if (first) s->first_frame = p->reader().first_frame();
    first = false;
    s->frame_count += frames(*p);
  }
  s->last_frame = parts.back()->reader().last_frame();
  if (s->tail)
    s->merged_timeline = std::make_shared<const MatchTimeline>(
        append_timeline(s->settled_timeline_or_base(), s->tail->timeline()));
  else
    s->merged_timeline = s->settled_timeline;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    // A snapshot over a base that a reload has replaced meanwhile, or older than the one
    // published: the page never sees the log go back.
    if (snapshot_ && !new_base && s->base != snapshot_->base) return false;
    if (snapshot_ && s->last_frame < snapshot_->last_frame) return false;
    snapshot_ = std::move(s);
  }
  changed_.notify_all();
  return true;
}

std::shared_ptr<const LoadedLog> FollowedLog::tail_after(const LoadedLog& after,
                                                         const LoadedLog& base) const {
  const std::int64_t from = after.reader().frame_count() > 0
                                ? after.reader().last_frame() + 1
                                : std::numeric_limits<std::int64_t>::min();
  auto reader = replay::MatchLogReader::open(path_, replay::ReadWindow{from});
  if (reader.frame_count() == 0) return nullptr;
  return std::make_shared<const LoadedLog>(std::move(reader), base);
}

void FollowedLog::load_tail() {
  const auto now = snapshot();
  auto s = std::make_shared<LogSnapshot>();
  s->base = now->base;
  s->segments = now->segments;
  s->settled_timeline = now->settled_timeline;
  s->tail = tail_after(now->settled(), *now->base);
  // A tail grown to a segment's length is kept as it is: the next tail begins after it.
  if (s->tail && s->tail->reader().frame_count() >= options_.segment_frames) {
    s->settled_timeline = std::make_shared<const MatchTimeline>(
        append_timeline(now->settled_timeline_or_base(), s->tail->timeline()));
    s->segments.push_back(std::move(s->tail));
    s->tail = nullptr;
  }
  std::int64_t after_base = s->tail ? s->tail->reader().frame_count() : 0;
  for (const auto& seg : s->segments) after_base += seg->reader().frame_count();
  publish(std::move(s), false);
  if (after_base < options_.reload_after_frames || reloading_) return;
  if (reload_.joinable()) reload_.join();
  reloading_ = true;
  // The whole log again, on a thread of its own: the polls go on meanwhile with the old base.
  reload_ = std::thread([this] {
    try {
      const auto whole = LoadedLog::open(path_, budget_ns_);
      // With what was committed while it loaded; again if the polls got further meanwhile.
      for (int attempt = 0; attempt < 5; ++attempt) {
        auto s = std::make_shared<LogSnapshot>();
        s->base = whole;
        s->tail = tail_after(*whole, *whole);
        if (publish(std::move(s), true)) break;
      }
    } catch (const std::exception&) {
      // The file went (a simulation renames LOG.partial when done): keep what was loaded.
    }
    reloading_ = false;
  });
}

void FollowedLog::poll() {
  FileSignature last = signature_of(path_);
  auto last_load = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!changed_.wait_for(lock, std::chrono::milliseconds(options_.poll_ms),
                            [&] { return stopped_; })) {
    lock.unlock();
    const FileSignature now = signature_of(path_);
    if (now.size >= 0 &&
        (!(now == last) || std::chrono::steady_clock::now() - last_load > kForcedReload)) {
      last = now;
      last_load = std::chrono::steady_clock::now();
      try {
        load_tail();
      } catch (const std::exception&) {
        // A commit half seen, or the file gone: what was loaded stays, the next poll retries.
      }
    }
    lock.lock();
  }
}

}  // namespace vsss::view

#include "replay/match_log_writer.h"

#include <sqlite3.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <ctime>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/version.h"
#include "platform/output_path.h"
#include "platform/staged_output_file.h"
#include "replay/log_chunk.h"
#include "replay/log_codec.h"
#include "replay/log_schema.h"
#include "replay/log_sqlite.h"
#include "replay/summary_recorder.h"

namespace vsss::replay {

namespace {

using WallClock = std::chrono::steady_clock;

struct RefereeItem {
  std::int64_t frame;
  RefereeCommand command;
};
struct TraceItem {
  TeamColor team;
  TickTrace trace;
};
struct LatencyItem {
  LatencySample sample;
};
struct FinalItem {
  std::string key, value;
};
using Item = std::variant<Frame, RefereeItem, TraceItem, MatchEvent, LatencyItem, FinalItem>;

// Both queue vectors keep this capacity, so handing an item over does not allocate.
constexpr std::size_t kQueueReserve = 8192;
// The tick wakes the writer only when this many items wait; otherwise the writer polls.
constexpr std::size_t kWakeItems = 256;
constexpr auto kPollPeriod = std::chrono::milliseconds(10);
// Chunk policy: a second of match compresses well. A chunk is committed with its rows.
constexpr int kChunkFrames = 60;
constexpr double kChunkMatchSeconds = 1.0;
// A recording at about the pace of play (live: a chunk takes 1 s to fill) also commits the
// chunk being filled as it grows, whole frames at a time, its row replaced each time, this often:
// a viewer following the log sees a frame within this and a poll of being handed over, and a
// SIGKILL loses only what came since. A faster one (a simulation, even a slow one under the
// sanitizers) fills its chunks too soon for that to matter, and its rows are written once.
constexpr auto kOpenChunkCommit = std::chrono::milliseconds(10);
constexpr double kOpenChunkMaxSpeed = 4.0;  // match time over wall time
// A frame whose traces do not all come (a team stopped tracing) holds the open chunk's commits
// back at most this long.
constexpr auto kCommitWallTime = std::chrono::milliseconds(250);
// Also ended early past this many bytes of blobs, far beyond a real second (30 KB), so that a
// chunk stays well inside what a reader accepts.
constexpr std::int64_t kChunkMaxRawBytes = std::int64_t{8} << 20;
// zstd's default level: the slower ones take only a few per cent more off these bit streams
// (docs/log-format.md, "Size").
constexpr int kZstdLevel = 3;
constexpr std::int64_t kNoFrame = std::numeric_limits<std::int64_t>::min();

// SQLite's files beside a database: a log replaced takes them along, and a new log never opens
// beside an old one's journal (SQLite would apply it to the new file).
const std::vector<std::string> kSqliteCompanions = {"-wal", "-shm", "-journal"};

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// JSON has no infinity or NaN: those are written as strings.
nlohmann::json json_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

std::string costs_json(const std::vector<RoleCosts>& costs) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& c : costs) {
    nlohmann::ordered_json o;
    o["robot"] = c.robot_id;
    o["to_ball_s"] = json_number(c.to_ball_s);
    o["to_own_goal_m"] = json_number(c.to_own_goal_m);
    j.push_back(std::move(o));
  }
  return j.dump();
}

std::int64_t team_code(TeamColor c) {
  return static_cast<std::int64_t>(c);
}

// A frame number too large for its row's key is absurd like an oversized item (length_error:
// left out and counted, the recording goes on).
std::int64_t row_key(std::int64_t frame, TeamColor team) {
  const auto id = detail::team_frame_id(frame, team);
  if (!id) throw std::length_error("frame " + std::to_string(frame) + " is too large for a key");
  return *id;
}

}  // namespace

struct MatchLogWriter::Impl {
  std::string path;  // the log's final name
  std::string file;  // where it is written: PATH.partial until published, or PATH
  std::optional<StagedOutputFile> staged;
  // Exceptions in flight at construction: more at destruction means the stack is unwinding.
  int uncaught = std::uncaught_exceptions();
  std::uint64_t match_seed = 0;
  detail::Database db;
  detail::Statement insert_frame, insert_tick, insert_chunk, insert_switch, delete_switches,
      insert_referee, insert_event, insert_latency, put_meta, insert_string;

  // Used by the writer thread only.
  detail::BitWriter blob;
  detail::FrameColumns frame_cols;
  detail::TickColumns tick_cols;
  std::unordered_map<std::string, std::uint64_t> strings;
  // The traces of the frame being written, inserted in key order (blue's id before yellow's)
  // whatever order they came in: rows appended at the end of a table fill its pages, rows put
  // before the last one split them (12 % more file for traces handed yellow first).
  std::vector<TraceItem> pending_ticks;
  std::int64_t last_tick_frame[3] = {kNoFrame, kNoFrame, kNoFrame};
  bool in_txn = false;
  WallClock::time_point txn_begin;
  detail::ChunkBuilder chunk;
  std::int64_t chunk_number = 0;
  int frames_in_chunk = 0;
  std::optional<double> chunk_first_time_s;
  WallClock::time_point chunk_started, last_commit;
  std::int64_t newest_frame = kNoFrame;
  double newest_time_s = 0.0;
  detail::SummaryRecorder summary;
  std::string error;         // the first write failure; later items are dropped
  std::int64_t dropped = 0;  // items that could not be encoded (beyond the format's limits)

  // Shared with the callers.
  mutable std::mutex mutex;
  std::condition_variable wake;
  std::vector<Item> queue;
  std::atomic<std::size_t> batch_left{0};
  bool stop = false;
  bool closed = false;
  bool close_reported = false;  // close() threw or published once; later calls do nothing
  std::thread thread;

  Impl(const std::string& p, const MatchMetadata& meta, const LogWriterOptions& options);
  void open_database(const MatchMetadata& meta);
  void write_metadata(const MatchMetadata& meta);
  void prepare();
  // Finalizes every prepared statement: they hold the schema, and must go before the database
  // closes or its journal mode changes.
  void release_statements();
  void checkpoint_whole_wal();
  void run();
  void write(Item& item);
  void write_frame(const Frame& f);
  void write_trace(TeamColor team, const TickTrace& t);
  void flush_ticks();
  // Writes the chunk being built (its rows are in the open transaction) and commits.
  void finish_chunk();
  // Whether the traces of the newest frame are all in from every team traced so far.
  bool newest_frame_whole() const;
  // Commits the chunk being built as it is so far (the same chunk's row, replaced), when its
  // frames are whole and it has been open and uncommitted for kOpenChunkCommit.
  void commit_open_chunk();
  void write_chunk_row(const detail::StoredChunk& c);
  void write_referee(const RefereeItem& r);
  void write_event(const MatchEvent& e);
  void write_latency(const LatencySample& s);
  void write_final(const FinalItem& f);
  void begin();
  void commit();
  void finish();
  void stop_thread();
  void publish();
  std::uint64_t intern(const std::string& s);

  template <class T, class... A>
  void push(A&&... args) {
    bool notify;
    {
      std::lock_guard lock(mutex);
      if (closed) throw std::logic_error(path + ": match log already closed");
      queue.emplace_back(std::in_place_type<T>, std::forward<A>(args)...);
      notify = queue.size() == kWakeItems;
    }
    if (notify) wake.notify_one();
  }
};

MatchLogWriter::Impl::Impl(const std::string& p, const MatchMetadata& meta,
                           const LogWriterOptions& options)
    : path(p), match_seed(meta.match_seed) {
  const OutputTarget target{options.option.empty() ? "match log" : options.option, p,
                            options.replace, kSqliteCompanions};
  if (options.readable_while_recording) {
    claim_output_file(target);
    file = p;
  } else {
    staged.emplace(target, StagedOutputFile::Unfinished::Keep);
    file = staged->path();
  }
  try {
    open_database(meta);
    prepare();
  } catch (...) {
    // Nothing of a match is in the file yet: the one this constructor created goes.
    release_statements();
    db.close();
    if (staged)
      staged->discard();
    else
      discard_output_file(file, kSqliteCompanions);
    throw;
  }
  queue.reserve(kQueueReserve);
  thread = std::thread([this] { run(); });
}

void MatchLogWriter::Impl::checkpoint_whole_wal() {
  // A reader holds the WAL only while it reads; the busy timeout (2 s) waits for it, and a viewer
  // that polls the log every few milliseconds may have begun another read by then: tried again,
  // five times. A WAL that still holds frames is an error: the log file alone would lack them.
  constexpr int kAttempts = 5;
  for (int attempt = 0;; ++attempt) {
    detail::Statement s(db, "PRAGMA wal_checkpoint(TRUNCATE)");
    // One row: busy (1 when a reader or writer kept it from finishing), WAL frames, frames
    // copied into the file.
    if (s.step() && s.int64(0) == 0) return;
    if (attempt + 1 == kAttempts)
      throw std::runtime_error(
          "the WAL could not be folded into the log: another process kept "
          "reading it");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void MatchLogWriter::Impl::open_database(const MatchMetadata& meta) {
  // The file exists, empty, claimed by this writer: SQLite makes a new database of it.
  db = detail::Database(file, SQLITE_OPEN_READWRITE);
  // The page size must be set before WAL mode fixes it.
  db.exec(("PRAGMA page_size=" + std::to_string(detail::kPageSize)).c_str());
  // A file system without shared memory keeps a rollback journal: recording still works, only
  // a live reader cannot open the file during play.
  detail::query_text(db, "PRAGMA journal_mode=WAL");
  db.exec("PRAGMA synchronous=NORMAL");
  sqlite3_busy_timeout(db.get(), 2000);
  db.exec("BEGIN");
  db.exec(detail::kSchemaSql);
  write_metadata(meta);
  db.exec("COMMIT");
}

void MatchLogWriter::Impl::release_statements() {
  for (auto* s : {&insert_frame, &insert_tick, &insert_chunk, &insert_switch, &delete_switches,
                  &insert_referee, &insert_event, &insert_latency, &put_meta, &insert_string})
    *s = detail::Statement();
}

void MatchLogWriter::Impl::write_metadata(const MatchMetadata& meta) {
  detail::Statement put(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  auto kv = [&](const std::string& k, const std::string& v) {
    put.bind(1, k);
    put.bind(2, v);
    put.run();
  };
  kv("format_major", std::to_string(kLogFormatMajor));
  kv("format_minor", std::to_string(kLogFormatMinor));
  kv("software_version",
     meta.software_version.empty() ? std::string(software_version()) : meta.software_version);
  kv("software_commit",
     meta.software_commit.empty() ? std::string(software_commit()) : meta.software_commit);
  kv("created_utc", meta.created_utc.empty() ? utc_now() : meta.created_utc);
  kv("match_seed", std::to_string(meta.match_seed));
  kv("source", meta.source);
  kv("field", field_geometry_to_json(meta.field));
  for (const auto& [k, v] : meta.extra) kv("extra." + k, v);

  detail::Statement team(db,
                         "INSERT OR REPLACE INTO teams (team, name, kind, defends_positive_x, "
                         "swaps_sides_at_half) VALUES (?1, ?2, ?3, ?4, ?5)");
  detail::Statement file(
      db, "INSERT OR REPLACE INTO config_files (team, name, text) VALUES (?1, ?2, ?3)");
  for (const auto& t : meta.teams) {
    team.bind(1, team_code(t.color));
    team.bind(2, t.name);
    team.bind(3, t.kind.name());
    team.bind(4, std::int64_t{t.defends_positive_x ? 1 : 0});
    team.bind(5, std::int64_t{t.swaps_sides_at_half ? 1 : 0});
    team.run();
    for (const auto& [name, text] : t.config_files) {
      file.bind(1, team_code(t.color));
      file.bind(2, name);
      file.bind(3, text);
      file.run();
    }
  }
}

void MatchLogWriter::Impl::prepare() {
  insert_frame = detail::Statement(
      db,
      "INSERT OR REPLACE INTO frames (frame, time_s, ball_seen, ball_x, ball_y, "
      "ball_has_velocity, ball_vx, ball_vy) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  insert_tick = detail::Statement(
      db,
      "INSERT OR REPLACE INTO ticks (id, frame, team, time_s, world_ns, coach_ns, total_ns, "
      "robot0, role0, robot1, role1, robot2, role2) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)");
  insert_chunk = detail::Statement(db,
                                   "INSERT OR REPLACE INTO chunks (chunk, first_frame, last_frame, "
                                   "items, codec, raw_bytes, xxh64, data) "
                                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  insert_switch = detail::Statement(
      db,
      "INSERT INTO role_switches (team, frame, time_s, robot, from_role, to_role, reason, costs) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  delete_switches =
      detail::Statement(db, "DELETE FROM role_switches WHERE frame = ?1 AND team = ?2");
  insert_referee =
      detail::Statement(db,
                        "INSERT INTO referee (frame, foul, team, quadrant, timestamp_s, half) "
                        "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  insert_event = detail::Statement(db,
                                   "INSERT INTO events (frame, time_s, kind, team, robot, detail, "
                                   "reason) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  insert_latency = detail::Statement(
      db,
      "INSERT OR REPLACE INTO latency (id, frame, team, arrival_to_command_ns, frames_skipped) "
      "VALUES (?1, ?2, ?3, ?4, ?5)");
  put_meta = detail::Statement(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?1, ?2)");
  insert_string = detail::Statement(db, "INSERT INTO strings (id, text) VALUES (?1, ?2)");
}

void MatchLogWriter::Impl::run() {
  std::vector<Item> batch;
  batch.reserve(kQueueReserve);
  for (;;) {
    bool stopping;
    {
      std::unique_lock lock(mutex);
      wake.wait_for(lock, kPollPeriod, [&] { return stop || queue.size() >= kWakeItems; });
      batch.swap(queue);
      stopping = stop;
    }
    batch_left = batch.size();
    for (auto& item : batch) {
      write(item);
      --batch_left;
    }
    // Destroying the items here keeps their deallocation off the tick's thread.
    batch.clear();
    // Frames stopped coming (a live stream paused): commit what is there, the traces held
    // back for ordering included.
    if ((in_txn || !pending_ticks.empty()) && error.empty()) {
      try {
        if (WallClock::now() - txn_begin >= kCommitWallTime) {
          flush_ticks();
          finish_chunk();
        } else {
          commit_open_chunk();
        }
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    if (stopping) break;
  }
  finish();
}

void MatchLogWriter::Impl::write(Item& item) {
  if (!error.empty()) return;
  try {
    std::visit(
        [this](auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Frame>) write_frame(v);
          if constexpr (std::is_same_v<T, TraceItem>) {
            if (!pending_ticks.empty() &&
                pending_ticks.front().trace.frame_number != v.trace.frame_number)
              flush_ticks();
            pending_ticks.push_back(std::move(v));
          }
          if constexpr (std::is_same_v<T, RefereeItem>) write_referee(v);
          if constexpr (std::is_same_v<T, MatchEvent>) write_event(v);
          if constexpr (std::is_same_v<T, LatencyItem>) write_latency(v.sample);
          if constexpr (std::is_same_v<T, FinalItem>) write_final(v);
        },
        item);
  } catch (const detail::SqliteError& e) {
    error = e.what();
  } catch (const std::length_error&) {
    // One absurd item must not end the recording: it is left out, and counted in meta.
    ++dropped;
  } catch (const std::exception& e) {
    error = e.what();
  }
}

void MatchLogWriter::Impl::begin() {
  if (in_txn) return;
  db.exec("BEGIN");
  in_txn = true;
  txn_begin = WallClock::now();
}

void MatchLogWriter::Impl::commit() {
  if (!in_txn) return;
  in_txn = false;
  db.exec("COMMIT");
  last_commit = WallClock::now();
}

void MatchLogWriter::Impl::flush_ticks() {
  std::stable_sort(pending_ticks.begin(), pending_ticks.end(),
                   [](const TraceItem& a, const TraceItem& b) { return a.team < b.team; });
  // Cleared first: an insert that throws must not leave the rest to be written twice.
  std::vector<TraceItem> ticks = std::move(pending_ticks);
  pending_ticks.clear();
  for (const auto& t : ticks) {
    try {
      write_trace(t.team, t.trace);
    } catch (const std::length_error&) {
      ++dropped;  // as in write(): one absurd trace is left out, the others still go in
    }
  }
}

void MatchLogWriter::Impl::write_frame(const Frame& f) {
  flush_ticks();  // the previous frame's
  // Ending a chunk before a new frame, never after one, ends it after the traces of its last
  // frame: what survives a kill is whole frames.
  if (frames_in_chunk >= kChunkFrames || chunk.raw_bytes() >= kChunkMaxRawBytes ||
      (chunk_first_time_s && f.time_s - *chunk_first_time_s >= kChunkMatchSeconds))
    finish_chunk();
  begin();
  if (!chunk_first_time_s) {
    chunk_first_time_s = f.time_s;
    chunk_started = WallClock::now();
  }
  ++frames_in_chunk;
  if (f.number >= newest_frame) newest_time_s = f.time_s;
  newest_frame = std::max(newest_frame, f.number);

  detail::encode_frame(f, frame_cols, blob);
  auto& s = insert_frame;
  s.bind(1, f.number);
  s.bind(2, frame_cols.time_s);
  s.bind(3, std::int64_t{frame_cols.ball_seen});
  s.bind(4, frame_cols.ball_x);
  s.bind(5, frame_cols.ball_y);
  s.bind(6, std::int64_t{frame_cols.ball_has_velocity});
  s.bind(7, frame_cols.ball_vx);
  s.bind(8, frame_cols.ball_vy);
  s.run();
  chunk.add(detail::ChunkItemKind::Frame, f.number, blob.bytes());
  summary.frame(f.number);
}

bool MatchLogWriter::Impl::newest_frame_whole() const {
  for (int team = 0; team < 3; ++team) {
    if (last_tick_frame[team] == kNoFrame || last_tick_frame[team] >= newest_frame) continue;
    const bool pending = std::any_of(pending_ticks.begin(), pending_ticks.end(), [&](auto& t) {
      return static_cast<int>(t.team) == team && t.trace.frame_number >= newest_frame;
    });
    if (!pending) return false;
  }
  return true;
}

void MatchLogWriter::Impl::commit_open_chunk() {
  const auto now = WallClock::now();
  if (!in_txn || chunk.empty() || now - chunk_started < kOpenChunkCommit ||
      now - last_commit < kOpenChunkCommit || !newest_frame_whole())
    return;
  const double wall_s = std::chrono::duration<double>(now - chunk_started).count();
  if (chunk_first_time_s && newest_time_s - *chunk_first_time_s > kOpenChunkMaxSpeed * wall_s)
    return;
  flush_ticks();
  write_chunk_row(chunk.compress(chunk_number, kZstdLevel));
  commit();
}

void MatchLogWriter::Impl::write_chunk_row(const detail::StoredChunk& c) {
  auto& s = insert_chunk;
  s.bind(1, chunk_number);
  s.bind(2, c.first_frame);
  s.bind(3, c.last_frame);
  s.bind(4, c.items);
  s.bind(5, std::int64_t{c.codec});
  s.bind(6, c.raw_bytes);
  s.bind(7, static_cast<std::int64_t>(c.xxh64));
  s.bind_blob(8, c.data.data(), c.data.size());
  s.run();
}

void MatchLogWriter::Impl::finish_chunk() {
  if (!chunk.empty()) {
    begin();
    write_chunk_row(chunk.finish(chunk_number, kZstdLevel));
    ++chunk_number;
  }
  frames_in_chunk = 0;
  chunk_first_time_s.reset();
  commit();
}
std::uint64_t MatchLogWriter::Impl::intern(const std::string& text) {
  if (auto it = strings.find(text); it != strings.end()) return it->second;
  const std::uint64_t id = strings.size() + 1;
  insert_string.bind(1, static_cast<std::int64_t>(id));
  insert_string.bind(2, text);
  insert_string.run();
  strings.emplace(text, id);
  return id;
}

void MatchLogWriter::Impl::write_trace(TeamColor team, const TickTrace& t) {
  begin();
  detail::encode_trace(
      t, match_seed, [this](const std::string& s) { return intern(s); }, tick_cols, blob);
  auto& s = insert_tick;
  s.bind(1, row_key(t.frame_number, team));
  s.bind(2, t.frame_number);
  s.bind(3, team_code(team));
  s.bind(4, tick_cols.time_s);
  s.bind(5, tick_cols.world_ns);
  s.bind(6, tick_cols.coach_ns);
  s.bind(7, tick_cols.total_ns);
  for (int i = 0; i < detail::kRobotColumnSlots; ++i) {
    const auto& slot = tick_cols.slots[i];
    if (!slot.present) continue;  // left NULL by reset()
    s.bind(8 + 2 * i, slot.robot_id);
    s.bind(9 + 2 * i, slot.role);
  }
  s.run();
  chunk.add(
      team == TeamColor::Blue ? detail::ChunkItemKind::BlueTick : detail::ChunkItemKind::YellowTick,
      t.frame_number, blob.bytes());
  summary.trace(team, t);

  // A replaced tick takes its switches with it.
  auto& last = last_tick_frame[static_cast<int>(team)];
  if (t.frame_number <= last) {
    delete_switches.bind(1, t.frame_number);
    delete_switches.bind(2, team_code(team));
    delete_switches.run();
  }
  if (last == kNoFrame) {
    // Says that this team is traced, so that a reader of a damaged log knows that its frames
    // are incomplete without this team's ticks.
    put_meta.bind(1, std::string("traced.") + to_string(team));
    put_meta.bind(2, std::string_view("1"));
    put_meta.run();
  }
  last = std::max(last, t.frame_number);
  for (const auto& sw : t.switches) {
    auto& q = insert_switch;
    q.bind(1, team_code(team));
    q.bind(2, t.frame_number);
    q.bind(3, t.time_s);
    q.bind(4, std::int64_t{sw.robot_id});
    q.bind(5, std::string_view(to_string(sw.from)));
    q.bind(6, std::string_view(to_string(sw.to)));
    q.bind(7, sw.reason);
    q.bind(8, costs_json(sw.costs));
    q.run();
  }
}

void MatchLogWriter::Impl::write_referee(const RefereeItem& r) {
  begin();
  auto& s = insert_referee;
  s.bind(1, r.frame);
  s.bind(2, to_string(r.command.foul));
  s.bind(3, team_code(r.command.team));
  s.bind(4, static_cast<std::int64_t>(r.command.quadrant));
  s.bind(5, r.command.timestamp_s);
  s.bind(6, to_string(r.command.half));
  s.run();
}

void MatchLogWriter::Impl::write_event(const MatchEvent& e) {
  begin();
  auto& s = insert_event;
  s.bind(1, e.frame);
  s.bind(2, e.time_s);
  s.bind(3, e.kind);
  s.bind(4, team_code(e.team));
  s.bind(5, std::int64_t{e.robot_id});
  s.bind(6, e.detail);
  s.bind(7, e.reason);
  s.run();
}

void MatchLogWriter::Impl::write_latency(const LatencySample& l) {
  begin();
  auto& s = insert_latency;
  s.bind(1, row_key(l.frame, l.team));
  s.bind(2, l.frame);
  s.bind(3, team_code(l.team));
  s.bind(4, l.arrival_to_command_ns);
  s.bind(5, std::int64_t{l.frames_skipped});
  s.run();
}

void MatchLogWriter::Impl::write_final(const FinalItem& f) {
  begin();
  put_meta.bind(1, "final." + f.key);
  put_meta.bind(2, f.value);
  put_meta.run();
}

void MatchLogWriter::Impl::finish() {
  // Best effort after a failure too: whatever can still be committed is worth keeping.
  auto attempt = [this](auto&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      if (error.empty()) error = e.what();
    }
  };
  attempt([this] { flush_ticks(); });
  attempt([this] { finish_chunk(); });
  // Only a log closed after every write succeeded has a summary: `replay info` trusts it.
  if (error.empty()) {
    if (const auto json = summary.json()) {
      attempt([&] {
        begin();
        put_meta.bind(1, std::string_view("summary"));
        put_meta.bind(2, *json);
        put_meta.run();
      });
    }
  }
  if (dropped > 0) {
    attempt([this] {
      begin();
      put_meta.bind(1, std::string_view("writer.dropped_items"));
      put_meta.bind(2, std::to_string(dropped));
      put_meta.run();
    });
  }
  attempt([this] { commit(); });
  // Statements hold the schema; they go before the journal mode changes.
  release_statements();
  // Fold the WAL into the file, so that everything recorded is in the log file itself, then
  // leave WAL mode, so that the finished log is one self-contained file.
  attempt([this] { checkpoint_whole_wal(); });
  // Leaving WAL mode needs every other connection gone: a viewer following the log (`vsss view
  // --follow`, another process) keeps it open, and then the log stays in WAL mode, with its WAL
  // empty: complete and readable, so that is no error of the recording.
  try {
    detail::query_text(db, "PRAGMA journal_mode=DELETE");
  } catch (const std::exception&) {
  }
  db.close();
}

// ---------------------------------------------------------------------------------------------

MatchLogWriter::MatchLogWriter(const std::string& path, const MatchMetadata& meta,
                               const LogWriterOptions& options)
    : impl_(std::make_unique<Impl>(path, meta, options)) {}

MatchLogWriter::~MatchLogWriter() {
  try {
    // The run that recorded failed: what was written stays PATH.partial, and an older log at
    // PATH is not replaced by it.
    if (std::uncaught_exceptions() > impl_->uncaught) {
      impl_->stop_thread();
      return;
    }
    close();
  } catch (...) {
    // A destructor cannot report; close() explicitly to see the error.
  }
}

void MatchLogWriter::add_frame(const Frame& f) {
  impl_->push<Frame>(f);
}

void MatchLogWriter::add_referee(std::int64_t frame, const RefereeCommand& c) {
  impl_->push<RefereeItem>(RefereeItem{frame, c});
}

namespace {
// Checked on the caller's thread: a bad argument is the caller's bug and must not stop the
// recording on the writer's thread.
void require_playing_team(TeamColor team, const char* what) {
  if (team != TeamColor::Blue && team != TeamColor::Yellow)
    throw std::invalid_argument(std::string(what) + " needs the blue or the yellow team");
}
}  // namespace

void MatchLogWriter::add_trace(TeamColor team, TickTrace trace) {
  require_playing_team(team, "add_trace");
  impl_->push<TraceItem>(TraceItem{team, std::move(trace)});
}

void MatchLogWriter::add_event(const MatchEvent& e) {
  impl_->push<MatchEvent>(e);
}

void MatchLogWriter::add_latency(TeamColor team, std::int64_t frame,
                                 std::int64_t arrival_to_command_ns, int frames_skipped) {
  require_playing_team(team, "add_latency");
  impl_->push<LatencyItem>(LatencyItem{{team, frame, arrival_to_command_ns, frames_skipped}});
}

void MatchLogWriter::set_final(const std::string& key, const std::string& value) {
  impl_->push<FinalItem>(FinalItem{key, value});
}

void MatchLogWriter::Impl::stop_thread() {
  {
    std::lock_guard lock(mutex);
    closed = true;
    stop = true;
  }
  wake.notify_one();
  if (thread.joinable()) thread.join();
}

void MatchLogWriter::Impl::publish() {
  // A reader still attached when the writer closed keeps the WAL: the log is then the partial
  // file and its -wal together, and renaming the file alone would lose the last commits.
  std::error_code ec;
  if (std::filesystem::exists(file + "-wal", ec))
    throw std::runtime_error(path + ": a reader held " + file + " open as it closed, so " + file +
                             "-wal was not folded into it; the complete log is those two files");
  staged->publish();
}

void MatchLogWriter::close() {
  Impl& d = *impl_;
  d.stop_thread();
  if (d.close_reported) return;
  d.close_reported = true;
  if (!d.error.empty())
    throw std::runtime_error(d.path + ": writing the match log failed: " + d.error +
                             (d.staged ? "; what was written is in " + d.file : std::string()));
  if (!d.staged) return;
  d.publish();
  d.file = d.path;
}

const std::string& MatchLogWriter::file_path() const {
  return impl_->file;
}

std::size_t MatchLogWriter::pending() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->queue.size() + impl_->batch_left.load();
}

}  // namespace vsss::replay

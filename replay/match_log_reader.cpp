#include "replay/match_log_reader.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include "replay/log_codec.h"
#include "replay/log_schema.h"
#include "replay/log_sqlite.h"

namespace vsss::replay {

namespace {

using detail::DecodeError;
using detail::SqliteError;
using detail::Statement;

// Far beyond any key the writer uses, and small enough that probing arithmetic cannot overflow.
constexpr std::int64_t kMaxKey = std::int64_t{1} << 60;
constexpr std::size_t kMaxDamageReports = 100;
// A damaged interior page can make SQLite walk the same leaves again and again: this many rows
// in a row that go backwards end the walk there.
constexpr int kMaxOutOfOrderRows = 1000;

constexpr const char* kFrameColumns =
    "frame, time_s, ball_seen, ball_x, ball_y, ball_has_velocity, ball_vx, ball_vy, robots";
constexpr const char* kTickColumns =
    "id, frame, team, time_s, world_ns, coach_ns, total_ns, robot0, role0, robot1, role1, "
    "robot2, role2, trace";

template <class T>
std::optional<T> parse_int(const std::string& s) {
  T v{};
  const auto* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end) return std::nullopt;
  return v;
}

// A NULL where the writer never writes one is damage.
std::int64_t required_int(const Statement& s, int c) {
  if (s.is_null(c)) throw DecodeError("unexpected NULL column");
  return s.int64(c);
}

// Reads a REAL column; NULL (NaN was written) is flagged for the decoder.
double real_or_flag(const Statement& s, int c, bool& null_flag) {
  if (s.is_null(c)) {
    null_flag = true;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return s.real(c);
}

// Columns as in kFrameColumns, from column `c0`.
Frame read_frame_row(const Statement& s, int c0) {
  detail::FrameColumns cols;
  const std::int64_t number = required_int(s, c0);
  cols.time_s = real_or_flag(s, c0 + 1, cols.any_null);
  cols.ball_seen = required_int(s, c0 + 2) != 0;
  cols.ball_x = real_or_flag(s, c0 + 3, cols.any_null);
  cols.ball_y = real_or_flag(s, c0 + 4, cols.any_null);
  cols.ball_has_velocity = required_int(s, c0 + 5) != 0;
  cols.ball_vx = real_or_flag(s, c0 + 6, cols.any_null);
  cols.ball_vy = real_or_flag(s, c0 + 7, cols.any_null);
  return detail::decode_frame(number, cols, s.blob(c0 + 8));
}

struct TickRow {
  TeamColor team;
  TickTrace trace;
};

// A key of `table` as a reader of the damage report thinks of it.
std::string key_text(const std::string& table, std::int64_t key) {
  if (table == "ticks" || table == "latency") {
    const std::int64_t frame = key >= 0 ? key / 2 : (key - 1) / 2;
    return "frame " + std::to_string(frame) + " " +
           to_string(static_cast<TeamColor>(key - 2 * frame));
  }
  if (table == "frames") return "frame " + std::to_string(key);
  return "row " + std::to_string(key);
}

}  // namespace

struct MatchLogReader::Impl {
  std::string path;
  detail::Database db;
  MatchMetadata meta;
  std::map<std::string, std::string> finals;
  std::map<std::uint64_t, std::string> strings;
  std::vector<std::pair<std::int64_t, RefereeCommand>> referee;
  std::vector<MatchEvent> events;
  std::vector<std::int64_t> frames_ok;     // readable frames, ascending
  std::vector<std::int64_t> traces_ok[2];  // readable traces per team, ascending
  std::int64_t first = 0, last = -1, count = 0;

  mutable std::recursive_mutex mutex;
  mutable Statement get_frame, get_tick;
  mutable std::vector<std::string> damage;
  mutable std::set<std::string> damage_seen;
  mutable std::size_t damage_dropped = 0;

  void note(const std::string& what) const {
    std::lock_guard lock(mutex);
    if (!damage_seen.insert(what).second) return;
    if (damage.size() < kMaxDamageReports)
      damage.push_back(what);
    else
      ++damage_dropped;
  }

  // Whether a seek to the first row at or after `from` works, and which row it finds.
  enum class Probe { Row, End, Error };
  Probe probe(const std::string& table, std::int64_t from, std::int64_t to,
              std::int64_t& found) const;

  // Every row of a rowid table with from <= rowid <= to, in order, skipping what cannot be
  // read; `row` gets the statement (column 0 is the rowid, then `columns`).
  template <class F>
  void scan(const std::string& table, const std::string& columns, std::int64_t from,
            std::int64_t to, F&& row) const;

  const std::string* lookup_string(std::uint64_t id) const {
    auto it = strings.find(id);
    return it == strings.end() ? nullptr : &it->second;
  }
  // Columns as in kTickColumns, from column `c0`.
  TickRow read_tick_row(const Statement& s, int c0) const;

  std::optional<Frame> lookup_frame(std::int64_t number) const;
  std::optional<TickTrace> lookup_trace(TeamColor team, std::int64_t frame) const;

  void load_meta();
  void load_teams();
  void load_small_tables();
  void scan_frames_and_ticks();
  void find_complete_range();
};

MatchLogReader::Impl::Probe MatchLogReader::Impl::probe(const std::string& table, std::int64_t from,
                                                        std::int64_t to,
                                                        std::int64_t& found) const {
  try {
    Statement s(db, ("SELECT rowid FROM " + table +
                     " WHERE rowid >= ?1 AND rowid <= ?2 ORDER BY rowid LIMIT 1")
                        .c_str());
    s.bind(1, from);
    s.bind(2, to);
    if (!s.step()) return Probe::End;
    found = s.int64(0);
    // On a damaged page the seek's binary search can land on a cell with a garbage key:
    // a row before `from` means this part of the table cannot be trusted.
    return found < from || found > to ? Probe::Error : Probe::Row;
  } catch (const SqliteError&) {
    return Probe::Error;
  }
}

template <class F>
void MatchLogReader::Impl::scan(const std::string& table, const std::string& columns,
                                std::int64_t from, std::int64_t to, F&& row) const {
  Statement s;
  try {
    s = Statement(db, ("SELECT rowid, " + columns + " FROM " + table +
                       " WHERE rowid >= ?1 AND rowid <= ?2 ORDER BY rowid")
                          .c_str());
  } catch (const SqliteError& e) {
    // A table that a file of an earlier minor version does not have is simply empty.
    if (std::string(e.what()).find("no such table") == std::string::npos)
      note(table + ": unreadable (" + e.what() + ")");
    return;
  }
  std::int64_t next = from;
  while (next <= to) {
    s.reset();
    s.bind(1, next);
    s.bind(2, to);
    std::string error;
    try {
      int out_of_order = 0;
      while (s.step()) {
        const std::int64_t id = s.int64(0);
        // A page cut short reads as zeros after its cell pointers, which SQLite turns into
        // rows with rowid 0: rows that go backwards are damage, and must never send the scan
        // back (it would read the same pages for ever).
        if (id < next) {
          if (out_of_order++ == 0)
            note(table + ": rows out of order after " + key_text(table, next - 1) +
                 " (damaged page)");
          if (out_of_order > kMaxOutOfOrderRows)
            throw SqliteError(SQLITE_CORRUPT, "rows out of order");
          continue;
        }
        out_of_order = 0;
        row(s);
        if (id >= to) return;
        next = id + 1;
      }
      return;
    } catch (const SqliteError& e) {
      error = e.what();
    }
    // The row at or after `next` could not be read. If a seek still finds it, only that row
    // is bad; otherwise find the first key after the damaged pages, doubling the step, then
    // narrowing it down.
    std::int64_t found = 0;
    const Probe p = probe(table, next, to, found);
    if (p == Probe::End) return;
    if (p == Probe::Row) {
      note(table + ": " + key_text(table, found) + " unreadable (" + error + ")");
      if (found >= to) return;
      next = found + 1;
      continue;
    }
    std::int64_t bad = next, step = 1;
    std::optional<std::int64_t> good;
    for (;;) {
      const std::int64_t at = to - next <= step ? to : next + step;  // the last probe is `to`
      if (probe(table, at, to, found) != Probe::Error) {
        good = at;
        break;
      }
      bad = at;
      if (at == to) break;
      step *= 2;
    }
    if (!good) {
      note(table +
           (next == from ? std::string(": unreadable")
                         : ": unreadable from " + key_text(table, next) + " on") +
           " (" + error + ")");
      return;
    }
    while (*good - bad > 1) {
      const std::int64_t mid = bad + (*good - bad) / 2;
      if (probe(table, mid, to, found) != Probe::Error)
        good = mid;
      else
        bad = mid;
    }
    note(table + ": " + key_text(table, next) + " to " + key_text(table, *good - 1) +
         " unreadable (" + error + ")");
    next = *good;
  }
}

TickRow MatchLogReader::Impl::read_tick_row(const Statement& s, int c0) const {
  detail::TickColumns cols;
  const std::int64_t id = required_int(s, c0);
  const std::int64_t frame = required_int(s, c0 + 1);
  const auto team = detail::team_from_code(required_int(s, c0 + 2));
  if (!team || *team == TeamColor::None || detail::team_frame_id(frame, *team) != id)
    throw DecodeError("the row's key does not match its frame and team");
  cols.time_s = real_or_flag(s, c0 + 3, cols.time_null);
  cols.world_ns = required_int(s, c0 + 4);
  cols.coach_ns = required_int(s, c0 + 5);
  cols.total_ns = required_int(s, c0 + 6);
  for (int i = 0; i < detail::kRobotColumnSlots; ++i) {
    auto& slot = cols.slots[i];
    const int c = c0 + 7 + 2 * i;
    slot.present = !s.is_null(c);
    if (!slot.present) continue;
    slot.robot_id = s.int64(c);
    slot.role = required_int(s, c + 1);
  }
  int missing = 0;
  TickRow r{*team, detail::decode_trace(
                       frame, cols, s.blob(c0 + 13), meta.match_seed,
                       [this](std::uint64_t sid) { return lookup_string(sid); }, missing)};
  if (missing)
    note("strings: " + std::to_string(missing) + " RRT purpose(s) of frame " +
         std::to_string(frame) + " refer to a missing string");
  return r;
}

void MatchLogReader::Impl::load_meta() {
  std::map<std::string, std::string> kv;
  // The meta table decides whether this is a log at all, so its errors are open()'s errors.
  try {
    Statement s(db, "SELECT key, value FROM meta");
    while (s.step()) kv[s.text(0)] = s.text(1);
  } catch (const SqliteError& e) {
    const std::string what = e.what();
    if (what.find("no such table") != std::string::npos)
      throw std::runtime_error(path + ": not a match log (no meta table)");
    if (kv.find("format_major") == kv.end())
      throw std::runtime_error(path + ": not a match log, or too damaged to read (" + what + ")");
    note("meta: partly unreadable (" + what + ")");
  }
  const auto major_it = kv.find("format_major");
  if (major_it == kv.end())
    throw std::runtime_error(path + ": not a match log (no format version in meta)");
  const auto major = parse_int<int>(major_it->second);
  const auto minor = parse_int<int>(kv.count("format_minor") ? kv["format_minor"] : "0");
  if (!major || *major < 1)
    throw std::runtime_error(path + ": not a match log (bad format version '" + major_it->second +
                             "')");
  if (*major > kLogFormatMajor)
    throw std::runtime_error(path + ": log format " + std::to_string(*major) +
                             ".x is newer than this program reads (" +
                             std::to_string(kLogFormatMajor) + ".x)");
  meta.format_major = *major;
  meta.format_minor = minor.value_or(0);
  for (auto& [k, v] : kv) {
    if (k == "software_version") {
      meta.software_version = v;
    } else if (k == "software_commit") {
      meta.software_commit = v;
    } else if (k == "created_utc") {
      meta.created_utc = v;
    } else if (k == "source") {
      meta.source = v;
    } else if (k == "match_seed") {
      if (auto seed = parse_int<std::uint64_t>(v))
        meta.match_seed = *seed;
      else
        note("meta: bad match_seed '" + v + "'");
    } else if (k == "field") {
      try {
        meta.field = field_geometry_from_json(v, path + ": meta field");
      } catch (const std::exception& e) {
        note(std::string("meta: bad field geometry (") + e.what() + ")");
      }
    } else if (k.rfind("extra.", 0) == 0) {
      meta.extra[k.substr(6)] = v;
    } else if (k.rfind("final.", 0) == 0) {
      finals[k.substr(6)] = v;
    } else if (k == "writer.dropped_items") {
      note("writer: " + v + " item(s) beyond the format's limits were not recorded");
    }
  }
}

void MatchLogReader::Impl::load_teams() {
  std::map<std::int64_t, TeamInfo> teams;
  scan("teams", "team, name, kind", -kMaxKey, kMaxKey, [&](const Statement& s) {
    const auto color = detail::team_from_code(s.int64(1));
    if (!color) return note("teams: bad team code " + std::to_string(s.int64(1)));
    TeamInfo& t = teams[s.int64(1)];
    t.color = *color;
    t.name = s.text(2);
    t.kind = s.text(3);
  });
  scan("config_files", "team, name, text", -kMaxKey, kMaxKey, [&](const Statement& s) {
    const auto color = detail::team_from_code(s.int64(1));
    if (!color) return note("config_files: bad team code " + std::to_string(s.int64(1)));
    TeamInfo& t = teams[s.int64(1)];
    t.color = *color;
    t.config_files[s.text(2)] = s.text(3);
  });
  for (auto& [code, t] : teams) meta.teams.push_back(std::move(t));
}

void MatchLogReader::Impl::load_small_tables() {
  scan("strings", "id, text", -kMaxKey, kMaxKey,
       [&](const Statement& s) { strings[static_cast<std::uint64_t>(s.int64(1))] = s.text(2); });

  scan("referee", "frame, foul, team, quadrant, timestamp_s, half", -kMaxKey, kMaxKey,
       [&](const Statement& s) {
         RefereeCommand c;
         const auto foul = foul_from_string(s.text(2));
         const auto team = detail::team_from_code(s.int64(3));
         const auto half = detail::half_from_name(s.text(6));
         const std::int64_t quadrant = s.int64(4);
         if (!foul || !team || !half || quadrant < 0 || quadrant > 4)
           return note("referee: row " + std::to_string(s.int64(0)) + " has bad values");
         c.foul = *foul;
         c.team = *team;
         c.quadrant = static_cast<Quadrant>(quadrant);
         bool null_time = false;
         c.timestamp_s = real_or_flag(s, 5, null_time);
         c.half = *half;
         referee.emplace_back(s.int64(1), c);
       });
  std::stable_sort(referee.begin(), referee.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  scan("events", "frame, time_s, kind, team, robot, detail", -kMaxKey, kMaxKey,
       [&](const Statement& s) {
         MatchEvent e;
         const auto team = detail::team_from_code(s.int64(4));
         const std::int64_t robot = s.int64(5);
         if (!team || robot < std::numeric_limits<int>::min() ||
             robot > std::numeric_limits<int>::max())
           return note("events: row " + std::to_string(s.int64(0)) + " has bad values");
         e.frame = s.int64(1);
         bool null_time = false;
         e.time_s = real_or_flag(s, 2, null_time);
         e.kind = s.text(3);
         e.team = *team;
         e.robot_id = static_cast<int>(robot);
         e.detail = s.text(6);
         events.push_back(std::move(e));
       });
}

void MatchLogReader::Impl::scan_frames_and_ticks() {
  scan("frames", kFrameColumns, -kMaxKey, kMaxKey, [&](const Statement& s) {
    try {
      read_frame_row(s, 1);
      frames_ok.push_back(s.int64(0));
    } catch (const DecodeError& e) {
      note("frames: frame " + std::to_string(s.int64(0)) + " damaged (" + e.what() + ")");
    }
  });
  scan("ticks", kTickColumns, -kMaxKey, kMaxKey, [&](const Statement& s) {
    try {
      const TickRow r = read_tick_row(s, 1);
      traces_ok[static_cast<int>(r.team)].push_back(r.trace.frame_number);
    } catch (const DecodeError& e) {
      note("ticks: " + key_text("ticks", s.int64(0)) + " damaged (" + e.what() + ")");
    }
  });
}

void MatchLogReader::Impl::find_complete_range() {
  std::vector<TeamColor> traced;
  for (int t = 0; t < 2; ++t)
    if (!traces_ok[t].empty()) traced.push_back(static_cast<TeamColor>(t));
  for (auto it = frames_ok.rbegin(); it != frames_ok.rend(); ++it) {
    const bool complete = std::all_of(traced.begin(), traced.end(), [&](TeamColor t) {
      const auto& ok = traces_ok[static_cast<int>(t)];
      return std::binary_search(ok.begin(), ok.end(), *it);
    });
    // On a partly overwritten page a key lookup (a binary search among the page's cells) can
    // miss a row that the scan read: confirm the frame the way frame() and trace() will see it.
    if (!complete || !lookup_frame(*it)) continue;
    if (!std::all_of(traced.begin(), traced.end(),
                     [&](TeamColor t) { return lookup_trace(t, *it).has_value(); }))
      continue;
    last = *it;
    first = frames_ok.front();
    count = static_cast<std::int64_t>(frames_ok.rend() - it);
    return;
  }
}

std::optional<Frame> MatchLogReader::Impl::lookup_frame(std::int64_t number) const {
  std::lock_guard lock(mutex);
  if (!get_frame.valid()) return std::nullopt;
  try {
    get_frame.reset();
    get_frame.bind(1, number);
    if (!get_frame.step()) return std::nullopt;
    Frame f = read_frame_row(get_frame, 0);
    get_frame.reset();
    return f;
  } catch (const std::exception& e) {
    get_frame.reset();
    note("frames: frame " + std::to_string(number) + " unreadable (" + e.what() + ")");
    return std::nullopt;
  }
}

std::optional<TickTrace> MatchLogReader::Impl::lookup_trace(TeamColor team,
                                                            std::int64_t frame) const {
  if (team != TeamColor::Blue && team != TeamColor::Yellow) return std::nullopt;
  std::lock_guard lock(mutex);
  if (!get_tick.valid()) return std::nullopt;
  try {
    get_tick.reset();
    get_tick.bind(1, detail::team_frame_id(frame, team));
    if (!get_tick.step()) return std::nullopt;
    TickRow r = read_tick_row(get_tick, 0);
    get_tick.reset();
    return std::move(r.trace);
  } catch (const std::exception& e) {
    get_tick.reset();
    note("ticks: " + key_text("ticks", detail::team_frame_id(frame, team)) + " unreadable (" +
         e.what() + ")");
    return std::nullopt;
  }
}

// ---------------------------------------------------------------------------------------------

MatchLogReader MatchLogReader::open(const std::string& path) {
  auto d = std::make_unique<Impl>();
  d->path = path;
  try {
    d->db = detail::Database(path, SQLITE_OPEN_READONLY);
    // A file cut short has fewer pages than its header says, which SQLite refuses outright
    // unless the schema is "writable"; with it, the pages that are there can be read. The
    // connection is read-only, so nothing is written. Cell checks catch more damage early.
    d->db.exec("PRAGMA writable_schema=ON");
    d->db.exec("PRAGMA cell_size_check=ON");
  } catch (const SqliteError& e) {
    throw std::runtime_error(std::string(e.what()));
  }
  d->load_meta();
  d->load_teams();
  d->load_small_tables();
  d->scan_frames_and_ticks();
  try {
    d->get_frame = Statement(
        d->db, (std::string("SELECT ") + kFrameColumns + " FROM frames WHERE frame = ?1").c_str());
    d->get_tick = Statement(
        d->db, (std::string("SELECT ") + kTickColumns + " FROM ticks WHERE id = ?1").c_str());
  } catch (const SqliteError& e) {
    // Lookups then find nothing; the scan above already said why.
    d->note(std::string("lookups unavailable (") + e.what() + ")");
  }
  d->find_complete_range();
  return MatchLogReader(std::move(d));
}

MatchLogReader::MatchLogReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MatchLogReader::MatchLogReader(MatchLogReader&&) noexcept = default;
MatchLogReader& MatchLogReader::operator=(MatchLogReader&&) noexcept = default;
MatchLogReader::~MatchLogReader() = default;

const std::string& MatchLogReader::path() const {
  return impl_->path;
}

const MatchMetadata& MatchLogReader::metadata() const {
  return impl_->meta;
}

std::int64_t MatchLogReader::frame_count() const {
  return impl_->count;
}

std::int64_t MatchLogReader::first_frame() const {
  return impl_->first;
}

std::int64_t MatchLogReader::last_frame() const {
  return impl_->last;
}

std::optional<Frame> MatchLogReader::frame(std::int64_t number) const {
  return impl_->lookup_frame(number);
}

std::optional<TickTrace> MatchLogReader::trace(TeamColor team, std::int64_t frame) const {
  return impl_->lookup_trace(team, frame);
}

std::vector<std::pair<std::int64_t, RefereeCommand>> MatchLogReader::referee_commands() const {
  return impl_->referee;
}

RefereeCommand MatchLogReader::referee_at(std::int64_t frame) const {
  const auto& r = impl_->referee;
  // The last command whose frame is <= `frame`.
  auto it = std::upper_bound(r.begin(), r.end(), frame,
                             [](std::int64_t f, const auto& item) { return f < item.first; });
  if (it == r.begin()) return RefereeCommand{};
  return std::prev(it)->second;
}

std::vector<MatchEvent> MatchLogReader::events() const {
  return impl_->events;
}

std::vector<LatencySample> MatchLogReader::latency(TeamColor team) const {
  const Impl& d = *impl_;
  std::vector<LatencySample> out;
  if (team != TeamColor::Blue && team != TeamColor::Yellow) return out;
  std::lock_guard lock(d.mutex);
  d.scan("latency", "frame, team, arrival_to_command_ns, frames_skipped", -kMaxKey, kMaxKey,
         [&](const Statement& s) {
           if (s.int64(2) != static_cast<std::int64_t>(team)) return;
           const std::int64_t skipped = s.int64(4);
           out.push_back({team, s.int64(1), s.int64(3),
                          static_cast<int>(std::clamp<std::int64_t>(
                              skipped, 0, std::numeric_limits<int>::max()))});
         });
  return out;
}

void MatchLogReader::for_each_frame(const std::function<void(const Frame&)>& f) const {
  const Impl& d = *impl_;
  if (d.last < d.first) return;
  std::lock_guard lock(d.mutex);
  d.scan("frames", kFrameColumns, d.first, d.last, [&](const Statement& s) {
    std::optional<Frame> frame;
    try {
      frame = read_frame_row(s, 1);
    } catch (const DecodeError& e) {
      d.note("frames: frame " + std::to_string(s.int64(0)) + " damaged (" + e.what() + ")");
    }
    // Outside the try: the caller's exceptions are the caller's.
    if (frame) f(*frame);
  });
}

void MatchLogReader::for_each_trace(TeamColor team,
                                    const std::function<void(const TickTrace&)>& f) const {
  const Impl& d = *impl_;
  if (d.last < d.first || (team != TeamColor::Blue && team != TeamColor::Yellow)) return;
  std::lock_guard lock(d.mutex);
  d.scan("ticks", kTickColumns, detail::team_frame_id(d.first, team),
         detail::team_frame_id(d.last, team), [&](const Statement& s) {
           if (s.is_null(3) || s.int64(3) != static_cast<std::int64_t>(team)) return;
           std::optional<TickRow> row;
           try {
             row = d.read_tick_row(s, 1);
           } catch (const DecodeError& e) {
             d.note("ticks: " + key_text("ticks", s.int64(0)) + " damaged (" + e.what() + ")");
           }
           if (row) f(row->trace);
         });
}

std::vector<std::string> MatchLogReader::damage() const {
  const Impl& d = *impl_;
  std::lock_guard lock(d.mutex);
  auto out = d.damage;
  if (d.damage_dropped)
    out.push_back("... and " + std::to_string(d.damage_dropped) + " more damage reports");
  return out;
}

std::string MatchLogReader::final_value(const std::string& key) const {
  auto it = impl_->finals.find(key);
  return it == impl_->finals.end() ? std::string() : it->second;
}

}  // namespace vsss::replay

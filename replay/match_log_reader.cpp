#include "replay/match_log_reader.h"

#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <thread>
#include <type_traits>

#include "replay/log_chunk.h"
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
// Format 2: the same rows without their blobs, which are in `chunks`.
constexpr const char* kFrameColumns2 =
    "frame, time_s, ball_seen, ball_x, ball_y, ball_has_velocity, ball_vx, ball_vy";
constexpr const char* kTickColumns2 =
    "id, frame, team, time_s, world_ns, coach_ns, total_ns, robot0, role0, robot1, role1, "
    "robot2, role2";
// A chunk's data is asked for on its own: SQLite reads every column a statement names, overflow
// pages included, and a reader of a few seconds must not read the whole match.
constexpr const char* kChunkColumns = "first_frame, last_frame, items, codec, raw_bytes, xxh64";
// Far beyond any chunk the writer makes (about 30 KB a second of match, 65 KB for the synthetic
// worst case), so that a damaged size never makes the reader allocate much.
constexpr std::int64_t kMaxChunkRawBytes = std::int64_t{64} << 20;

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
detail::FrameColumns read_frame_columns(const Statement& s, int c0) {
  detail::FrameColumns cols;
  cols.time_s = real_or_flag(s, c0 + 1, cols.any_null);
  cols.ball_seen = required_int(s, c0 + 2) != 0;
  cols.ball_x = real_or_flag(s, c0 + 3, cols.any_null);
  cols.ball_y = real_or_flag(s, c0 + 4, cols.any_null);
  cols.ball_has_velocity = required_int(s, c0 + 5) != 0;
  cols.ball_vx = real_or_flag(s, c0 + 6, cols.any_null);
  cols.ball_vy = real_or_flag(s, c0 + 7, cols.any_null);
  return cols;
}

// Columns as in kTickColumns, from column `c0`; checks that the key matches frame and team.
detail::TickColumns read_tick_columns(const Statement& s, int c0, std::int64_t& frame,
                                      TeamColor& team) {
  detail::TickColumns cols;
  const std::int64_t id = required_int(s, c0);
  frame = required_int(s, c0 + 1);
  const auto t = detail::team_from_code(required_int(s, c0 + 2));
  if (!t || *t == TeamColor::None || detail::team_frame_id(frame, *t) != id)
    throw DecodeError("the row's key does not match its frame and team");
  team = *t;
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
  return cols;
}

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

// Whether the file is as long as its SQLite header says (page size at byte 16, page count at
// byte 28, big-endian): a log cut short after it was closed still has the summary written at
// close in its first pages, which no longer describes it.
bool as_long_as_its_header_says(const std::string& path, std::uintmax_t file_bytes) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[32] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return false;
  const std::uint32_t page = h[16] << 8 | h[17];
  const std::uint32_t pages = std::uint32_t{h[28]} << 24 | h[29] << 16 | h[30] << 8 | h[31];
  const std::uintmax_t page_bytes = page == 1 ? 65536 : page;
  return page_bytes * pages <= file_bytes;
}

bool playing(TeamColor team) {
  return team == TeamColor::Blue || team == TeamColor::Yellow;
}

}  // namespace

struct MatchLogReader::Impl {
  // The encoded rows that decoded at open(), kept in one buffer: every later answer comes from
  // them, so it agrees with what open() found (on a damaged page SQLite's answers depend on what
  // was read before) and costs no query.
  struct FrameRef {
    std::int64_t number;
    detail::FrameColumns cols;
    std::size_t offset, size;
  };
  struct TickRef {
    std::int64_t frame;
    detail::TickColumns cols;
    std::size_t offset, size;
  };

  std::string path;
  detail::Database db;  // open during open() only
  MatchMetadata meta;
  std::map<std::string, std::string> finals;
  std::string summary;  // meta "summary" (format 2, written at close), or empty
  std::map<std::uint64_t, std::string> strings;
  std::vector<std::pair<std::int64_t, RefereeCommand>> referee;
  std::vector<MatchEvent> events;
  std::vector<LatencySample> latency[2];
  bool traced[2] = {false, false};  // the team recorded traces: meta says so, or rows exist
  std::string arena;
  std::vector<FrameRef> frames;   // ascending
  std::vector<TickRef> ticks[2];  // per team, ascending
  std::int64_t first = 0, last = -1, count = 0;
  std::vector<std::string> damage;
  std::set<std::string> damage_seen;
  std::size_t damage_dropped = 0;

  void note(const std::string& what) {
    if (!damage_seen.insert(what).second) return;
    if (damage.size() < kMaxDamageReports)
      damage.push_back(what);
    else
      ++damage_dropped;
  }

  // Whether a seek to the first row at or after `from` works, and which row it finds.
  enum class Probe { Row, End, Error };
  Probe probe(const std::string& table, std::int64_t from, std::int64_t to, std::int64_t& found);

  // Every row of a rowid table, in key order, skipping what cannot be read; `row` gets the
  // statement (column 0 is the rowid, then `columns`).
  template <class F>
  void scan(const std::string& table, const std::string& columns, F&& row,
            std::int64_t from = -kMaxKey, std::int64_t to = kMaxKey);
  // After reading the row at or after `next` failed with `error`: notes the damage, and gives
  // the key to go on from, or nothing when no row after it can be read. `from` is the scan's.
  std::optional<std::int64_t> skip_damage(const std::string& table, std::int64_t from,
                                          std::int64_t next, std::int64_t to,
                                          const std::string& error);
  // The first key in (`next`, `to`] from which a seek works again, when one from `next` fails.
  std::optional<std::int64_t> end_of_damage(const std::string& table, std::int64_t next,
                                            std::int64_t to);

  const std::string* lookup_string(std::uint64_t id) const {
    auto it = strings.find(id);
    return it == strings.end() ? nullptr : &it->second;
  }
  std::string_view bytes(std::size_t offset, std::size_t size) const {
    return std::string_view(arena).substr(offset, size);
  }
  Frame decode(const FrameRef& r) const {
    return detail::decode_frame(r.number, r.cols, bytes(r.offset, r.size));
  }
  TickTrace decode(const TickRef& r, int& missing_strings) const {
    return detail::decode_trace(
        r.frame, r.cols, bytes(r.offset, r.size), meta.match_seed,
        [this](std::uint64_t sid) { return lookup_string(sid); }, missing_strings);
  }
  const FrameRef* find_frame(std::int64_t number) const;
  const TickRef* find_tick(TeamColor team, std::int64_t frame) const;

  // The file's format is `major`.`minor` or later.
  bool at_least(int major, int minor) const {
    return meta.format_major > major || (meta.format_major == major && meta.format_minor >= minor);
  }
  void load_meta();
  // Format 2: the plain rows, then the chunks holding their blobs.
  void load_chunked(std::int64_t from, std::int64_t to);
  void add_chunk_item(const detail::ChunkItem& item, std::int64_t from, std::int64_t to,
                      int& missing_strings);
  void load_teams();
  void load_small_tables();
  void load_frames_and_ticks(const ReadWindow& window);
  void find_complete_range();
};

MatchLogReader::Impl::Probe MatchLogReader::Impl::probe(const std::string& table, std::int64_t from,
                                                        std::int64_t to, std::int64_t& found) {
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
void MatchLogReader::Impl::scan(const std::string& table, const std::string& columns, F&& row,
                                std::int64_t from, std::int64_t to) {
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
    const auto resume = skip_damage(table, from, next, to, error);
    if (!resume) return;
    next = *resume;
  }
}

std::optional<std::int64_t> MatchLogReader::Impl::skip_damage(const std::string& table,
                                                              std::int64_t from, std::int64_t next,
                                                              std::int64_t to,
                                                              const std::string& error) {
  // If a seek still finds the row, only that row is bad.
  std::int64_t found = 0;
  const Probe p = probe(table, next, to, found);
  if (p == Probe::End) return std::nullopt;
  if (p == Probe::Row) {
    note(table + ": " + key_text(table, found) + " unreadable (" + error + ")");
    if (found >= to) return std::nullopt;
    return found + 1;
  }
  const auto good = end_of_damage(table, next, to);
  if (!good) {
    note(table +
         (next == from ? std::string(": unreadable")
                       : ": unreadable from " + key_text(table, next) + " on") +
         " (" + error + ")");
    return std::nullopt;
  }
  note(table + ": " + key_text(table, next) + " to " + key_text(table, *good - 1) +
       " unreadable (" + error + ")");
  return good;
}

std::optional<std::int64_t> MatchLogReader::Impl::end_of_damage(const std::string& table,
                                                                std::int64_t next,
                                                                std::int64_t to) {
  // Steps doubling from `next` until a seek works, then halving between the last failure and it.
  std::int64_t bad = next, good = 0, step = 1, found = 0;
  for (;;) {
    const std::int64_t at = to - next <= step ? to : next + step;  // the last probe is `to`
    if (probe(table, at, to, found) != Probe::Error) {
      good = at;
      break;
    }
    bad = at;
    if (at == to) return std::nullopt;
    step *= 2;
  }
  while (good - bad > 1) {
    const std::int64_t mid = bad + (good - bad) / 2;
    if (probe(table, mid, to, found) != Probe::Error)
      good = mid;
    else
      bad = mid;
  }
  return good;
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
      throw std::runtime_error(path +
                               ": not a match log, or cut short before its metadata (no meta "
                               "table)");
    if (kv.find("format_major") == kv.end())
      throw std::runtime_error(path + ": not a match log, or too damaged to read (" + what + ")");
    note("meta: partly unreadable (" + what + ")");
  }
  const auto major_it = kv.find("format_major");
  if (major_it == kv.end())
    throw std::runtime_error(path +
                             ": not a match log, or its metadata is damaged (no format version)");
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
    } else if (k == "traced.blue") {
      traced[0] = true;
    } else if (k == "traced.yellow") {
      traced[1] = true;
    } else if (k == "summary") {
      summary = v;
    } else if (k == "writer.dropped_items") {
      note("writer: " + v + " item(s) beyond the format's limits were not recorded");
    }
  }
}

void MatchLogReader::Impl::load_teams() {
  std::map<std::int64_t, TeamInfo> teams;
  // Format 1.0 kept the side as text: "extra.blue_on_left", anything but "false" (or no key)
  // meaning blue defended -x, FIRASim's default. Before 1.2 no match changed ends at half time.
  const bool typed_side = at_least(1, 1);
  const bool typed_swap = at_least(1, 2);
  const auto legacy = meta.extra.find("blue_on_left");
  const bool blue_on_left = legacy == meta.extra.end() || legacy->second != "false";
  const std::string columns = !typed_side ? "team, name, kind"
                              : !typed_swap
                                  ? "team, name, kind, defends_positive_x"
                                  : "team, name, kind, defends_positive_x, swaps_sides_at_half";
  auto flag = [&](const Statement& s, int column, const char* what, TeamColor color, bool& out) {
    if (s.int64(column) == 0 || s.int64(column) == 1)
      out = s.int64(column) == 1;
    else
      note(std::string("teams: bad ") + what + " " + std::to_string(s.int64(column)) + " for " +
           std::string(to_string(color)));
  };
  scan("teams", columns, [&](const Statement& s) {
    const auto color = detail::team_from_code(s.int64(1));
    if (!color) return note("teams: bad team code " + std::to_string(s.int64(1)));
    TeamInfo& t = teams[s.int64(1)];
    t.color = *color;
    t.name = s.text(2);
    t.kind = TeamKind::from_record(s.text(3));
    if (!typed_side)
      t.defends_positive_x = (*color == TeamColor::Yellow) == blue_on_left;
    else
      flag(s, 4, "side", *color, t.defends_positive_x);
    if (typed_swap) flag(s, 5, "swaps_sides_at_half", *color, t.swaps_sides_at_half);
  });
  scan("config_files", "team, name, text", [&](const Statement& s) {
    const auto color = detail::team_from_code(s.int64(1));
    if (!color) return note("config_files: bad team code " + std::to_string(s.int64(1)));
    TeamInfo& t = teams[s.int64(1)];
    t.color = *color;
    t.config_files[s.text(2)] = s.text(3);
  });
  for (auto& [code, t] : teams) meta.teams.push_back(std::move(t));
}

void MatchLogReader::Impl::load_small_tables() {
  scan("strings", "id, text",
       [&](const Statement& s) { strings[static_cast<std::uint64_t>(s.int64(1))] = s.text(2); });

  scan("referee", "frame, foul, team, quadrant, timestamp_s, half", [&](const Statement& s) {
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

  const bool typed_reason = at_least(1, 1);
  scan("events",
       typed_reason ? "frame, time_s, kind, team, robot, detail, reason"
                    : "frame, time_s, kind, team, robot, detail",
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
         if (typed_reason) {
           e.reason = s.text(7);
         } else if (const auto colon = e.detail.find(": ");
                    e.kind == "foul" && colon != std::string::npos) {
           // Format 1.0 joined a foul's name and reason as "NAME: reason".
           e.reason = e.detail.substr(colon + 2);
           e.detail.resize(colon);
         }
         events.push_back(std::move(e));
       });

  scan("latency", "frame, team, arrival_to_command_ns, frames_skipped", [&](const Statement& s) {
    const auto team = detail::team_from_code(s.int64(2));
    if (!team || !playing(*team) || detail::team_frame_id(s.int64(1), *team) != s.int64(0))
      return note("latency: " + key_text("latency", s.int64(0)) + " has bad values");
    const std::int64_t skipped =
        std::clamp<std::int64_t>(s.int64(4), 0, std::numeric_limits<int>::max());
    latency[static_cast<int>(*team)].push_back(
        {*team, s.int64(1), s.int64(3), static_cast<int>(skipped)});
  });
}

void MatchLogReader::Impl::load_frames_and_ticks(const ReadWindow& window) {
  const std::int64_t from = std::clamp(window.first_frame, -kMaxKey / 4, kMaxKey / 4);
  const std::int64_t to = std::clamp(window.last_frame, -kMaxKey / 4, kMaxKey / 4);
  if (from > to) return;
  if (at_least(2, 0)) return load_chunked(from, to);
  scan(
      "frames", kFrameColumns,
      [&](const Statement& s) {
        const std::int64_t number = s.int64(0);
        try {
          const detail::FrameColumns cols = read_frame_columns(s, 1);
          const std::string_view blob = s.blob(9);
          detail::decode_frame(number, cols, blob);  // only what decodes is kept
          frames.push_back({number, cols, arena.size(), blob.size()});
          arena.append(blob);
        } catch (const DecodeError& e) {
          note("frames: frame " + std::to_string(number) + " damaged (" + e.what() + ")");
        }
      },
      from, to);
  int missing_strings = 0;
  scan(
      "ticks", kTickColumns,
      [&](const Statement& s) {
        try {
          std::int64_t frame = 0;
          TeamColor team = TeamColor::None;
          const detail::TickColumns cols = read_tick_columns(s, 1, frame, team);
          const std::string_view blob = s.blob(14);
          TickRef ref{frame, cols, arena.size(), blob.size()};
          arena.append(blob);
          try {
            decode(ref, missing_strings);
          } catch (const DecodeError&) {
            arena.resize(ref.offset);
            throw;
          }
          ticks[static_cast<int>(team)].push_back(ref);
          traced[static_cast<int>(team)] = true;
        } catch (const DecodeError& e) {
          note("ticks: " + key_text("ticks", s.int64(0)) + " damaged (" + e.what() + ")");
        }
      },
      // from and to are clamped far inside the keys' range.
      *detail::team_frame_id(from, TeamColor::Blue), *detail::team_frame_id(to, TeamColor::Yellow));
  if (missing_strings)
    note("strings: " + std::to_string(missing_strings) +
         " RRT purposes refer to a missing string (they read \"?\")");
}

void MatchLogReader::Impl::load_chunked(std::int64_t from, std::int64_t to) {
  std::map<std::int64_t, detail::FrameColumns> frame_rows;
  scan(
      "frames", kFrameColumns2,
      [&](const Statement& s) {
        const std::int64_t number = s.int64(0);
        try {
          frame_rows[number] = read_frame_columns(s, 1);
        } catch (const DecodeError& e) {
          note("frames: frame " + std::to_string(number) + " damaged (" + e.what() + ")");
        }
      },
      from, to);
  std::map<std::int64_t, detail::TickColumns> tick_rows[2];
  scan(
      "ticks", kTickColumns2,
      [&](const Statement& s) {
        try {
          std::int64_t frame = 0;
          TeamColor team = TeamColor::None;
          const detail::TickColumns cols = read_tick_columns(s, 1, frame, team);
          tick_rows[static_cast<int>(team)][frame] = cols;
        } catch (const DecodeError& e) {
          note("ticks: " + key_text("ticks", s.int64(0)) + " damaged (" + e.what() + ")");
        }
      },
      *detail::team_frame_id(from, TeamColor::Blue), *detail::team_frame_id(to, TeamColor::Yellow));

  // A later chunk's item for the same frame replaces an earlier one's, as a replaced row did.
  std::map<std::int64_t, FrameRef> got_frames;
  std::map<std::int64_t, TickRef> got_ticks[2];
  std::vector<std::pair<std::int64_t, std::int64_t>> lost;  // frame ranges of damaged chunks
  int missing_strings = 0;
  std::int64_t rowless = 0;  // items whose frames or ticks row is missing or unreadable
  struct ChunkRow {
    std::int64_t chunk, first_frame, last_frame, items, codec, raw_bytes;
    std::uint64_t xxh64;
  };
  std::vector<ChunkRow> chunk_rows;
  scan("chunks", kChunkColumns, [&](const Statement& s) {
    const ChunkRow c{s.int64(0),
                     s.int64(1),
                     s.int64(2),
                     s.int64(3),
                     s.int64(4),
                     s.int64(5),
                     static_cast<std::uint64_t>(s.int64(6))};
    if (c.last_frame >= from && c.first_frame <= to) chunk_rows.push_back(c);
  });
  // The chunks' bytes are read in order (through the one SQLite connection); then they are
  // checked, decompressed and every item decoded, the most of opening a long log (0.5 s for a
  // 600 s match on one core), on as many threads as the machine has; then taken in chunk order,
  // exactly as one thread would.
  struct ItemCheck {
    bool has_row = false;
    std::string error;  // empty: it decodes
  };
  struct OpenedChunk {
    std::string data;  // compressed, as read
    std::string failure;
    bool unreadable = false;  // failure is SQLite's, not the chunk's bytes
    std::string raw;
    std::vector<detail::ChunkItem> items;  // views into raw
    std::vector<ItemCheck> checks;
    int missing_strings = 0;
  };
  std::vector<OpenedChunk> opened(chunk_rows.size());
  Statement data_of;
  try {
    data_of = Statement(db, "SELECT data FROM chunks WHERE chunk = ?1");
  } catch (const SqliteError& e) {
    if (!chunk_rows.empty()) note(std::string("chunks: unreadable (") + e.what() + ")");
    chunk_rows.clear();
    opened.clear();
  }
  for (std::size_t k = 0; k < chunk_rows.size(); ++k) {
    try {
      data_of.reset();
      data_of.bind(1, chunk_rows[k].chunk);
      if (!data_of.step())
        opened[k].failure = "its row went missing";
      else
        opened[k].data.assign(data_of.blob(0));
    } catch (const SqliteError& e) {
      opened[k].failure = e.what();
      opened[k].unreadable = true;
    }
  }
  const auto open_one = [&](std::size_t k) {
    const ChunkRow& c = chunk_rows[k];
    OpenedChunk& o = opened[k];
    if (!o.failure.empty()) return;
    try {
      o.items = detail::open_chunk(c.chunk, c.codec, c.xxh64, c.raw_bytes, o.data, o.raw,
                                   kMaxChunkRawBytes);
      if (static_cast<std::int64_t>(o.items.size()) != c.items)
        throw DecodeError("holds another number of items than its row says");
      for (const auto& item : o.items)
        if (item.frame < c.first_frame || item.frame > c.last_frame)
          throw DecodeError("holds a frame outside its range");
    } catch (const DecodeError& e) {
      o.failure = e.what();
      o.items.clear();
      return;
    }
    o.data = std::string();
    o.checks.resize(o.items.size());
    for (std::size_t n = 0; n < o.items.size(); ++n) {
      const detail::ChunkItem& item = o.items[n];
      if (item.frame < from || item.frame > to) continue;
      ItemCheck& check = o.checks[n];
      try {
        if (item.kind == detail::ChunkItemKind::Frame) {
          const auto row = frame_rows.find(item.frame);
          if (row == frame_rows.end()) continue;  // its row is missing or unreadable
          check.has_row = true;
          detail::decode_frame(item.frame, row->second, item.blob);
        } else {
          const auto& rows = tick_rows[static_cast<int>(item.kind) - 1];
          const auto row = rows.find(item.frame);
          if (row == rows.end()) continue;
          check.has_row = true;
          detail::decode_trace(
              item.frame, row->second, item.blob, meta.match_seed,
              [this](std::uint64_t sid) { return lookup_string(sid); }, o.missing_strings);
        }
      } catch (const DecodeError& e) {
        check.error = e.what();
      }
    }
  };
  {
    const std::size_t threads = std::clamp<std::size_t>(
        std::min<std::size_t>(std::thread::hardware_concurrency(), opened.size() / 8), 1, 8);
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> failed(threads);
    const auto work = [&](std::size_t t) {
      try {
        for (std::size_t k; (k = next++) < opened.size();) open_one(k);
      } catch (...) {
        failed[t] = std::current_exception();  // out of memory, say: rethrown below
        next = opened.size();
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& t : pool) t.join();
    for (const auto& e : failed)
      if (e) std::rethrow_exception(e);
  }
  for (std::size_t k = 0; k < opened.size(); ++k) {
    const ChunkRow& c = chunk_rows[k];
    OpenedChunk& o = opened[k];
    if (!o.failure.empty()) {
      lost.emplace_back(c.first_frame, c.last_frame);
      note("chunks: chunk " + std::to_string(c.chunk) + " (frames " +
           std::to_string(c.first_frame) + " to " + std::to_string(c.last_frame) + ")" +
           (o.unreadable ? " unreadable (" : " damaged (") + o.failure + "), its frames are lost");
      continue;
    }
    missing_strings += o.missing_strings;
    for (std::size_t n = 0; n < o.items.size(); ++n) {
      const detail::ChunkItem& item = o.items[n];
      if (item.frame < from || item.frame > to) continue;
      const ItemCheck& check = o.checks[n];
      if (!check.has_row) {
        ++rowless;  // its row is missing or unreadable
        continue;
      }
      if (!check.error.empty()) {
        note((item.kind == detail::ChunkItemKind::Frame
                  ? "frames: frame " + std::to_string(item.frame)
                  : "ticks: frame " + std::to_string(item.frame) + " " +
                        to_string(static_cast<TeamColor>(static_cast<int>(item.kind) - 1))) +
             " damaged (" + check.error + ")");
        continue;
      }
      const std::size_t offset = arena.size();
      arena.append(item.blob);
      if (item.kind == detail::ChunkItemKind::Frame) {
        got_frames[item.frame] = {item.frame, frame_rows.find(item.frame)->second, offset,
                                  item.blob.size()};
      } else {
        const int team = static_cast<int>(item.kind) - 1;
        got_ticks[team][item.frame] = {item.frame, tick_rows[team].find(item.frame)->second, offset,
                                       item.blob.size()};
        traced[team] = true;
      }
    }
    o = OpenedChunk();  // its bytes are in the arena now
  }
  if (missing_strings)
    note("strings: " + std::to_string(missing_strings) +
         " RRT purposes refer to a missing string (they read \"?\")");

  // Rows whose blob no chunk holds, outside the chunks already reported: a chunks row lost.
  auto in_lost = [&](std::int64_t frame) {
    for (const auto& [a, b] : lost)
      if (frame >= a && frame <= b) return true;
    return false;
  };
  std::int64_t orphans = 0;
  for (const auto& [number, cols] : frame_rows)
    if (!got_frames.count(number) && !in_lost(number)) ++orphans;
  for (int team = 0; team < 2; ++team)
    for (const auto& [frame, cols] : tick_rows[team])
      if (!got_ticks[team].count(frame) && !in_lost(frame)) ++orphans;
  if (orphans)
    note("chunks: " + std::to_string(orphans) +
         " frame or tick rows have no blob in any chunk (a chunk is missing)");
  if (rowless)
    note("chunks: " + std::to_string(rowless) +
         " blobs have no readable frame or tick row to decode with (they are lost)");

  for (auto& [number, ref] : got_frames) frames.push_back(ref);
  for (int team = 0; team < 2; ++team)
    for (auto& [frame, ref] : got_ticks[team]) ticks[team].push_back(ref);
}

void MatchLogReader::Impl::find_complete_range() {
  for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
    bool complete = true;
    for (auto team : {TeamColor::Blue, TeamColor::Yellow})
      if (traced[static_cast<int>(team)] && !find_tick(team, it->number)) complete = false;
    if (!complete) continue;
    last = it->number;
    first = frames.front().number;
    count = static_cast<std::int64_t>(frames.rend() - it);
    return;
  }
}

const MatchLogReader::Impl::FrameRef* MatchLogReader::Impl::find_frame(std::int64_t number) const {
  auto it = std::lower_bound(frames.begin(), frames.end(), number,
                             [](const FrameRef& r, std::int64_t n) { return r.number < n; });
  return it != frames.end() && it->number == number ? &*it : nullptr;
}

const MatchLogReader::Impl::TickRef* MatchLogReader::Impl::find_tick(TeamColor team,
                                                                     std::int64_t frame) const {
  if (!playing(team)) return nullptr;
  const auto& v = ticks[static_cast<int>(team)];
  auto it = std::lower_bound(v.begin(), v.end(), frame,
                             [](const TickRef& r, std::int64_t f) { return r.frame < f; });
  return it != v.end() && it->frame == frame ? &*it : nullptr;
}

// ---------------------------------------------------------------------------------------------

MatchLogReader MatchLogReader::open(const std::string& path, const ReadWindow& window) {
  // Only a regular file is a log: SQLite would block for ever opening a FIFO, and says "disk I/O
  // error" of a directory.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw std::runtime_error(path + ": no such file");
  if (std::filesystem::is_directory(st))
    throw std::runtime_error(path + " is a directory, not a match log");
  if (!std::filesystem::is_regular_file(st))
    throw std::runtime_error(path +
                             " is not a regular file (a FIFO, device or socket is never read as a "
                             "match log)");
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
  // One read transaction, so that a log still being written is read as one snapshot: rows and
  // the chunk holding their blobs are committed together.
  try {
    d->db.exec("BEGIN");
  } catch (const SqliteError&) {
    // A file too damaged for that fails below, saying why.
  }
  d->load_meta();
  std::error_code size_error;
  const auto file_bytes = std::filesystem::file_size(path, size_error);
  if (!d->summary.empty() && (size_error || !as_long_as_its_header_says(path, file_bytes)))
    d->summary.clear();
  d->load_teams();
  d->load_small_tables();
  // The blobs of a whole match make most of the file: reserve for them once.
  if (!size_error && window.first_frame <= window.last_frame && window.first_frame <= kMaxKey / 4 &&
      window.last_frame >= -kMaxKey / 4)
    d->arena.reserve(static_cast<std::size_t>(std::min<std::uintmax_t>(file_bytes, 1u << 30)));
  d->load_frames_and_ticks(window);
  d->find_complete_range();
  // Everything is in memory now: letting the file go keeps a live writer's checkpoints free.
  d->db.close();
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

std::int64_t MatchLogReader::first_recorded_frame() const {
  const Impl& d = *impl_;
  std::optional<std::int64_t> v;
  if (!d.frames.empty()) v = d.frames.front().number;
  for (const auto& t : d.ticks)
    if (!t.empty()) v = std::min(v.value_or(t.front().frame), t.front().frame);
  return v.value_or(-1);
}

std::int64_t MatchLogReader::last_recorded_frame() const {
  const Impl& d = *impl_;
  std::optional<std::int64_t> v;
  if (!d.frames.empty()) v = d.frames.back().number;
  for (const auto& t : d.ticks)
    if (!t.empty()) v = std::max(v.value_or(t.back().frame), t.back().frame);
  return v.value_or(-2);
}

std::optional<Frame> MatchLogReader::frame(std::int64_t number) const {
  const Impl::FrameRef* r = impl_->find_frame(number);
  if (!r) return std::nullopt;
  return impl_->decode(*r);
}

std::optional<TickTrace> MatchLogReader::trace(TeamColor team, std::int64_t frame) const {
  const Impl::TickRef* r = impl_->find_tick(team, frame);
  if (!r) return std::nullopt;
  int missing = 0;
  return impl_->decode(*r, missing);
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
  if (!playing(team)) return {};
  return impl_->latency[static_cast<int>(team)];
}

void MatchLogReader::for_each_frame(const std::function<void(const Frame&)>& f) const {
  const Impl& d = *impl_;
  for (const auto& r : d.frames) {
    if (r.number > d.last) break;
    f(d.decode(r));
  }
}

void MatchLogReader::for_each_trace(TeamColor team,
                                    const std::function<void(const TickTrace&)>& f) const {
  const Impl& d = *impl_;
  if (!playing(team)) return;
  int missing = 0;
  for (const auto& r : d.ticks[static_cast<int>(team)]) {
    if (r.frame < d.first) continue;
    if (r.frame > d.last) break;
    f(d.decode(r, missing));
  }
}

bool MatchLogReader::traced(TeamColor team) const {
  return playing(team) && impl_->traced[static_cast<int>(team)];
}

std::int64_t MatchLogReader::trace_count(TeamColor team) const {
  if (!playing(team)) return 0;
  return static_cast<std::int64_t>(impl_->ticks[static_cast<int>(team)].size());
}

std::vector<std::string> MatchLogReader::damage() const {
  auto out = impl_->damage;
  if (impl_->damage_dropped)
    out.push_back("... and " + std::to_string(impl_->damage_dropped) + " more damage reports");
  return out;
}

const std::map<std::string, std::string>& MatchLogReader::final_values() const {
  return impl_->finals;
}

const std::string& MatchLogReader::recorded_summary() const {
  return impl_->summary;
}

std::string MatchLogReader::final_value(const std::string& key) const {
  auto it = impl_->finals.find(key);
  return it == impl_->finals.end() ? std::string() : it->second;
}

}  // namespace vsss::replay

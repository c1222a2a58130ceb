// The blob codec writes exactly the bytes of the logs already written: every frame and trace of a
// log, decoded and encoded again, gives back the stored blob byte for byte and the stored plain
// columns. Checked on a simulated match with vision noise, on a synthetic one full of awkward
// values, on the format 1.0 and 1.2 logs of earlier releases (tests/data/logs/), and on any logs
// named in VSSS_REENCODE_LOGS (colon separated): logs written by an older build, for instance.
// A format 2 log holds the same blobs in its chunks (replay/log_chunk.h), which are checked too.
#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>

#include "core/clock/clock.h"
#include "core/team/team_config.h"
#include "replay/log_chunk.h"
#include "replay/log_codec.h"
#include "replay/log_schema.h"
#include "replay/log_sqlite.h"
#include "sim/match_recording.h"
#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

using detail::Statement;

constexpr const char* kReleaseLog = "tests/data/logs/format_1_0.vsslog";
constexpr const char* kFormat12Log = "tests/data/logs/format_1_2.vsslog";

// The blobs of a log, by (chunk item kind, frame): from the rows' blob columns (format 1) or from
// the chunks, each of which must pass its checksum and decompress (format 2).
using Blobs = std::map<std::pair<int, std::int64_t>, std::string>;

Blobs blobs_of(const detail::Database& db, int format_major) {
  Blobs out;
  if (format_major < 2) {
    Statement f(db, "SELECT frame, robots FROM frames");
    while (f.step()) out[{0, f.int64(0)}] = std::string(f.blob(1));
    Statement t(db, "SELECT frame, team, trace FROM ticks");
    while (t.step()) out[{1 + static_cast<int>(t.int64(1)), t.int64(0)}] = std::string(t.blob(2));
    return out;
  }
  Statement c(db, "SELECT chunk, codec, xxh64, raw_bytes, data FROM chunks ORDER BY chunk");
  std::string raw;
  while (c.step()) {
    const auto items =
        detail::open_chunk(c.int64(0), c.int64(1), static_cast<std::uint64_t>(c.int64(2)),
                           c.int64(3), c.blob(4), raw, std::int64_t{1} << 30);
    for (const auto& item : items)
      out[{static_cast<int>(item.kind), item.frame}] = std::string(item.blob);
  }
  return out;
}

// A REAL column as the reader sees it: NULL reads NaN and is flagged.
double real_column(const Statement& s, int c, bool& null_flag) {
  if (!s.is_null(c)) return s.real(c);
  null_flag = true;
  return std::nan("");
}

// What SQLite keeps of a double the writer binds: NaN becomes NULL, -0.0 becomes 0.0.
void expect_column_keeps(const Statement& s, int c, double written, const std::string& what) {
  if (std::isnan(written)) {
    EXPECT_TRUE(s.is_null(c)) << what;
  } else {
    ASSERT_FALSE(s.is_null(c)) << what;
    EXPECT_EQ(s.real(c), written) << what;
  }
}

struct Counts {
  int frames = 0, ticks = 0;
};

void reencode_frames(const detail::Database& db, const Blobs& blobs, Counts& n) {
  Statement s(db,
              "SELECT frame, time_s, ball_seen, ball_x, ball_y, ball_has_velocity, ball_vx, "
              "ball_vy FROM frames ORDER BY frame");
  detail::BitWriter w;
  while (s.step()) {
    const std::int64_t number = s.int64(0);
    SCOPED_TRACE("frame " + std::to_string(number));
    detail::FrameColumns stored;
    stored.time_s = real_column(s, 1, stored.any_null);
    stored.ball_seen = s.int64(2) != 0;
    stored.ball_x = real_column(s, 3, stored.any_null);
    stored.ball_y = real_column(s, 4, stored.any_null);
    stored.ball_has_velocity = s.int64(5) != 0;
    stored.ball_vx = real_column(s, 6, stored.any_null);
    stored.ball_vy = real_column(s, 7, stored.any_null);
    const auto found = blobs.find({0, number});
    ASSERT_NE(found, blobs.end()) << "no blob";
    const std::string_view blob = found->second;

    const Frame f = detail::decode_frame(number, stored, blob);
    detail::FrameColumns cols;
    detail::encode_frame(f, cols, w);
    ASSERT_EQ(w.bytes(), blob);
    expect_column_keeps(s, 1, cols.time_s, "time_s");
    EXPECT_EQ(s.int64(2), cols.ball_seen);
    expect_column_keeps(s, 3, cols.ball_x, "ball_x");
    expect_column_keeps(s, 4, cols.ball_y, "ball_y");
    EXPECT_EQ(s.int64(5), cols.ball_has_velocity);
    expect_column_keeps(s, 6, cols.ball_vx, "ball_vx");
    expect_column_keeps(s, 7, cols.ball_vy, "ball_vy");
    ++n.frames;
  }
}

void reencode_ticks(const detail::Database& db, const Blobs& blobs, std::uint64_t match_seed,
                    Counts& n) {
  std::map<std::uint64_t, std::string> text_of;
  std::map<std::string, std::uint64_t> id_of;
  Statement strings(db, "SELECT id, text FROM strings");
  while (strings.step()) {
    const auto id = static_cast<std::uint64_t>(strings.int64(0));
    text_of[id] = strings.text(1);
    id_of[strings.text(1)] = id;
  }
  const detail::StringLookup lookup = [&](std::uint64_t id) -> const std::string* {
    const auto it = text_of.find(id);
    return it == text_of.end() ? nullptr : &it->second;
  };
  const detail::StringInterner intern = [&](const std::string& text) { return id_of.at(text); };

  Statement s(db,
              "SELECT id, frame, time_s, world_ns, coach_ns, total_ns, robot0, role0, robot1, "
              "role1, robot2, role2 FROM ticks ORDER BY id");
  detail::BitWriter w;
  while (s.step()) {
    SCOPED_TRACE("ticks row " + std::to_string(s.int64(0)));
    detail::TickColumns stored;
    stored.time_s = real_column(s, 2, stored.time_null);
    stored.world_ns = s.int64(3);
    stored.coach_ns = s.int64(4);
    stored.total_ns = s.int64(5);
    for (int i = 0; i < detail::kRobotColumnSlots; ++i) {
      auto& slot = stored.slots[i];
      slot.present = !s.is_null(6 + 2 * i);
      if (!slot.present) continue;
      slot.robot_id = s.int64(6 + 2 * i);
      slot.role = s.int64(7 + 2 * i);
    }
    const auto found = blobs.find({1 + static_cast<int>(s.int64(0) % 2), s.int64(1)});
    ASSERT_NE(found, blobs.end()) << "no blob";
    const std::string_view blob = found->second;

    int missing = 0;
    const TickTrace t = detail::decode_trace(s.int64(1), stored, blob, match_seed, lookup, missing);
    ASSERT_EQ(missing, 0);
    detail::TickColumns cols;
    detail::encode_trace(t, match_seed, intern, cols, w);
    ASSERT_EQ(w.bytes(), blob);
    expect_column_keeps(s, 2, cols.time_s, "time_s");
    EXPECT_EQ(s.int64(3), cols.world_ns);
    EXPECT_EQ(s.int64(4), cols.coach_ns);
    EXPECT_EQ(s.int64(5), cols.total_ns);
    for (int i = 0; i < detail::kRobotColumnSlots; ++i) {
      const auto& slot = cols.slots[i];
      EXPECT_EQ(s.is_null(6 + 2 * i), !slot.present) << "robot" << i;
      if (!slot.present) continue;
      EXPECT_EQ(s.int64(6 + 2 * i), slot.robot_id) << "robot" << i;
      EXPECT_EQ(s.int64(7 + 2 * i), slot.role) << "role" << i;
    }
    ++n.ticks;
  }
}

// Re-encodes every row of the log at `path`; returns how many of each it compared.
Counts reencode_log(const std::string& path) {
  SCOPED_TRACE(path);
  const detail::Database db(path, SQLITE_OPEN_READONLY);
  std::uint64_t match_seed = 0;
  Statement seed(db, "SELECT value FROM meta WHERE key = 'match_seed'");
  if (seed.step()) match_seed = std::stoull(seed.text(0));
  Statement major(db, "SELECT value FROM meta WHERE key = 'format_major'");
  const int format_major = major.step() ? std::stoi(major.text(0)) : 0;
  const Blobs blobs = blobs_of(db, format_major);
  Counts n;
  reencode_frames(db, blobs, n);
  reencode_ticks(db, blobs, match_seed, n);
  EXPECT_EQ(static_cast<std::size_t>(n.frames + n.ticks), blobs.size()) << "blobs without a row";
  std::cout << path << ": " << n.frames << " frame blobs and " << n.ticks
            << " trace blobs re-encoded byte for byte\n";
  return n;
}

TEST(MatchLogReencode, SimulatedMatchWithNoise) {
  TempDir dir;
  const std::string path = dir.file("simulated.vsslog");
  sim::MatchSettings s;
  s.seed = 11;
  s.duration_s = 10.0;
  s.yellow = s.blue = TeamKind::strategy();
  s.yellow_config = std::make_shared<const TeamConfig>(load_team_config("config", s.field));
  s.blue_config = s.yellow_config;
  s.noise = {.position_sigma_m = 0.002,
             .angle_sigma_rad = 0.02,
             .drop_probability = 0.02,
             .latency_frames = 2};
  SteadyClock clock;
  const auto summary = sim::record_match(s, sim::match_metadata(s), path, clock);
  const Counts n = reencode_log(path);
  EXPECT_EQ(n.frames, summary.frames);
  EXPECT_EQ(n.ticks, 2 * summary.frames);
}

TEST(MatchLogReencode, SyntheticMatchWithEdgeCases) {
  TempDir dir;
  const std::string path = dir.file("synthetic.vsslog");
  write_synthetic_match(path, 1200, {.seed = 21, .robots_per_team = 5, .edge_cases = true});
  const Counts n = reencode_log(path);
  EXPECT_EQ(n.frames, 1200);
  EXPECT_EQ(n.ticks, 2400);
}

// Bytes the previous release wrote (format 1.0, 30 s of vsss against chaser).
TEST(MatchLogReencode, TheReleaseLog) {
  ASSERT_TRUE(std::filesystem::exists(kReleaseLog)) << kReleaseLog << " is missing";
  const Counts n = reencode_log(kReleaseLog);
  EXPECT_EQ(n.frames, 1800);
  EXPECT_EQ(n.ticks, 1800);
}

// Bytes the last release of format 1 wrote (format 1.2, 12 s of vsss against vsss).
TEST(MatchLogReencode, TheFormat12ReleaseLog) {
  ASSERT_TRUE(std::filesystem::exists(kFormat12Log)) << kFormat12Log << " is missing";
  const Counts n = reencode_log(kFormat12Log);
  EXPECT_EQ(n.frames, 720);
  EXPECT_EQ(n.ticks, 1440);
}

TEST(MatchLogReencode, LogsNamedInTheEnvironment) {
  const char* list = std::getenv("VSSS_REENCODE_LOGS");
  if (!list || !*list) GTEST_SKIP() << "VSSS_REENCODE_LOGS names no logs";
  std::stringstream paths(list);
  for (std::string path; std::getline(paths, path, ':');)
    if (!path.empty()) {
      const Counts n = reencode_log(path);
      EXPECT_GT(n.frames, 0) << path;
    }
}

}  // namespace
}  // namespace vsss::replay::test

// Metadata, configuration files and the format version: what the writer records about a match,
// and what the reader refuses.
#include <sqlite3.h>

#include <limits>

#include "core/geometry/field_geometry.h"
#include "core/version.h"
#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

MatchMetadata sample_metadata() {
  MatchMetadata m;
  m.software_version = "9.8.7";
  m.software_commit = "0123456789abcdef";
  m.created_utc = "2024-05-01T12:34:56Z";
  m.match_seed = std::numeric_limits<std::uint64_t>::max();
  m.source = "live";
  m.field = FieldGeometry::division_a();
  m.field.goal_width_m = 0.1 + 0.2;  // not a short decimal: must survive as the same double
  TeamInfo blue{TeamColor::Blue, "Blue Team", TeamKind::strategy(), false, {}};
  blue.config_files["trees/main.xml"] =
      "<root BTCPP_format=\"4\">\n  <!-- é, ü, 中文 -->\n</root>\n";
  blue.config_files["positioning/assistant.txt"] = std::string(20000, 'x') + "\n";
  blue.config_files["empty.txt"] = "";
  TeamInfo yellow{TeamColor::Yellow,
                  "Chaser",
                  TeamKind::of(TeamKind::Id::Chaser),
                  true,
                  {{"params.json", "{\"speed\": 1}"}}};
  yellow.swaps_sides_at_half = true;
  m.teams = {blue, yellow};
  m.extra["frame_rate_hz"] = "60";
  m.extra["note"] = "quote ' and \" and newline\n";
  return m;
}

TEST(MatchLogMetadata, RoundTripIncludingConfigFilesAndField) {
  TempDir dir;
  const std::string path = dir.file("meta.vsslog");
  const MatchMetadata m = sample_metadata();
  {
    MatchLogWriter writer(path, m);
    writer.set_final("score", "2-1");
    writer.set_final("score", "3-1");  // the later value wins
  }
  const auto reader = MatchLogReader::open(path);
  const MatchMetadata& got = reader.metadata();
  EXPECT_EQ(got.format_major, kLogFormatMajor);
  EXPECT_EQ(got.format_minor, kLogFormatMinor);
  EXPECT_EQ(got.software_version, m.software_version);
  EXPECT_EQ(got.software_commit, m.software_commit);
  EXPECT_EQ(got.created_utc, m.created_utc);
  EXPECT_EQ(got.match_seed, m.match_seed);
  EXPECT_EQ(got.source, m.source);
  EXPECT_EQ(field_geometry_to_json(got.field), field_geometry_to_json(m.field));
  EXPECT_EQ(bits(got.field.goal_width_m), bits(m.field.goal_width_m));
  EXPECT_EQ(got.teams, m.teams);
  EXPECT_EQ(got.extra, m.extra);
  EXPECT_EQ(reader.final_value("score"), "3-1");
  EXPECT_EQ(reader.frame_count(), 0);
  EXPECT_EQ(reader.last_frame(), -1);
  EXPECT_TRUE(reader.damage().empty());
}

TEST(MatchLogMetadata, WriterFillsVersionAndDate) {
  TempDir dir;
  const std::string path = dir.file("defaults.vsslog");
  { MatchLogWriter writer(path, {}); }
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.metadata().software_version, software_version());
  EXPECT_EQ(reader.metadata().software_commit, software_commit());
  EXPECT_EQ(reader.metadata().created_utc.size(), std::string("2024-05-01T12:34:56Z").size());
}

void set_meta(const std::string& path, const std::string& key, const std::string& value) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const std::string sql = "UPDATE meta SET value = '" + value + "' WHERE key = '" + key + "'";
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

std::string open_error(const std::string& path) {
  try {
    MatchLogReader::open(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MatchLogVersion, NewerMajorIsRefusedWithAClearMessage) {
  TempDir dir;
  const std::string path = dir.file("future.vsslog");
  write_synthetic_match(path, 10);
  set_meta(path, "format_major", "3");
  const std::string error = open_error(path);
  EXPECT_NE(error.find("log format 3.x is newer than this program reads (" +
                       std::to_string(kLogFormatMajor) + ".x)"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST(MatchLogVersion, NewerMinorIsRead) {
  TempDir dir;
  const std::string path = dir.file("minor.vsslog");
  write_synthetic_match(path, 10);
  set_meta(path, "format_minor", "9");
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.metadata().format_minor, 9);
  EXPECT_EQ(reader.last_frame(), 9);
}

TEST(MatchLogSides, TheTeamsRowRecordsTheChangeOfEnds) {
  TempDir dir;
  const std::string path = dir.file("sides.vsslog");
  { MatchLogWriter writer(path, sample_metadata()); }
  const auto reader = MatchLogReader::open(path);
  const TeamInfo* yellow = nullptr;
  for (const TeamInfo& t : reader.metadata().teams)
    if (t.color == TeamColor::Yellow) yellow = &t;
  ASSERT_NE(yellow, nullptr);
  EXPECT_TRUE(yellow->defends_positive_x);
  EXPECT_TRUE(yellow->swaps_sides_at_half);
  EXPECT_TRUE(yellow->defends_positive_x_in(Half::First));
  EXPECT_FALSE(yellow->defends_positive_x_in(Half::Second));
  EXPECT_TRUE(reader.damage().empty());
}

// A log of format 1.1 has the side but no swaps_sides_at_half column: its match was played on
// one side throughout, and reads so.
TEST(MatchLogSides, AFormat11LogReadsAsNoSwap) {
  TempDir dir;
  const std::string path = dir.file("format_1_1.vsslog");
  { MatchLogWriter writer(path, sample_metadata()); }
  // Made a format 1.1 file: the blob columns back, no chunks, no swap column.
  sql(path, "ALTER TABLE teams DROP COLUMN swaps_sides_at_half");
  sql(path, "ALTER TABLE frames ADD COLUMN robots BLOB");
  sql(path, "ALTER TABLE ticks ADD COLUMN trace BLOB");
  sql(path, "DROP TABLE chunks");
  set_meta(path, "format_major", "1");
  set_meta(path, "format_minor", "1");
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.metadata().format_minor, 1);
  EXPECT_TRUE(reader.damage().empty()) << reader.damage().front();
  ASSERT_EQ(reader.metadata().teams.size(), 2u);
  for (const TeamInfo& t : reader.metadata().teams) {
    EXPECT_FALSE(t.swaps_sides_at_half) << to_string(t.color);
    EXPECT_EQ(t.defends_positive_x, t.color == TeamColor::Yellow) << to_string(t.color);
  }
}

// Format 1.2 reads the column: a value other than 0 or 1 is damage, named.
TEST(MatchLogSides, ABadSwapFlagIsDamage) {
  TempDir dir;
  const std::string path = dir.file("bad.vsslog");
  { MatchLogWriter writer(path, sample_metadata()); }
  sql(path, "UPDATE teams SET swaps_sides_at_half = 7 WHERE team = 1");
  const auto reader = MatchLogReader::open(path);
  ASSERT_FALSE(reader.damage().empty());
  EXPECT_NE(reader.damage().front().find("swaps_sides_at_half 7"), std::string::npos)
      << reader.damage().front();
}

TEST(MatchLogVersion, NotALogIsRefused) {
  TempDir dir;
  const std::string text = dir.file("notes.vsslog");
  std::ofstream(text) << "this is not a database, just some text that is long enough to matter\n";
  EXPECT_NE(open_error(text).find("not a match log"), std::string::npos) << open_error(text);

  const std::string empty = dir.file("empty.vsslog");
  std::ofstream(empty).flush();
  EXPECT_NE(open_error(empty).find("not a match log"), std::string::npos) << open_error(empty);

  const std::string other = dir.file("other.sqlite");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_NE(open_error(other).find("not a match log"), std::string::npos) << open_error(other);

  const std::string missing = dir.file("missing.vsslog");
  EXPECT_NE(open_error(missing).find(missing), std::string::npos) << open_error(missing);
  EXPECT_FALSE(std::filesystem::exists(missing));  // looking does not create it
}

}  // namespace
}  // namespace vsss::replay::test

// Where the writer puts a log (replay/match_log_writer.h, platform/output_path.h): never over
// an existing log unless told to replace it, never over anything but a regular file; a new log
// is PATH.partial until closed, so that PATH holds an old log or a complete new one, never a log
// cut short; a run that fails keeps what it wrote there; a live log is at PATH from the start.
#include <gmock/gmock.h>
#include <sys/stat.h>

#include <fstream>
#include <iterator>

#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void write_frames(MatchLogWriter& w, SyntheticMatch& match, int frames) {
  for (int i = 0; i < frames; ++i) {
    w.add_frame(match.next_frame());
    for (auto team : {TeamColor::Blue, TeamColor::Yellow}) w.add_trace(team, match.trace(team));
  }
}

LogWriterOptions replacing() {
  LogWriterOptions o;
  o.option = "--out";
  o.replace = true;
  return o;
}

TEST(MatchLogOutput, ExistingLogIsRefusedAndSurvivesByteForByte) {
  TempDir dir;
  const std::string path = dir.file("a.vsslog");
  write_synthetic_match(path, 30, {.seed = 1});
  const std::string before = file_bytes(path);
  LogWriterOptions o;
  o.option = "--out";
  try {
    MatchLogWriter w(path, {}, o);
    ADD_FAILURE() << "an existing log was opened for writing";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + path + ": exists; use --force to replace it");
  }
  EXPECT_EQ(file_bytes(path), before);
  EXPECT_FALSE(fs::exists(path + ".partial"));
  o.readable_while_recording = true;
  EXPECT_THROW(MatchLogWriter(path, {}, o), std::runtime_error);
  EXPECT_EQ(file_bytes(path), before);
}

TEST(MatchLogOutput, ReplacedOnlyWhenTheNewLogIsComplete) {
  TempDir dir;
  const std::string path = dir.file("a.vsslog");
  write_synthetic_match(path, 30, {.seed = 1});
  const std::string before = file_bytes(path);
  SyntheticMatch match({.seed = 2});
  MatchLogWriter w(path, match.metadata(), replacing());
  EXPECT_EQ(w.file_path(), path + ".partial");
  write_frames(w, match, 40);
  EXPECT_EQ(file_bytes(path), before);  // still the old log while the new one is written
  w.close();
  EXPECT_EQ(w.file_path(), path);
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fs::exists(path + ".partial-wal"));
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.metadata().match_seed, match.metadata().match_seed);
  EXPECT_EQ(reader.frame_count(), 40);
}

TEST(MatchLogOutput, ARunThatFailsKeepsItsPartialLogAndTheOldOne) {
  TempDir dir;
  const std::string path = dir.file("a.vsslog");
  write_synthetic_match(path, 30, {.seed = 1});
  const std::string before = file_bytes(path);
  SyntheticMatch match({.seed = 2});
  try {
    MatchLogWriter w(path, match.metadata(), replacing());
    write_frames(w, match, 40);
    throw std::runtime_error("the match failed");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the match failed");
  }
  EXPECT_EQ(file_bytes(path), before);
  const auto partial = MatchLogReader::open(path + ".partial");
  EXPECT_EQ(partial.frame_count(), 40);
  // A next run is told about it, and replaces it only when told to.
  fs::remove(path);
  try {
    MatchLogWriter w(dir.file("a.vsslog"), {}, LogWriterOptions{"--out", false, false});
    ADD_FAILURE() << "the partial log of the failed run was replaced";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--out " + path + ": " + path + ".partial exists"));
  }
}

TEST(MatchLogOutput, DirectoryAndFifoAreRefusedEvenWhenReplacing) {
  TempDir dir;
  const std::string d = dir.file("d.vsslog"), fifo = dir.file("f.vsslog");
  fs::create_directory(d);
  std::ofstream(d + "/inside") << "kept";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (bool live : {false, true}) {
    LogWriterOptions o = replacing();
    o.readable_while_recording = live;
    try {
      MatchLogWriter w(d, {}, o);
      ADD_FAILURE() << "wrote over a directory";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("--out " + d + ": is a directory"));
    }
    try {
      MatchLogWriter w(fifo, {}, o);
      ADD_FAILURE() << "wrote over a FIFO";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("--out " + fifo + ": is a FIFO"));
    }
  }
  EXPECT_EQ(file_bytes(d + "/inside"), "kept");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_FALSE(fs::exists(d + ".partial"));
  EXPECT_FALSE(fs::exists(fifo + ".partial"));
}

TEST(MatchLogOutput, EmptyPathIsAnError) {
  LogWriterOptions o;
  o.option = "--out";
  try {
    MatchLogWriter w("", {}, o);
    ADD_FAILURE() << "an empty path was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "--out: the path is empty");
  }
}

TEST(MatchLogOutput, ALiveLogIsAtItsNameFromTheStart) {
  TempDir dir;
  const std::string path = dir.file("live.vsslog");
  SyntheticMatch match({.seed = 4});
  LogWriterOptions o;
  o.readable_while_recording = true;
  MatchLogWriter w(path, match.metadata(), o);
  EXPECT_EQ(w.file_path(), path);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  write_frames(w, match, 10);
  w.close();
  EXPECT_EQ(MatchLogReader::open(path).frame_count(), 10);
}

// A stale journal beside the path (a log killed mid-recording was there) would be applied by
// SQLite to the new file: it is refused like the log, and replaced with it.
TEST(MatchLogOutput, AnOldJournalGoesWithTheLogItBelongedTo) {
  TempDir dir;
  const std::string path = dir.file("a.vsslog");
  std::ofstream(path + "-wal") << "an old journal";
  EXPECT_THROW(MatchLogWriter(path, {}, LogWriterOptions{"--out", false, false}),
               std::runtime_error);
  EXPECT_EQ(file_bytes(path + "-wal"), "an old journal");
  {
    SyntheticMatch match({.seed = 4});
    MatchLogWriter w(path, match.metadata(), replacing());
    write_frames(w, match, 5);
  }
  EXPECT_FALSE(fs::exists(path + "-wal"));
  EXPECT_EQ(MatchLogReader::open(path).frame_count(), 5);
}

}  // namespace
}  // namespace vsss::replay::test

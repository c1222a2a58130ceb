// A recording killed mid-match (SIGKILL, or an exit that never closes the writer) opens
// afterwards with every frame up to its last commit, a fraction of a second before the kill (the
// chunk being filled is committed as it grows: docs/log-format.md, "Writing, and what survives a
// crash"), exactly as written:
// as PATH.partial, the log that was at PATH untouched, for a simulated match; at PATH for a live
// one, written there from the start so that a reader may open a recording in progress.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

constexpr int kFramesBeforeKill = 300;  // 5 s of match time
constexpr double kFrameRateHz = 60.0;
// Twice real time: quick, yet the writer keeps up as it does in live play.
constexpr double kPlaybackSpeed = 2.0;

enum class Death { Sigkill, ExitWithoutClose };
enum class Recording { Simulated, Live };

// In the child: records the synthetic match, paced, and dies right after handing over the
// traces of frame kFramesBeforeKill - 1, without closing the writer. A log already at `path`
// is to be replaced.
[[noreturn]] void record_and_die(const std::string& path, Death death, Recording recording) {
  SyntheticMatch match({.seed = 21});
  LogWriterOptions options;
  options.replace = true;
  options.readable_while_recording = recording == Recording::Live;
  MatchLogWriter* writer = new MatchLogWriter(path, match.metadata(), options);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFramesBeforeKill; ++i) {
    std::this_thread::sleep_until(
        start + std::chrono::duration<double>(i / (kFrameRateHz * kPlaybackSpeed)));
    writer->add_frame(match.next_frame());
    writer->add_trace(TeamColor::Blue, match.trace(TeamColor::Blue));
    writer->add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
  }
  if (death == Death::Sigkill) raise(SIGKILL);
  _exit(0);
}

std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void check_killed_recording(Death death, Recording recording) {
  TempDir dir;
  const std::string path = dir.file("killed.vsslog");
  // The log of an earlier match at the path, which a simulated recording replaces only once
  // complete (a live one, written in place, replaces it when it starts).
  write_synthetic_match(path, 10, {.seed = 3});
  const std::string old_log = file_bytes(path);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) record_and_die(path, death, recording);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  if (death == Death::Sigkill) {
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_EQ(WTERMSIG(status), SIGKILL);
  } else {
    ASSERT_TRUE(WIFEXITED(status));
  }

  std::string killed = path;
  if (recording == Recording::Simulated) {
    EXPECT_EQ(file_bytes(path), old_log) << "the old log was touched";
    killed = path + ".partial";
    ASSERT_TRUE(std::filesystem::exists(killed));
  }
  const auto reader = MatchLogReader::open(killed);
  // T is the match time of the last frame handed over; everything up to T - 0.2 s must be there.
  const double t_kill = (kFramesBeforeKill - 1) / kFrameRateHz;
  // The chunk being filled is committed as it grows, whole frames at a time (10 ms of wall time
  // and the writer's 10 ms poll): at twice real time a tenth of a second of wall time is 12
  // frames, and more than the 250 ms after which a chunk would end were it not committed open.
  const auto must_have = static_cast<std::int64_t>((t_kill - 0.2) * kFrameRateHz);
  EXPECT_GE(reader.last_frame(), must_have);
  EXPECT_LT(reader.last_frame(), kFramesBeforeKill);
  EXPECT_EQ(reader.first_frame(), 0);
  EXPECT_EQ(reader.frame_count(), reader.last_frame() + 1);
  EXPECT_EQ(reader.metadata().match_seed, 21u);

  // Exactly what the child recorded: the same seed gives the same match.
  SyntheticMatch match({.seed = 21});
  for (std::int64_t i = 0; i <= reader.last_frame(); ++i) {
    const Frame f = match.next_frame();
    const TickTrace blue = match.trace(TeamColor::Blue);
    const TickTrace yellow = match.trace(TeamColor::Yellow);
    const auto got = reader.frame(i);
    ASSERT_TRUE(got);
    EXPECT_EQ(*got, f);
    const auto got_blue = reader.trace(TeamColor::Blue, i);
    const auto got_yellow = reader.trace(TeamColor::Yellow, i);
    ASSERT_TRUE(got_blue && got_yellow);
    expect_same_trace(blue, *got_blue);
    expect_same_trace(yellow, *got_yellow);
  }
  EXPECT_TRUE(reader.damage().empty()) << reader.damage().front();
}

TEST(MatchLogKilled, SigkillKeepsAllButTheLastFramesInThePartialFile) {
  check_killed_recording(Death::Sigkill, Recording::Simulated);
}

TEST(MatchLogKilled, ExitWithoutCloseKeepsAllButTheLastFramesInThePartialFile) {
  check_killed_recording(Death::ExitWithoutClose, Recording::Simulated);
}

TEST(MatchLogKilled, SigkillOfALiveRecordingKeepsAllButTheLastFrames) {
  check_killed_recording(Death::Sigkill, Recording::Live);
}

// A reader opening the file during a live recording (WAL mode) sees every frame committed so
// far: after a pause in the stream, all of them, the last frame's traces included.
TEST(MatchLogLive, ReaderDuringRecordingSeesCommittedFrames) {
  TempDir dir;
  const std::string path = dir.file("live.vsslog");
  SyntheticMatch match({.seed = 8});
  LogWriterOptions options;
  options.readable_while_recording = true;
  MatchLogWriter writer(path, match.metadata(), options);
  EXPECT_EQ(writer.file_path(), path);
  for (int i = 0; i < 100; ++i) {
    writer.add_frame(match.next_frame());
    writer.add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
    writer.add_trace(TeamColor::Blue, match.trace(TeamColor::Blue));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  {
    const auto reader = MatchLogReader::open(path);
    EXPECT_EQ(reader.last_frame(), 99);
    EXPECT_EQ(reader.frame_count(), 100);
    EXPECT_TRUE(reader.damage().empty());
  }
  writer.add_frame(match.next_frame());
  writer.close();  // the reader has let the file go: the WAL folds back into it
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
  EXPECT_TRUE(MatchLogReader::open(path).frame(100));
}

// `vsss view --follow` in another process keeps the live log open while the recording ends, and
// polls it: closing the writer is no error (it was "database is locked", when leaving WAL mode),
// and the log file holds every frame, its WAL folded in even though it stays in WAL mode.
TEST(MatchLogLive, AReaderStillFollowingWhenTheRecordingEndsIsNoError) {
  TempDir dir;
  const std::string path = dir.file("followed.vsslog");
  SyntheticMatch match({.seed = 9});
  LogWriterOptions options;
  options.readable_while_recording = true;
  MatchLogWriter writer(path, match.metadata(), options);
  for (int i = 0; i < 120; ++i) {
    writer.add_frame(match.next_frame());
    writer.add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::optional<MatchLogReader> held = MatchLogReader::open(path);  // as the viewer's base
  std::atomic<bool> done{false};
  // Reading the log again and again, as a viewer polls it: almost always in a read.
  std::thread poller([&] {
    while (!done) {
      try {
        MatchLogReader::open(path);
      } catch (const std::exception&) {
      }
    }
  });
  for (int i = 0; i < 30; ++i) {
    writer.add_frame(match.next_frame());
    writer.add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
  }
  EXPECT_NO_THROW(writer.close());
  done = true;
  poller.join();
  // With the viewer still there, and after it has gone: the file alone has all 150 frames.
  EXPECT_EQ(MatchLogReader::open(path).frame_count(), 150);
  held.reset();
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.frame_count(), 150);
  EXPECT_TRUE(reader.damage().empty());
}

// A chunk that fills at the camera's pace is committed as it grows, so that a reader sees a frame
// at once, not when its chunk of a second is full; and it goes on filling the same chunk (its row
// replaced), not a new one per commit.
TEST(MatchLogLive, TheChunkBeingFilledIsCommittedAsItGrows) {
  TempDir dir;
  const std::string path = dir.file("open-chunk.vsslog");
  SyntheticMatch match({.seed = 5});
  LogWriterOptions options;
  options.readable_while_recording = true;
  MatchLogWriter writer(path, match.metadata(), options);
  const auto hand_over = [&](int frames) {
    for (int i = 0; i < frames; ++i) {
      writer.add_frame(match.next_frame());
      writer.add_trace(TeamColor::Blue, match.trace(TeamColor::Blue));
      writer.add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
      std::this_thread::sleep_for(std::chrono::milliseconds(17));
    }
  };
  hand_over(10);
  // No more frames come: the ten are committed (waiting up to 10 s for a starved writer).
  std::vector<std::string> chunks;
  for (int i = 0; i < 1000; ++i) {
    chunks = sql_rows(path, "SELECT chunk, first_frame, last_frame FROM chunks");
    if (!chunks.empty() && chunks.back() == "0,0,9") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(chunks, std::vector<std::string>{"0,0,9"});
  {
    const auto reader = MatchLogReader::open(path);
    EXPECT_EQ(reader.last_frame(), 9);
    EXPECT_TRUE(reader.trace(TeamColor::Blue, 9) && reader.trace(TeamColor::Yellow, 9));
    EXPECT_TRUE(reader.damage().empty()) << reader.damage().front();
  }
  hand_over(10);
  writer.close();
  EXPECT_EQ(sql_rows(path, "SELECT chunk, first_frame, last_frame FROM chunks"),
            std::vector<std::string>{"0,0,19"});
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.frame_count(), 20);
  EXPECT_TRUE(reader.damage().empty());
}

// The viewer follows a live log by opening it again and again: every time, the reader sees whole
// chunks only (each committed with its rows), no damage, and frames that only ever grow, each
// exactly as written.
TEST(MatchLogLive, AReaderPollingAGrowingLogSeesWholeChunksAndNoDamage) {
  TempDir dir;
  const std::string path = dir.file("growing.vsslog");
  constexpr int kFrames = 360;
  std::vector<Frame> frames;
  std::vector<TickTrace> blue;
  {
    SyntheticMatch match({.seed = 12});
    for (int i = 0; i < kFrames; ++i) {
      frames.push_back(match.next_frame());
      blue.push_back(match.trace(TeamColor::Blue));
    }
  }
  SyntheticMatch match({.seed = 12});
  LogWriterOptions options;
  options.readable_while_recording = true;
  MatchLogWriter writer(path, match.metadata(), options);
  std::atomic<bool> done{false};
  std::thread recorder([&] {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kFrames; ++i) {
      // Four times real time.
      std::this_thread::sleep_until(start + std::chrono::duration<double>(i / 240.0));
      writer.add_frame(frames[i]);
      writer.add_trace(TeamColor::Blue, blue[i]);
    }
    done = true;
  });
  std::int64_t seen = -1;
  int polls = 0;
  while (!done) {
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    const auto reader = MatchLogReader::open(path);
    ++polls;
    ASSERT_TRUE(reader.damage().empty()) << reader.damage().front();
    ASSERT_GE(reader.last_frame(), seen);
    seen = reader.last_frame();
    if (seen < 0) continue;
    EXPECT_EQ(reader.frame_count(), seen + 1);
    for (std::int64_t i = 0; i <= seen; i += 7) {
      const auto f = reader.frame(i);
      ASSERT_TRUE(f) << i;
      EXPECT_EQ(*f, frames[i]);
      const auto t = reader.trace(TeamColor::Blue, i);
      ASSERT_TRUE(t) << i;
      expect_same_trace(blue[i], *t);
    }
  }
  recorder.join();
  writer.close();
  EXPECT_GE(polls, 10);
  EXPECT_GE(seen, 0) << "the reader never saw a chunk during the recording";
  EXPECT_EQ(MatchLogReader::open(path).last_frame(), kFrames - 1);
}

}  // namespace
}  // namespace vsss::replay::test

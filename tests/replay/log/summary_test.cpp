// `vsss replay info` of a format 2 log reads the summary the writer stored at close instead of
// every chunk (summarize_log_file): it must say exactly what a scan of the whole log says, and a
// log without a trustworthy summary (cut short, killed before closing) must be scanned instead.
#include <chrono>
#include <thread>

#include "replay/log_summary.h"
#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

std::string scanned(const std::string& path) {
  return log_summary_json(summarize_log(MatchLogReader::open(path)));
}

TEST(MatchLogSummary, TheStoredSummarySaysWhatAScanSays) {
  TempDir dir;
  const std::string path = dir.file("match.vsslog");
  write_synthetic_match(path, 500, {.seed = 4});
  EXPECT_FALSE(MatchLogReader::open(path).recorded_summary().empty());
  const LogSummary quick = summarize_log_file(path);
  EXPECT_EQ(log_summary_json(quick), scanned(path));
  EXPECT_EQ(quick.frames, 500);
  EXPECT_GT(quick.traces.at(TeamColor::Blue).rrt_calls, 0);
}

// Another budget than the one the writer counted against: the summary cannot say, a scan does.
TEST(MatchLogSummary, AnotherBudgetIsCountedByAScan) {
  TempDir dir;
  const std::string path = dir.file("match.vsslog");
  write_synthetic_match(path, 200, {.seed = 4});
  const LogSummary s = summarize_log_file(path, 1000);
  EXPECT_EQ(log_summary_json(s), log_summary_json(summarize_log(MatchLogReader::open(path), 1000)));
}

// Cut after it was closed, the file still holds the summary in its first pages: the header's
// page count shows it is short, and the log is scanned.
TEST(MatchLogSummary, ALogCutShortIsScanned) {
  TempDir dir;
  const std::string path = dir.file("match.vsslog");
  write_synthetic_match(path, 1500, {.seed = 4});
  std::filesystem::resize_file(path, file_size(path) / 2);
  const auto reader = MatchLogReader::open(path);
  EXPECT_TRUE(reader.recorded_summary().empty());
  EXPECT_LT(reader.last_frame(), 1499);
  EXPECT_EQ(log_summary_json(summarize_log_file(path)), scanned(path));
}

// Never closed: no summary was written.
TEST(MatchLogSummary, ALogNeverClosedHasNoSummary) {
  TempDir dir;
  const std::string path = dir.file("live.vsslog");
  SyntheticMatch match({.seed = 2});
  LogWriterOptions options;
  options.readable_while_recording = true;
  MatchLogWriter writer(path, match.metadata(), options);
  for (int i = 0; i < 130; ++i) {
    writer.add_frame(match.next_frame());
    writer.add_trace(TeamColor::Blue, match.trace(TeamColor::Blue));
    writer.add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const auto reader = MatchLogReader::open(path);
  EXPECT_TRUE(reader.recorded_summary().empty());
  // The frames after the last whole chunk were written as a short chunk when frames stopped.
  EXPECT_EQ(reader.last_frame(), 129);
  EXPECT_EQ(log_summary_json(summarize_log_file(path)), scanned(path));
  writer.close();
  EXPECT_FALSE(MatchLogReader::open(path).recorded_summary().empty());
}

}  // namespace
}  // namespace vsss::replay::test

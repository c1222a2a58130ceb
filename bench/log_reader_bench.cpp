// The match log's reader: opening a log (which decodes every row once to find the damage), and
// reading every frame and trace back, as verify and the reports do.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "replay/match_log_reader.h"
#include "replay/match_log_synthetic.h"
#include "replay/match_log_writer.h"

namespace {

using namespace vsss;
using namespace vsss::replay;

constexpr int kFrames = 3600;  // a minute of play

// A synthetic minute written once, removed at exit.
const std::string& minute_log() {
  struct Log {
    std::string path = (std::filesystem::temp_directory_path() /
                        ("vsss-log-reader-bench-" + std::to_string(getpid()) + ".vsslog"))
                           .string();
    Log() {
      SyntheticMatch match({.seed = 5});
      MatchLogWriter writer(path, match.metadata());
      for (int i = 0; i < kFrames; ++i) {
        writer.add_frame(match.next_frame());
        for (auto team : {TeamColor::Blue, TeamColor::Yellow})
          writer.add_trace(team, match.trace(team));
      }
      writer.close();
    }
    ~Log() { std::filesystem::remove(path); }
  };
  static const Log log;
  return log.path;
}

void BM_OpenLog(benchmark::State& state) {
  const std::string& path = minute_log();
  for (auto _ : state) benchmark::DoNotOptimize(MatchLogReader::open(path).last_frame());
}
BENCHMARK(BM_OpenLog)->Unit(benchmark::kMillisecond);

// What `vsss view --follow` does at every poll that finds new frames (view/followed_log.cpp):
// the frames after its loaded base read again, here the last Arg frames of the minute.
void BM_OpenTail(benchmark::State& state) {
  const std::string& path = minute_log();
  const ReadWindow window{kFrames - state.range(0)};
  for (auto _ : state) benchmark::DoNotOptimize(MatchLogReader::open(path, window).last_frame());
}
BENCHMARK(BM_OpenTail)->Arg(1)->Arg(60)->Arg(600)->Unit(benchmark::kMillisecond);

void BM_ReadEveryFrameAndTrace(benchmark::State& state) {
  const auto reader = MatchLogReader::open(minute_log());
  for (auto _ : state) {
    std::size_t robots = 0;
    reader.for_each_frame([&](const Frame& f) { robots += f.blue.size(); });
    for (auto team : {TeamColor::Blue, TeamColor::Yellow})
      reader.for_each_trace(team, [&](const TickTrace& t) { robots += t.robots.size(); });
    benchmark::DoNotOptimize(robots);
  }
}
BENCHMARK(BM_ReadEveryFrameAndTrace)->Unit(benchmark::kMillisecond);

}  // namespace

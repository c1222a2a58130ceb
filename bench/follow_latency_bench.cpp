// `vsss view --follow` on a live recording (docs/viewer.md): from a frame handed to the match
// log's writer at the camera's pace until the viewer's followed log has it (what /api/wait
// answers with), median, p99 and worst over 5 s of play. The page's own part (fetching the frame
// and drawing it) is measured in the browser by tests/viewer/measure.mjs.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench/percentile.h"
#include "replay/match_log_synthetic.h"
#include "replay/match_log_writer.h"
#include "view/followed_log.h"

namespace {

using namespace vsss;
using namespace vsss::replay;
using Clock = std::chrono::steady_clock;

constexpr int kWarmFrames = 60;  // handed over at once, before the viewer opens the log
constexpr int kPacedFrames = 300;
constexpr double kFrameRateHz = 60.0;

void BM_FollowLatency(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vsss-follow-bench-" + std::to_string(getpid()) + ".vsslog"))
                               .string();
  std::vector<double> ms;
  for (auto _ : state) {
    std::filesystem::remove(path);
    SyntheticMatch match({.seed = 4});
    LogWriterOptions options;
    options.readable_while_recording = true;  // as `vsss live --record` writes
    MatchLogWriter writer(path, match.metadata(), options);
    const auto hand_over = [&] {
      writer.add_frame(match.next_frame());
      writer.add_trace(TeamColor::Yellow, match.trace(TeamColor::Yellow));
    };
    for (int i = 0; i < kWarmFrames; ++i) hand_over();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::vector<Clock::time_point> handed(kWarmFrames + kPacedFrames), seen(handed.size());
    {
      view::FollowedLog followed(path, 10'000'000);
      std::thread watcher([&] {
        std::int64_t last = followed.snapshot()->last_frame;
        while (last < kWarmFrames + kPacedFrames - 1) {
          const auto s = followed.wait_for_frame_after(last, 2000);
          if (s->last_frame <= last) break;  // nothing for 2 s: the recording is over
          const auto now = Clock::now();
          for (std::int64_t f = last + 1; f <= s->last_frame; ++f) seen.at(f) = now;
          last = s->last_frame;
        }
      });
      const auto start = Clock::now();
      for (int i = 0; i < kPacedFrames; ++i) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(i / kFrameRateHz));
        handed.at(kWarmFrames + i) = Clock::now();
        hand_over();
      }
      watcher.join();
      followed.stop();
    }
    writer.close();
    for (int f = kWarmFrames; f < kWarmFrames + kPacedFrames; ++f)
      if (seen[f] != Clock::time_point{})
        ms.push_back(std::chrono::duration<double, std::milli>(seen[f] - handed[f]).count());
  }
  std::filesystem::remove(path);
  state.counters["frames_seen"] = static_cast<double>(ms.size());
  state.counters["p50_ms"] = vsss::bench::percentile(ms, 0.5);
  state.counters["p99_ms"] = vsss::bench::percentile(ms, 0.99);
  state.counters["max_ms"] = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
}
BENCHMARK(BM_FollowLatency)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

// The match log's writer on the tick's thread (docs/architecture.md, contract 4: recording never
// blocks the tick): how long add_trace takes to hand one realistic team tick's trace over,
// median and tail; and what the background thread spends encoding and decoding one, and a frame.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench/percentile.h"
#include "replay/log_codec.h"
#include "replay/match_log_synthetic.h"
#include "replay/match_log_writer.h"

namespace {

using namespace vsss;
using namespace vsss::replay;
using Clock = std::chrono::steady_clock;

// A pool of traces shaped like a real match's (3 robots, 8-12 nodes each, 0-4 RRT calls).
struct Pool {
  std::vector<Frame> frames;
  std::vector<TickTrace> traces;
  MatchMetadata meta;
};

const Pool& pool() {
  static const Pool p = [] {
    Pool out;
    SyntheticMatch match({.seed = 3});
    out.meta = match.metadata();
    for (int i = 0; i < 1024; ++i) {
      out.frames.push_back(match.next_frame());
      out.traces.push_back(match.trace(TeamColor::Blue));
    }
    return out;
  }();
  return p;
}

// The time of add_trace alone: the trace is copied from the pool before the clock starts (the
// core builds it anyway), and the match's frames go in between, as in a real recording.
void BM_AddTrace(benchmark::State& state) {
  const Pool& p = pool();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vsss-log-writer-bench-" + std::to_string(getpid()) + ".vsslog"))
                               .string();
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  {
    MatchLogWriter writer(path, p.meta);
    std::size_t i = 0;
    std::int64_t frame = 0;
    for (auto _ : state) {
      TickTrace t = p.traces[i % p.traces.size()];
      t.frame_number = frame;
      if (i % 2 == 0) {
        Frame f = p.frames[i % p.frames.size()];
        f.number = frame;
        writer.add_frame(f);
      }
      const auto t0 = Clock::now();
      writer.add_trace(i % 2 ? TeamColor::Yellow : TeamColor::Blue, std::move(t));
      const auto t1 = Clock::now();
      const double seconds = std::chrono::duration<double>(t1 - t0).count();
      state.SetIterationTime(seconds);
      us.push_back(seconds * 1e6);
      if (i % 2 == 1) ++frame;
      ++i;
      // A simulated match hands over a few thousand traces a second, which the writer keeps up
      // with; the benchmark hands them faster, so it lets the writer catch up (off the clock)
      // rather than measure a queue no match ever builds.
      while (writer.pending() > 1024) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    writer.close();
  }
  std::filesystem::remove(path);
  state.counters["p50_us"] = vsss::bench::percentile(us, 0.50);
  state.counters["p99_us"] = vsss::bench::percentile(us, 0.99);
  state.counters["p99.9_us"] = vsss::bench::percentile(us, 0.999);
  state.counters["max_us"] = *std::max_element(us.begin(), us.end());
}
BENCHMARK(BM_AddTrace)->UseManualTime()->Iterations(200000)->Unit(benchmark::kMicrosecond);

// What the writer's thread spends to encode one trace into its blob.
void BM_EncodeTrace(benchmark::State& state) {
  const Pool& p = pool();
  detail::BitWriter w;
  detail::TickColumns cols;
  std::size_t i = 0, bytes = 0;
  const auto intern = [](const std::string& s) { return std::hash<std::string>{}(s) % 8; };
  for (auto _ : state) {
    detail::encode_trace(p.traces[i++ % p.traces.size()], p.meta.match_seed, intern, cols, w);
    bytes += w.bytes().size();
  }
  state.counters["blob_bytes"] = static_cast<double>(bytes) / static_cast<double>(i);
}
BENCHMARK(BM_EncodeTrace);

// What a reader spends to decode one (verify and analysis decode every trace of a match).
void BM_DecodeTrace(benchmark::State& state) {
  const Pool& p = pool();
  std::vector<std::pair<detail::TickColumns, std::string>> blobs;
  detail::BitWriter w;
  const auto intern = [](const std::string&) { return std::uint64_t{1}; };
  for (const auto& t : p.traces) {
    detail::TickColumns cols;
    detail::encode_trace(t, p.meta.match_seed, intern, cols, w);
    blobs.emplace_back(cols, w.bytes());
  }
  static const std::string kPurpose = "RRTToBallAimingEnemyGoal";
  const auto lookup = [](std::uint64_t) { return &kPurpose; };
  std::size_t i = 0;
  int missing = 0;
  for (auto _ : state) {
    const auto& [cols, blob] = blobs[i++ % blobs.size()];
    benchmark::DoNotOptimize(
        detail::decode_trace(0, cols, blob, p.meta.match_seed, lookup, missing));
  }
}
BENCHMARK(BM_DecodeTrace);

// What the writer's thread spends to encode one frame's robots blob.
void BM_EncodeFrame(benchmark::State& state) {
  const Pool& p = pool();
  detail::BitWriter w;
  detail::FrameColumns cols;
  std::size_t i = 0, bytes = 0;
  for (auto _ : state) {
    detail::encode_frame(p.frames[i++ % p.frames.size()], cols, w);
    bytes += w.bytes().size();
  }
  state.counters["blob_bytes"] = static_cast<double>(bytes) / static_cast<double>(i);
}
BENCHMARK(BM_EncodeFrame);

// What a reader spends to decode one.
void BM_DecodeFrame(benchmark::State& state) {
  const Pool& p = pool();
  std::vector<std::pair<detail::FrameColumns, std::string>> blobs;
  detail::BitWriter w;
  for (const auto& f : p.frames) {
    detail::FrameColumns cols;
    detail::encode_frame(f, cols, w);
    blobs.emplace_back(cols, w.bytes());
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [cols, blob] = blobs[i++ % blobs.size()];
    benchmark::DoNotOptimize(detail::decode_frame(0, cols, blob));
  }
}
BENCHMARK(BM_DecodeFrame);

}  // namespace

// analyse() over a full match: a 600 s simulated match between two strategy teams, written once
// (VSSS_ANALYSIS_BENCH_LOG names an existing log to use instead).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "analysis/analysis.h"
#include "replay/match_log_reader.h"

namespace {

void BM_AnalyseFullMatch(benchmark::State& state) {
  const char* path = std::getenv("VSSS_ANALYSIS_BENCH_LOG");
  if (!path) {
    state.SkipWithError("set VSSS_ANALYSIS_BENCH_LOG to a .vsslog");
    return;
  }
  const auto log = vsss::replay::MatchLogReader::open(path);
  for (auto _ : state) {
    auto match = vsss::analysis::analyse(log);
    auto tables = vsss::analysis::tables(match);
    benchmark::DoNotOptimize(tables.data());
  }
  state.counters["frames"] = static_cast<double>(log.frame_count());
}
BENCHMARK(BM_AnalyseFullMatch)->Unit(benchmark::kMillisecond);

}  // namespace

// analyse() and tables() over a full match: a 600 s simulated match between two strategy teams,
// recorded once into a temporary file (run from the source tree, which has config/), or the log
// VSSS_ANALYSIS_BENCH_LOG names.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "analysis/analysis.h"
#include "core/clock/clock.h"
#include "core/team/team_config.h"
#include "platform/tsc_clock.h"
#include "replay/match_log_reader.h"
#include "sim/match_recording.h"

namespace {

// The recorded match, removed at exit.
class BenchLog {
 public:
  BenchLog() {
    if (const char* given = std::getenv("VSSS_ANALYSIS_BENCH_LOG")) {
      path_ = given;
      return;
    }
    path_ = (std::filesystem::temp_directory_path() /
             ("vsss-analysis-bench-" + std::to_string(::getpid()) + ".vsslog"))
                .string();
    owned_ = true;
    vsss::sim::MatchSettings s;
    s.seed = 1;
    s.duration_s = 600.0;
    s.yellow = s.blue = vsss::TeamKind::strategy();
    s.yellow_config =
        std::make_shared<const vsss::TeamConfig>(vsss::load_team_config("config", s.field));
    s.blue_config = s.yellow_config;
    vsss::TscClock clock;
    vsss::sim::record_match(s, vsss::sim::match_metadata(s), path_, clock);
  }
  ~BenchLog() {
    std::error_code ec;
    if (owned_) std::filesystem::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool owned_ = false;
};

void BM_AnalyseFullMatch(benchmark::State& state) {
  static const BenchLog bench_log;
  const auto log = vsss::replay::MatchLogReader::open(bench_log.path());
  for (auto _ : state) {
    auto match = vsss::analysis::analyse(log);
    auto tables = vsss::analysis::tables(match);
    benchmark::DoNotOptimize(tables.data());
  }
  state.counters["frames"] = static_cast<double>(log.frame_count());
}
BENCHMARK(BM_AnalyseFullMatch)->Unit(benchmark::kMillisecond);

}  // namespace

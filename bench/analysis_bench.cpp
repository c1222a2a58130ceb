// analyse() and tables() over a full match: a 600 s simulated match between two strategy teams,
// recorded once into a temporary file (run from the source tree, which has config/), or the log
// VSSS_ANALYSIS_BENCH_LOG names.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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

// The behaviour-quality builder alone (its share of the above), fed from frames and traces read
// into memory first: what `vsss simulate` adds after a match.
void BM_QualityFullMatch(benchmark::State& state) {
  static const BenchLog bench_log;
  const auto log = vsss::replay::MatchLogReader::open(bench_log.path());
  std::vector<vsss::Frame> frames;
  log.for_each_frame([&](const vsss::Frame& f) { frames.push_back(f); });
  std::vector<std::pair<vsss::TeamColor, vsss::TickTrace>> traces;
  for (vsss::TeamColor c : {vsss::TeamColor::Yellow, vsss::TeamColor::Blue})
    log.for_each_trace(c, [&](const vsss::TickTrace& t) { traces.emplace_back(c, t); });
  const auto referee = log.referee_commands();
  for (auto _ : state) {
    vsss::analysis::QualityAnalysisBuilder builder({}, log.metadata().field, 1.0 / 60.0);
    for (const auto& [frame, command] : referee) builder.add_referee(frame, command);
    for (const vsss::Frame& f : frames) builder.add_frame(f);
    for (const auto& [team, t] : traces) builder.add_trace(team, t);
    auto quality = builder.finish();
    benchmark::DoNotOptimize(quality.robots.data());
  }
  state.counters["frames"] = static_cast<double>(frames.size());
}
BENCHMARK(BM_QualityFullMatch)->Unit(benchmark::kMillisecond);

}  // namespace

// The analysis of one match log: every topic from one pass over the frames and one over each
// team's traces. Reports (reports/) draw their figures from these results and write their
// tables() as CSV files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/analysis_options.h"
#include "analysis/planning_analysis.h"
#include "analysis/play_analysis.h"
#include "analysis/quality_analysis.h"
#include "analysis/role_analysis.h"
#include "analysis/table.h"
#include "analysis/timing_analysis.h"
#include "analysis/tree_analysis.h"
#include "core/clock/match_timing.h"
#include "replay/match_log_reader.h"

namespace vsss::analysis {

struct TeamSummary {
  TeamColor color = TeamColor::None;
  std::string name;
  std::string kind;                  // TeamKind::name(), as the log records it
  bool defends_positive_x = false;   // in the first half
  bool swaps_sides_at_half = false;  // the other goal in the second halves
  std::int64_t traces_read = 0;
  // Frames in the read range without a readable trace; 0 for a team with no traces at all.
  std::int64_t traces_missing = 0;
};

// What was read, and what was missing (gaps are skipped, never guessed).
struct LogCoverage {
  std::int64_t first_frame = 0, last_frame = -1;
  std::int64_t frames_read = 0;
  std::int64_t frames_missing = 0;  // numbers between first and last frame without a frame
  // The time between the first two consecutive frames of the log (1/60 s when it has none):
  // each frame read counts for this long in the time shares.
  double frame_period_s = kCameraPeriodS;
  std::vector<std::string> damage;  // MatchLogReader::damage()
};

struct MatchAnalysis {
  std::string log_path;
  std::uint64_t match_seed = 0;
  std::string source;              // "simulate" | "live"
  double duration_s = 0.0;         // first frame's time to last frame's, plus one frame period
  std::vector<TeamSummary> teams;  // yellow first
  LogCoverage coverage;
  AnalysisOptions options;  // as used

  RoleAnalysis roles;
  TimingAnalysis timing;
  TreeAnalysis trees;
  PlanningAnalysis planning;
  PlayAnalysis play;
  QualityAnalysis quality;
};

// Never throws on a damaged log: what the reader can read is analysed.
MatchAnalysis analyse(const replay::MatchLogReader& log, const AnalysisOptions& options = {});

// match_summary (one row of key/value pairs: teams, score, duration, coverage), then every
// topic's tables in the order roles, timing, trees, planning, play, quality.
std::vector<Table> tables(const MatchAnalysis& match);
Table summary_table(const MatchAnalysis& match);

// Writes every table as <dir>/<name>.csv (creating dir); returns the paths written.
std::vector<std::string> write_csv_files(const std::vector<Table>& tables, const std::string& dir);

}  // namespace vsss::analysis

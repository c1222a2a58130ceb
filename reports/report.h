// The per-match report (`vsss report LOG --out DIR`, docs/reports.md): every table of the
// analysis as CSV, every figure as PNG (charts, field snapshots at key moments with the RRT trees
// regenerated in one re-execution pass per strategy team, behaviour trees by Graphviz), and an
// index.html that shows them all and opens from the file system with nothing else needed.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/clock/match_timing.h"
#include "replay/match_log_reader.h"
#include "reports/field_renderer.h"
#include "reports/report_file.h"

namespace vsss::reports {

struct ReportOptions {
  double budget_ms = kTickBudgetMs;  // the team tick's budget (docs/architecture.md, "Budget")
  int role_switch_snapshots = 4;     // field snapshots of a sample of role switches, per team
  FieldRenderSettings field;         // the snapshots' size
};

struct ReportSummary {
  std::string index_html;  // its path
  std::vector<ReportFile> figures;
  std::vector<ReportFile> tables;
  // Wall-clock seconds of each phase ("analysis", "snapshots", ...), in order, and in all.
  std::vector<std::pair<std::string, double>> phase_s;
  double wall_s = 0.0;
};

// Creates `out_dir` if needed and overwrites the files it writes there. Throws
// std::runtime_error when the log has no complete frame or a file cannot be written.
ReportSummary write_report(const replay::MatchLogReader& log, const std::string& out_dir,
                           const ReportOptions& options = {});

}  // namespace vsss::reports

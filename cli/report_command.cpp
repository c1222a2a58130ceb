// `vsss report LOG --out DIR`: the per-match report (docs/reports.md).
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/clock/match_timing.h"
#include "platform/staged_output_directory.h"
#include "reports/reports.h"

namespace vsss::cli {

namespace {

struct ReportCommandOptions {
  std::string log;
  std::string out;
  bool force = false;
  double budget_ms = kTickBudgetMs;
};

int run_report(const ReportCommandOptions& o) {
  // Written into a staging directory inside --out and moved in once complete: a report that
  // fails leaves the directory as it was, and only the report's own files are ever replaced.
  StagedOutputDirectory out({"--out", o.out, o.force, {}});
  const auto log = replay::MatchLogReader::open(o.log);
  reports::ReportOptions options;
  options.budget_ms = o.budget_ms;
  const reports::ReportSummary s = reports::write_report(log, out.path(), options);
  out.publish();
  std::string phases;
  for (const auto& [name, seconds] : s.phase_s)
    phases += fmt::format("{}{} {:.2f} s", phases.empty() ? "" : ", ", name, seconds);
  fmt::print("report: {} figures, {} tables in {:.2f} s ({})\n", s.figures.size(), s.tables.size(),
             s.wall_s, phases);
  fmt::print("{}\n", (std::filesystem::path(o.out) / "index.html").string());
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ReportCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "report", "A match's report: CSV tables, PNG figures and index.html (docs/reports.md)");
  c->add_option("log", o->log, "Match log (.vsslog)")->required();
  c->add_option("--out", o->out,
                "Directory to write the report into (created; an existing one must be empty)")
      ->required();
  add_force_flag(*c, o->force, "the report's files in a non-empty --out directory");
  c->add_option("--budget-ms", o->budget_ms, "The team tick's budget, milliseconds (default 10)")
      ->check(finite_in(0.001, 1000.0, "ms"));
  c->callback([o, &run] { run = [o] { return run_report(*o); }; });
}

}  // namespace vsss::cli

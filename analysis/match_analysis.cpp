#include "analysis/match_analysis.h"

#include "core/clock/match_timing.h"
#include "replay/log_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "analysis/planning_analysis_builder.h"
#include "analysis/play_analysis_builder.h"
#include "analysis/quality_analysis_builder.h"
#include "analysis/role_analysis_builder.h"
#include "analysis/table_cells.h"
#include "analysis/timing_analysis_builder.h"
#include "analysis/tree_analysis_builder.h"
#include "replay/recorded_sides.h"
#include "replay/reexecution.h"

namespace vsss::analysis {

namespace {

// The time between the first two consecutive frames near the start of the log.
double frame_period(const replay::MatchLogReader& log) {
  constexpr double kDefault = kCameraPeriodS;
  if (log.frame_count() < 2) return kDefault;
  std::optional<Frame> previous;
  for (std::int64_t n = log.first_frame(); n <= log.last_frame() && n < log.first_frame() + 16;
       ++n) {
    std::optional<Frame> f = log.frame(n);
    if (f && previous && previous->number + 1 == f->number && f->time_s > previous->time_s)
      return f->time_s - previous->time_s;
    previous = std::move(f);
  }
  return kDefault;
}

std::optional<std::pair<int, int>> final_score(const replay::MatchLogReader& log) {
  // A damaged value gives nullopt: the goals are counted instead.
  const auto s = replay::recorded_final_score(log);
  if (!s) return std::nullopt;
  return std::pair<int, int>{s->yellow, s->blue};
}

// The recorded trees of a strategy team, or nothing when the log has none that load.
std::optional<RoleTrees> recorded_trees(const replay::MatchMetadata& meta, TeamColor c) {
  const replay::TeamInfo* t = replay::find_team(meta, c);
  if (!t || !t->runs_strategy()) return std::nullopt;
  try {
    const auto config = replay::recorded_config(meta, c);
    RoleTrees trees;
    for (int r = 0; r < kRoleCount; ++r) trees[r] = config->trees[r];
    return trees;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged configuration: the traces are still counted, unnamed
  }
}

}  // namespace

MatchAnalysis analyse(const replay::MatchLogReader& log, const AnalysisOptions& options) {
  MatchAnalysis out;
  const replay::MatchMetadata& meta = log.metadata();
  out.log_path = log.path();
  out.match_seed = meta.match_seed;
  out.source = meta.source;
  out.options = options;
  LogCoverage& cov = out.coverage;
  cov.first_frame = log.first_frame();
  cov.last_frame = log.last_frame();
  cov.frame_period_s = frame_period(log);
  const double period = cov.frame_period_s;

  // One pass over the frames.
  const auto referee = log.referee_commands();
  PlayAnalysisBuilder play(options, meta, replay::RecordedSides(meta, referee), log.events(),
                           period);
  QualityAnalysisBuilder quality(options, meta.field, period);
  for (const auto& [frame, command] : referee) quality.add_referee(frame, command);
  double first_s = 0.0, last_s = 0.0;
  log.for_each_frame([&](const Frame& f) {
    if (cov.frames_read == 0) first_s = f.time_s;
    last_s = f.time_s;
    ++cov.frames_read;
    play.add(f);
    quality.add_frame(f);
  });
  const std::int64_t range =
      cov.last_frame >= cov.first_frame ? cov.last_frame - cov.first_frame + 1 : 0;
  cov.frames_missing = std::max<std::int64_t>(0, range - cov.frames_read);
  out.duration_s = cov.frames_read ? last_s - first_s + period : 0.0;

  // One pass over each team's traces, feeding every trace topic at once.
  RoleAnalysisBuilder roles(options, period);
  TimingAnalysisBuilder timing(options);
  TreeAnalysisBuilder trees(period);
  PlanningAnalysisBuilder planning;
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    const replay::TeamInfo* info = replay::find_team(meta, c);
    TeamSummary team;
    team.color = c;
    const TeamSides sides = replay::recorded_sides(meta, c);
    team.defends_positive_x = sides.first_half_defends_positive_x;
    team.swaps_sides_at_half = sides.swap_at_half;
    if (info) {
      team.name = info->name;
      team.kind = info->kind.name();
    }
    if (auto t = recorded_trees(meta, c)) trees.set_trees(c, std::move(*t));
    log.for_each_trace(c, [&](const TickTrace& t) {
      ++team.traces_read;
      roles.add(c, t);
      timing.add(c, t);
      trees.add(c, t);
      planning.add(c, t);
      quality.add_trace(c, t);
    });
    if (team.traces_read > 0)
      team.traces_missing = std::max<std::int64_t>(0, range - team.traces_read);
    if (info || team.traces_read > 0) out.teams.push_back(std::move(team));
  }

  out.roles = roles.finish();
  out.timing = timing.finish();
  out.trees = trees.finish();
  out.planning = planning.finish();
  out.play = play.finish(final_score(log));
  out.quality = quality.finish();
  cov.damage = log.damage();
  return out;
}

Table summary_table(const MatchAnalysis& m) {
  Table t{"match_summary",
          "The match at a glance: teams, score, duration and what the log held",
          {"key", "value"},
          {}};
  auto add = [&](std::string key, Cell value) {
    t.rows.push_back({text_cell(std::move(key)), std::move(value)});
  };
  add("log", text_cell(m.log_path));
  add("match_seed", text_cell(fmt::format("{}", m.match_seed)));
  add("source", text_cell(m.source));
  add("duration_s", real_cell(m.duration_s));
  add("score_yellow", int_cell(m.play.score_yellow));
  add("score_blue", int_cell(m.play.score_blue));
  for (const TeamSummary& team : m.teams) {
    const std::string c = to_string(team.color);
    add(c + "_name", text_cell(team.name));
    add(c + "_kind", text_cell(team.kind));
    // One cell, so that a match on one side reads as before: the first half's goal, and the
    // change of ends when the match made it.
    const std::string first = team.defends_positive_x ? "x_positive" : "x_negative";
    add(c + "_defends",
        text_cell(team.swaps_sides_at_half ? first + ", swapped at half time" : first));
    add(c + "_traces_read", int_cell(team.traces_read));
    add(c + "_traces_missing", int_cell(team.traces_missing));
  }
  add("first_frame", int_cell(m.coverage.first_frame));
  add("last_frame", int_cell(m.coverage.last_frame));
  add("frames_read", int_cell(m.coverage.frames_read));
  add("frames_missing", int_cell(m.coverage.frames_missing));
  add("frame_period_s", real_cell(m.coverage.frame_period_s));
  add("budget_us", real_cell(m.timing.budget_us));
  add("damage", text_cell(fmt::format("{}", fmt::join(m.coverage.damage, "; "))));
  return t;
}

std::vector<Table> tables(const MatchAnalysis& m) {
  std::vector<Table> out{summary_table(m)};
  auto append = [&](std::vector<Table> more) {
    for (Table& t : more) out.push_back(std::move(t));
  };
  append(tables(m.roles));
  append(tables(m.timing));
  append(tables(m.trees));
  append(tables(m.planning));
  append(tables(m.play));
  append(tables(m.quality));
  return out;
}

std::vector<std::string> write_csv_files(const std::vector<Table>& tables, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create {}: {}", dir, ec.message()));
  std::vector<std::string> paths;
  for (const Table& t : tables) {
    const std::string path = (std::filesystem::path(dir) / (t.name + ".csv")).string();
    write_csv(t, path);
    paths.push_back(path);
  }
  return paths;
}

}  // namespace vsss::analysis

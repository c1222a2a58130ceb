#include "reports/report.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <stdexcept>

#include "analysis/analysis.h"
#include "core/clock/clock.h"
#include "replay/reexecution.h"
#include "reports/ball_heat_map_figure.h"
#include "reports/field_scene_builder.h"
#include "reports/frame_renderer.h"
#include "reports/graphviz_renderer.h"
#include "reports/html_index.h"
#include "reports/quality_figure.h"
#include "reports/role_timeline_figure.h"
#include "reports/tick_time_histogram_figure.h"
#include "reports/timing_breakdown_figure.h"
#include "reports/trajectories_figure.h"
#include "reports/tree_stats_figure.h"

namespace vsss::reports {

namespace {

namespace fs = std::filesystem;

constexpr const char* kCharts = "Charts";
constexpr const char* kSnapshots = "Field snapshots";
constexpr const char* kTrees = "Behaviour trees";

// A goal's snapshot is taken this long before it, while the play that led to it is on the field.
constexpr double kBeforeGoalS = 0.5;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string role_file_name(Role r) {
  std::string s = to_string(r);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

struct Snapshot {
  std::int64_t frame = 0;
  ReportFile file;
};

// The key moments: every goal, each team's slowest tick, and role switches spread over the
// match. A frame wanted for two reasons (both teams' slowest ticks are often the same frame, when
// the machine stalled) gets a snapshot for each, so that each reason has its figure.
std::vector<Snapshot> plan_snapshots(const analysis::MatchAnalysis& match,
                                     const replay::MatchLogReader& log, int switches_per_team) {
  std::vector<Snapshot> out;
  const auto add = [&](std::int64_t frame, std::string name, std::string caption) {
    frame = std::clamp(frame, log.first_frame(), log.last_frame());
    out.push_back({frame, {std::move(name), std::move(caption), kSnapshots}});
  };
  const auto before_goal = static_cast<std::int64_t>(kBeforeGoalS / match.coverage.frame_period_s);
  for (std::size_t i = 0; i < match.play.goals.size(); ++i) {
    const analysis::Goal& g = match.play.goals[i];
    add(g.frame - before_goal, fmt::format("snapshot_goal_{:02}.png", i + 1),
        fmt::format("{:.1f} s before goal {} ({} scores, {} after it) at t = {:.2f} s",
                    kBeforeGoalS, i + 1, to_string(g.team), g.score, g.time_s));
  }
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    for (const analysis::TickBreakdown& w : match.timing.worst)
      if (w.team == team) {
        add(w.frame, fmt::format("snapshot_slowest_tick_{}.png", to_string(team)),
            fmt::format("the slowest {} tick of the match: {:.2f} ms at frame {} (t = {:.2f} s)",
                        to_string(team), w.total_us / 1000.0, w.frame, w.time_s));
        break;
      }
    std::vector<const analysis::RoleSwitchRecord*> switches;
    for (const analysis::RoleSwitchRecord& s : match.roles.switches)
      if (s.team == team && !s.initial) switches.push_back(&s);
    const std::size_t n = switches.size(), k = std::min<std::size_t>(n, switches_per_team);
    for (std::size_t j = 0; j < k; ++j) {
      // Evenly spread: the middle switch of each of k equal slices.
      const analysis::RoleSwitchRecord& s = *switches[(2 * j + 1) * n / (2 * k)];
      add(s.frame, fmt::format("snapshot_switch_{}_{}.png", to_string(team), j + 1),
          fmt::format("{} robot {} switches {} -> {} at t = {:.2f} s: {}", to_string(team),
                      s.robot_id, to_string(s.from), to_string(s.to), s.time_s, s.reason));
    }
  }
  return out;
}

// Every figure of the report is a PNG for the page and an SVG of the same drawing beside it.
void write_png_and_svg(const Canvas& canvas, const std::string& png) {
  canvas.write_png(png);
  canvas.write_svg(svg_beside(png));
}

// One re-execution pass per strategy team regenerates every snapshot's RRT trees; then each
// snapshot is drawn and written.
std::vector<ReportFile> write_snapshots(const replay::MatchLogReader& log,
                                        const std::vector<Snapshot>& snapshots,
                                        const std::string& dir, const FieldRenderSettings& field) {
  std::vector<std::int64_t> frames;
  for (const Snapshot& s : snapshots) frames.push_back(s.frame);
  const SteadyClock clock;
  std::map<TeamColor, std::map<std::int64_t, TickTrace>> regenerated;
  for (TeamColor team : replay::strategy_teams(log.metadata()))
    regenerated[team] = replay::regenerate(log, team, frames, clock);
  const FieldSceneBuilder builder(log.metadata());
  std::vector<ReportFile> out;
  for (const Snapshot& s : snapshots) {
    std::map<TeamColor, TickTrace> traces;
    for (const auto& [team, by_frame] : regenerated) {
      auto it = by_frame.find(s.frame);
      if (it != by_frame.end()) traces.emplace(team, it->second);
    }
    write_png_and_svg(render_log_frame(log, builder, s.frame, traces, field),
                      (fs::path(dir) / s.file.name).string());
    out.push_back(s.file);
  }
  return out;
}

}  // namespace

ReportSummary write_report(const replay::MatchLogReader& log, const std::string& out_dir,
                           const ReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (log.frame_count() == 0)
    throw std::runtime_error(fmt::format("{} holds no complete frame", log.path()));
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create {}: {}", out_dir, ec.message()));
  ReportSummary summary;
  auto phase_start = std::chrono::steady_clock::now();
  const auto end_phase = [&](const char* name) {
    summary.phase_s.emplace_back(name, seconds_since(phase_start));
    phase_start = std::chrono::steady_clock::now();
  };

  analysis::AnalysisOptions analysis_options;
  analysis_options.budget_ms = options.budget_ms;
  const analysis::MatchAnalysis match = analysis::analyse(log, analysis_options);
  end_phase("analysis");

  // The snapshots' re-execution is the longest part and independent of the rest: it runs on a
  // second thread while this one writes the tables, charts and trees.
  const std::vector<Snapshot> snapshots = plan_snapshots(match, log, options.role_switch_snapshots);
  auto snapshot_files = std::async(std::launch::async, [&] {
    const auto t = std::chrono::steady_clock::now();
    auto files = write_snapshots(log, snapshots, out_dir, options.field);
    return std::pair{std::move(files), seconds_since(t)};
  });

  const std::vector<analysis::Table> tables = analysis::tables(match);
  const std::vector<std::string> csv_paths = analysis::write_csv_files(tables, out_dir);
  for (const analysis::Table& t : tables)
    summary.tables.push_back({t.name + ".csv", t.description, "Tables"});
  end_phase("tables");

  const FieldGeometry& field = log.metadata().field;
  const auto chart = [&](const Canvas& c, const std::string& name, const std::string& caption) {
    write_png_and_svg(c, (fs::path(out_dir) / name).string());
    summary.figures.push_back({name, caption, kCharts});
  };
  chart(role_timeline_figure(match), "role_timeline.png",
        "The role of each strategy robot over the match (a lane per robot, coloured by role), "
        "with goals and fouls marked.");
  chart(tick_time_histogram_figure(match.timing), "tick_time_histogram.png",
        "How long each whole team tick took, on log axes, with the budget and each team's p99.");
  chart(timing_breakdown_figure(match.timing), "timing_breakdown.png",
        "Median, p90, p99 and max of each part of the tick: world model, coach, each robot's "
        "tree, RRT calls, control.");
  chart(ball_heat_map_figure(match.play.ball_heatmap, field, match.duration_s), "ball_heat_map.png",
        "Where the ball was: seconds spent in each cell of the field, on a log colour scale.");
  chart(trajectories_figure(match.play, field), "trajectories.png",
        "Where each robot went over the whole match, one field per robot, with the distance "
        "it travelled.");
  chart(quality_figure(match.quality, match.options), "quality.png",
        fmt::format("Behaviour quality of each robot during GAME_ON: direction reversals a minute "
                    "(travelled and commanded) against the limit of {:g}, and the shares of time "
                    "stuck, against a wall and still near the ball against {:g} % stuck.",
                    match.options.reversals_limit_per_min, match.options.stuck_limit_pct));
  end_phase("charts");

  GraphvizRenderer graphviz;
  for (TeamColor team : replay::strategy_teams(log.metadata())) {
    const auto config = replay::recorded_config(log.metadata(), team);
    for (Role role : {Role::Goalkeeper, Role::Main, Role::Assistant}) {
      const auto& tree = config->trees[static_cast<int>(role)];
      if (!tree) continue;
      std::vector<analysis::NodeStats> stats;
      for (const analysis::NodeStats& n : match.trees.nodes)
        if (n.team == team && n.role == role) stats.push_back(n);
      const std::string name = fmt::format("tree_{}_{}.png", to_string(team), role_file_name(role));
      write_png_and_svg(
          tree_stats_figure(*tree, stats,
                            fmt::format("{} {} tree over the match ({})", to_string(team),
                                        to_string(role), fs::path(tree->file).filename().string()),
                            graphviz)
              .canvas,
          (fs::path(out_dir) / name).string());
      summary.figures.push_back(
          {name,
           fmt::format("The {} {}'s behaviour tree: how often each node succeeded, failed and ran "
                       "over the match.",
                       to_string(team), to_string(role)),
           kTrees});
    }
    // Why the slowest tick was slow: the tree of its slowest robot, node by node, at that frame.
    for (const analysis::TickBreakdown& w : match.timing.worst) {
      if (w.team != team || w.robots.empty()) continue;
      const auto slowest =
          std::max_element(w.robots.begin(), w.robots.end(),
                           [](const analysis::RobotTiming& a, const analysis::RobotTiming& b) {
                             return a.tree_us < b.tree_us;
                           });
      const std::string name = fmt::format("tree_slowest_tick_{}.png", to_string(team));
      write_png_and_svg(render_tree_at_frame(log, team, slowest->robot_id, w.frame, graphviz),
                        (fs::path(out_dir) / name).string());
      summary.figures.push_back(
          {name,
           fmt::format("The tree of {} robot {} at the team's slowest tick (frame {}, {:.2f} ms, "
                       "the tree {:.2f} ms): each node's status.",
                       to_string(team), slowest->robot_id, w.frame, w.total_us / 1000.0,
                       slowest->tree_us / 1000.0),
           kTrees});
      break;
    }
  }
  end_phase("trees");

  auto [files, snapshot_s] = snapshot_files.get();
  summary.phase_s.emplace_back("snapshots (in parallel)", snapshot_s);
  phase_start = std::chrono::steady_clock::now();
  // Snapshots go between the charts and the trees, in the order planned.
  std::vector<ReportFile> figures;
  for (const ReportFile& f : summary.figures)
    if (f.section == kCharts) figures.push_back(f);
  figures.insert(figures.end(), files.begin(), files.end());
  for (const ReportFile& f : summary.figures)
    if (f.section == kTrees) figures.push_back(f);
  summary.figures = std::move(figures);

  IndexContent index;
  std::string yellow = "yellow", blue = "blue";
  for (const analysis::TeamSummary& t : match.teams)
    (t.color == TeamColor::Yellow ? yellow : blue) += fmt::format(" ({})", t.name);
  index.title = fmt::format("vsss match report: {} {} - {} {}", yellow, match.play.score_yellow,
                            match.play.score_blue, blue);
  index.summary = tables.front();
  index.summary_file = summary.tables.front().name;
  index.figures = summary.figures;
  index.svg_beside_png = true;  // write_png_and_svg
  for (std::size_t i = 1; i < tables.size(); ++i)
    index.tables.emplace_back(&tables[i], summary.tables[i].name);
  summary.index_html = (fs::path(out_dir) / "index.html").string();
  std::ofstream html(summary.index_html, std::ios::binary);
  html << index_html(index);
  if (!html.flush()) throw std::runtime_error("cannot write " + summary.index_html);
  end_phase("index");
  summary.wall_s = seconds_since(start);
  return summary;
}

}  // namespace vsss::reports

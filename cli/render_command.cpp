// `vsss replay render`: a frame of a match log as an image (docs/reports.md).
#include <fmt/core.h>

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/clock/match_timing.h"
#include "platform/staged_output_file.h"
#include "replay/reexecution.h"
#include "reports/figure.h"
#include "reports/reports.h"

namespace vsss::cli {

namespace {

using replay::MatchLogReader;

TeamColor team_or_first_strategy_team(const MatchLogReader& log, const std::string& name) {
  if (!name.empty()) return parse_team_color(name);
  const auto teams = replay::strategy_teams(log.metadata());
  if (teams.empty()) throw std::runtime_error(log.path() + " has no strategy team");
  return teams.front();
}

struct RenderOptions {
  std::string log;
  std::int64_t frame = 0;
  std::string out;
  bool force = false;
  std::optional<int> tree_robot;
  std::string team;
};

int run_render(const RenderOptions& o) {
  // The same drawing as PNG, SVG or PDF, as the name says (docs/figures.md).
  const reports::ImageFormat format = reports::image_format_of(o.out);
  // PATH.partial until drawn, removed when drawing fails.
  StagedOutputFile out({"--out", o.out, o.force, {}}, StagedOutputFile::Unfinished::Remove);
  const MatchLogReader log = MatchLogReader::open(o.log, reports::frame_drawing_window(o.frame));
  if (o.tree_robot) {
    const TeamColor team = team_or_first_strategy_team(log, o.team);
    reports::GraphvizRenderer graphviz;
    reports::render_tree_at_frame(log, team, *o.tree_robot, o.frame, graphviz)
        .write(out.path(), format);
    out.publish();
    fmt::print("{} robot {} tree at frame {}: {}\n", to_string(team), *o.tree_robot, o.frame,
               o.out);
    return 0;
  }
  const SteadyClock clock;
  const reports::FieldRenderSettings settings;
  reports::render_log_frame(log, o.frame, clock, settings).write(out.path(), format);
  out.publish();
  fmt::print("field at frame {}: {}\n", o.frame, o.out);
  return 0;
}

}  // namespace

void add_render_command(CLI::App& replay, Runner& run) {
  auto ren = std::make_shared<RenderOptions>();
  CLI::App* c = replay.add_subcommand(
      "render",
      "One frame as a PNG, SVG or PDF: the field with RRT trees and paths, or a robot's tree");
  c->add_option("log", ren->log, "Match log (.vsslog)")->required();
  c->add_option("--frame", ren->frame, "Frame number")
      ->required()
      ->check(whole_number_in(0, std::numeric_limits<std::int64_t>::max()));
  c->add_option("--out", ren->out, "File to write: F.png, F.svg or F.pdf")->required();
  add_force_flag(*c, ren->force, "an existing --out file");
  c->add_option("--tree", ren->tree_robot,
                "Draw this robot's behaviour tree with each node's status instead (Graphviz)")
      ->check(whole_number_in(0, std::numeric_limits<int>::max()));
  c->add_option("--team", ren->team,
                "yellow | blue: the team of --tree (default: the first "
                "strategy team)");
  c->callback([ren, &run] { run = [ren] { return run_render(*ren); }; });
}

}  // namespace vsss::cli

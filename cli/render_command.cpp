// `vsss replay render` and `vsss replay video`: frames of a match log as images (docs/reports.md).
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

// The file a drawing command writes: PATH.partial until drawn, removed when drawing fails.
// OpenCV's video writer takes the container from the name: a video is NAME.partial.avi.
StagedOutputFile staged_out(const std::string& path, bool force,
                            PartialName name = PartialName::Suffix) {
  return StagedOutputFile({"--out", path, force, {}}, StagedOutputFile::Unfinished::Remove, name);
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
  StagedOutputFile out = staged_out(o.out, o.force);
  const MatchLogReader log = MatchLogReader::open(o.log);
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

struct VideoCommandOptions {
  std::string log;
  std::string out;
  bool force = false;
  double from_s = 0.0;
  std::optional<double> to_s;
  double fps = kCameraRateHz;
};

int run_video(const VideoCommandOptions& o) {
  StagedOutputFile out = staged_out(o.out, o.force, PartialName::BeforeExtension);
  const MatchLogReader log = MatchLogReader::open(o.log);
  reports::VideoOptions options;
  options.from_s = o.from_s;
  options.to_s = o.to_s;
  options.fps = o.fps;
  const SteadyClock clock;
  const reports::VideoSummary s = reports::write_match_video(log, out.path(), options, clock);
  out.publish();
  fmt::print("{} frames ({:.2f} s to {:.2f} s at {} fps) in {:.1f} s: {}\n", s.frames_written,
             s.from_s, s.to_s, o.fps, s.wall_s, o.out);
  return 0;
}

}  // namespace

void add_render_commands(CLI::App& replay, Runner& run) {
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

  auto vid = std::make_shared<VideoCommandOptions>();
  c = replay.add_subcommand("video",
                            "The match as a Motion-JPEG AVI with the RRT trees, paths and targets");
  c->add_option("log", vid->log, "Match log (.vsslog)")->required();
  c->add_option("--out", vid->out, "AVI file to write")->required();
  add_force_flag(*c, vid->force, "an existing --out file");
  c->add_option("--from", vid->from_s, "Start, seconds of match time (default 0)")
      ->check(finite_in(0.0, kMaxTimeOptionS, "s"));
  c->add_option("--to", vid->to_s, "End, seconds of match time (default: the end of the log)")
      ->check(finite_in(0.0, kMaxTimeOptionS, "s"));
  c->add_option("--fps", vid->fps, "Frames per second, played in real time (default 60)")
      ->check(finite_in(1.0, 240.0, ""));
  c->callback([vid, &run] { run = [vid] { return run_video(*vid); }; });
}

}  // namespace vsss::cli

// `vsss replay video`: a stretch of a match log as a Motion-JPEG AVI (docs/reports.md), in
// vsss-video, the one program that links OpenCV (cli/video_main.cpp).
#include <fmt/core.h>

#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/clock/match_timing.h"
#include "platform/staged_output_file.h"
#include "reports/match_video.h"

namespace vsss::cli {

namespace {

using replay::MatchLogReader;

struct VideoCommandOptions {
  std::string log;
  std::string out;
  bool force = false;
  double from_s = 0.0;
  std::optional<double> to_s;
  double fps = kCameraRateHz;
};

int run_video(const VideoCommandOptions& o) {
  // OpenCV's video writer takes the container from the name: a video is NAME.partial.avi,
  // removed when drawing fails.
  StagedOutputFile out({"--out", o.out, o.force, {}}, StagedOutputFile::Unfinished::Remove,
                       PartialName::BeforeExtension);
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

void add_video_command(CLI::App& replay, Runner& run) {
  auto vid = std::make_shared<VideoCommandOptions>();
  CLI::App* c = replay.add_subcommand(
      "video", "The match as a Motion-JPEG AVI with the RRT trees, paths and targets");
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

#include "reports/match_video.h"
#include "core/clock/match_timing.h"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "replay/reexecution.h"
#include "reports/field_scene_builder.h"
#include "reports/video_writer.h"

namespace vsss::reports {

namespace {

// Video frame k shows the match at from_s + k / fps; a hair of tolerance keeps k / fps from
// landing just before a frame's time through rounding.
constexpr double kTimeEpsilonS = 1e-6;
// Traces (with their trees) are copied only for frames this close before the range or inside
// it: only they can be on screen.
constexpr double kKeepBeforeS = 0.5;

}  // namespace

std::int64_t video_frame_count(double from_s, double to_s, double fps) {
  if (!(fps > 0.0) || !(to_s > from_s)) return 0;
  return static_cast<std::int64_t>(std::ceil((to_s - from_s) * fps - kTimeEpsilonS));
}

VideoSummary write_match_video(const replay::MatchLogReader& log, const std::string& path,
                               const VideoOptions& options, const Clock& clock) {
  const auto start = std::chrono::steady_clock::now();
  if (!(options.fps > 0.0)) throw std::invalid_argument("the video's fps must be positive");
  const auto last = log.frame(log.last_frame());
  if (!last) throw std::runtime_error(fmt::format("{} holds no complete frame", log.path()));
  VideoSummary summary;
  summary.from_s = options.from_s;
  // The end of the log is the end of its last frame.
  summary.to_s = options.to_s.value_or(last->time_s + kCameraPeriodS);
  const std::int64_t count = video_frame_count(summary.from_s, summary.to_s, options.fps);
  if (count == 0)
    throw std::invalid_argument(
        fmt::format("empty video range [{:.3f} s, {:.3f} s)", summary.from_s, summary.to_s));

  const replay::MatchMetadata& meta = log.metadata();
  const FieldSceneBuilder builder(meta);
  std::vector<std::pair<TeamColor, std::unique_ptr<replay::Reexecution>>> teams;
  for (TeamColor team : replay::strategy_teams(meta))
    teams.emplace_back(team,
                       std::make_unique<replay::Reexecution>(meta, team, nullptr, true, clock));
  const auto referee = log.referee_commands();

  VideoWriter video(path, options.fps, options.field.width_px, options.field.height_px);
  std::size_t next_command = 0;
  RefereeCommand command;
  std::int64_t next = 0;  // the next video frame to write
  // The frame on screen and its ticks: video frame k shows the last log frame at or before its
  // time, so a frame is drawn once the next one shows it is the last.
  std::optional<Frame> shown, before_shown;
  RefereeCommand shown_command;
  std::vector<std::pair<TeamColor, TickTrace>> shown_traces;
  const auto flush_until = [&](double until_s) {
    if (!shown) return;
    std::optional<Canvas> canvas;
    for (; next < count && summary.from_s + next / options.fps < until_s - kTimeEpsilonS; ++next) {
      if (!canvas) {
        std::vector<std::pair<TeamColor, const TickTrace*>> ticks;
        for (const auto& [team, trace] : shown_traces) ticks.emplace_back(team, &trace);
        canvas =
            render_field(builder.build(*shown, before_shown ? &*before_shown : nullptr, ticks,
                                       shown_command.half, frame_caption(*shown, shown_command)),
                         options.field);
      }
      video.add(*canvas);
    }
  };
  struct Stop {};
  try {
    log.for_each_frame([&](const Frame& f) {
      for (; next_command < referee.size() && referee[next_command].first <= f.number;
           ++next_command)
        command = referee[next_command].second;
      flush_until(f.time_s);
      if (next == count) throw Stop{};
      before_shown = std::move(shown);
      shown = f;
      shown_command = command;
      shown_traces.clear();
      for (auto& [team, rx] : teams) {
        const auto recorded = log.trace(team, f.number);
        const TickTrace& t = rx->tick(f, command, recorded ? &*recorded : nullptr);
        if (f.time_s + kKeepBeforeS > summary.from_s) shown_traces.emplace_back(team, t);
      }
    });
    flush_until(summary.to_s);
  } catch (const Stop&) {
  }
  video.close();
  summary.frames_written = video.frames_written();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace vsss::reports

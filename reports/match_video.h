// `vsss replay video`: a stretch of a match as a Motion-JPEG AVI, every frame the field with the
// strategy teams' RRT trees, paths and targets (re-executed once, frame after frame, from the
// start of the match).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/clock/clock.h"
#include "core/clock/match_timing.h"
#include "replay/match_log_reader.h"
#include "reports/field_renderer.h"

namespace vsss::reports {

struct VideoOptions {
  double from_s = 0.0;
  std::optional<double> to_s;  // nullopt: the end of the log
  // Frames per second of the video, which plays in real time: at 60 (the camera's rate) every
  // log frame is shown, at 30 every other one.
  double fps = kCameraRateHz;
  FieldRenderSettings field;
};

struct VideoSummary {
  std::int64_t frames_written = 0;
  double from_s = 0.0, to_s = 0.0;
  double wall_s = 0.0;
};

// The number of video frames for [from_s, to_s) at `fps`.
std::int64_t video_frame_count(double from_s, double to_s, double fps);

// Throws std::invalid_argument on fps <= 0 or an empty range, std::runtime_error when the file
// cannot be written.
VideoSummary write_match_video(const replay::MatchLogReader& log, const std::string& path,
                               const VideoOptions& options, const Clock& clock);

}  // namespace vsss::reports

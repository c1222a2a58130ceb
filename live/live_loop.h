// The real-time loop of live play: ticks the strategy core on every new vision frame (the
// newest wins; frames that arrived during a tick are skipped and counted), sends the commands,
// follows the referee (placements for set pieces), stops every robot when vision is silent,
// on STOP and HALT and on exit, counts and drops garbage (and absurd detections, keeping the rest
// of their frame), and records the match like a simulated one, with each frame's latency from
// arrival to command written.
#pragma once
#include <netinet/in.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/clock/clock.h"
#include "core/team/team_config.h"
#include "live/command_output.h"
#include "live/endpoint.h"
#include "live/signal_watch.h"
#include "replay/match_log_writer.h"

namespace vsss::live {

struct LiveSettings {
  TeamColor team = TeamColor::Yellow;
  bool defends_positive_x = true;  // in the first half; FIRASim's default for yellow
  // Change ends when VSSReferee's gameHalf says a second half (core/referee/team_sides.h). Off
  // by default: in live play the operator decides, and FIRASim does not turn the teams round.
  bool swap_sides_at_half = false;
  std::uint64_t match_seed = 1;
  Endpoint vision;                  // FIRASim Environment packets
  std::optional<Endpoint> referee;  // VSSReferee commands; none: play (GAME_ON) from the start
  Endpoint placement;               // where placements go
  in_addr interface {};             // joins and sends multicast; INADDR_ANY: the kernel's choice
  double duration_s = 0.0;          // 0: until SIGINT or SIGTERM
  std::int64_t max_frames = 0;      // 0: no limit
  double vision_timeout_s = 0.1;    // silence after which every robot is stopped
  double safety_repeat_s = 0.1;     // zero speeds are repeated this often while stopped
  // Busy-waits for a frame from this long before it is due until this long after (0: always
  // block in poll). Waking a sleeping thread costs up to a millisecond on a busy machine; a
  // short spin around the camera's period does not, at the price of some CPU.
  double spin_window_s = 0.0015;
  bool status_line = true;
  std::size_t max_logged_garbage = 200;  // events per socket; the counts are always complete
};

struct LiveSummary {
  std::int64_t datagrams = 0;  // on the vision socket, garbage included
  std::int64_t frames_ticked = 0;
  std::int64_t frames_skipped = 0;  // valid frames superseded by a newer one before a tick
  std::int64_t frames_stale = 0;    // older than (or the same step as) a frame already used
  std::map<std::string, std::int64_t> garbage;  // "vision.not_protobuf" -> count
  std::int64_t garbage_total = 0;
  // Absurd detections taken out of frames that were used otherwise (live/packet_sanity.h).
  std::map<std::string, std::int64_t> dropped;  // "ball.not_finite" -> count
  std::int64_t dropped_total = 0;
  std::int64_t referee_commands = 0;
  std::int64_t placements_sent = 0;
  std::int64_t safety_stops = 0;  // times every robot was stopped (silence, STOP/HALT, exit)
  std::int64_t batches_sent = 0;
  std::int64_t batches_failed = 0;
  std::string stop_reason;
  int score_yellow = 0, score_blue = 0;
  std::int64_t latency_p50_ns = 0, latency_p99_ns = 0, latency_max_ns = 0;
  // Frames ticked at each horizon the world model predicted ahead by (frames: with
  // world.estimate_delay, the delay it measured plus its lead; docs/world-model.md). The place
  // played in shows here: FIRASim's timing gives 2 with the shipped configuration.
  std::map<int, std::int64_t> horizon_frames;
  std::vector<std::pair<std::string, std::int64_t>> output_counters;
};

// Plays until a signal, the duration or the frame limit; throws std::runtime_error when a
// socket cannot be opened. `log` may be null (no recording). `status` receives the status line.
LiveSummary run_live(const LiveSettings& settings, std::shared_ptr<const TeamConfig> config,
                     CommandOutput& output, replay::MatchLogWriter* log, const SignalWatch& signals,
                     const Clock& clock, std::FILE* status);

}  // namespace vsss::live

// A simulated match into a match log (replay/match_log.h): the metadata replay needs to
// re-execute it, and an observer that hands everything the match produces to the writer. The
// `vsss simulate` command and every test that needs a recorded match use these, so that what
// they record is the same.
#pragma once
#include <string>

#include "core/clock/clock.h"
#include "replay/match_log.h"
#include "replay/match_log_writer.h"
#include "sim/match_runner.h"

namespace vsss::sim {

// Seed, field, sides (each team's first-half side and change of ends, in its TeamInfo), the physics
// (`extra.physics_profile`, `physics_jitter` and the jitter's `physics_jitter_draw`), and each
// team's kind, name ("vsss (<config directory>)" for the strategy) and configuration files.
replay::MatchMetadata match_metadata(const MatchSettings& settings);

// Every frame, referee command, trace and event to `log` (whose add_* copy and return at once),
// each then passed on to `next` when there is one (a progress bar, a test's own observer).
class MatchLogRecorder final : public MatchObserver {
 public:
  explicit MatchLogRecorder(replay::MatchLogWriter& log, MatchObserver* next = nullptr)
      : log_(log), next_(next) {}
  void on_frame(const Frame& f) override;
  void on_referee(std::int64_t frame, const RefereeCommand& c) override;
  void on_trace(TeamColor team, const TickTrace& t) override;
  void on_event(const RefereeEvent& e) override;
  void on_progress(double fraction) override;

 private:
  replay::MatchLogWriter& log_;
  MatchObserver* next_;
};

// Plays the match with `settings` and records it into `path` with `meta` (match_metadata() and
// whatever the caller adds), then the final score, frame count and state hash; closes the log.
// The log is PATH.partial until then (replay/match_log_writer.h): a match that fails or is
// killed never leaves a log cut short at `path`, nor replaces one that was there.
MatchSummary record_match(const MatchSettings& settings, const replay::MatchMetadata& meta,
                          const std::string& path, const Clock& clock,
                          MatchObserver* next = nullptr,
                          const replay::LogWriterOptions& options = {});

}  // namespace vsss::sim

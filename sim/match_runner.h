// A whole simulated match: physics, the vision model, the referee and two teams, frame by
// frame at 60 Hz, as fast as the machine goes. The same settings give the same match, bit for
// bit. What happens is reported to an observer (the match log writer, a progress bar).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "sim/physics_settings.h"
#include "sim/referee.h"
#include "sim/team_controller.h"
#include "sim/vision_model.h"

namespace vsss::sim {

struct MatchSettings {
  std::uint64_t seed = 1;
  double duration_s = 600.0;  // two halves of half this
  TeamKind yellow = TeamKind::strategy();
  TeamKind blue = TeamKind::of(TeamKind::Id::Chaser);
  std::shared_ptr<const TeamConfig> yellow_config;  // for a team that runs the strategy
  std::shared_ptr<const TeamConfig> blue_config;
  VisionNoise noise;                        // off by default
  PhysicsSettings physics;                  // a profile (sim/physics_profile.h), unjittered
  std::string physics_profile = "firasim";  // the name `physics` came from, for the log
  double physics_jitter = 0.0;              // PhysicsJitter's scale, drawn from `seed`
  RefereeSettings referee;                  // half_duration_s is set from duration_s
  FieldGeometry field;
};

class MatchObserver {
 public:
  virtual ~MatchObserver() = default;
  virtual void on_frame(const Frame&) {}
  virtual void on_referee(std::int64_t /*frame*/, const RefereeCommand&) {}
  virtual void on_trace(TeamColor, const TickTrace&) {}
  virtual void on_event(const RefereeEvent&) {}
  virtual void on_progress(double /*fraction*/) {}
};

struct MatchSummary {
  Score score;
  std::map<std::string, std::map<std::string, int>> fouls;  // kind -> team colour -> count
  std::int64_t frames = 0;
  double match_s = 0.0;
  std::uint64_t final_state_hash = 0;
};

// Plays the match; `clock` only measures the strategy's ticks for the trace.
MatchSummary run_match(const MatchSettings& settings, MatchObserver* observer, const Clock& clock);

}  // namespace vsss::sim

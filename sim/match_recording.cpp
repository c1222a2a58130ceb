#include "sim/match_recording.h"

#include <fmt/core.h>

#include <tuple>

#include "sim/physics_jitter.h"

namespace vsss::sim {

replay::MatchMetadata match_metadata(const MatchSettings& s) {
  replay::MatchMetadata meta;
  meta.match_seed = s.seed;
  meta.source = "simulate";
  meta.field = s.field;
  meta.extra["duration_s"] = fmt::format("{}", s.duration_s);
  meta.extra["substeps"] = std::to_string(s.physics.substeps);
  meta.extra["physics_profile"] = s.physics_profile;
  meta.extra["physics_jitter"] = fmt::format("{}", s.physics_jitter);
  meta.extra["physics_jitter_draw"] = PhysicsJitter::draw(s.physics_jitter, s.seed).to_string();
  for (const auto& [color, kind, config] :
       {std::tuple{TeamColor::Yellow, s.yellow, s.yellow_config},
        std::tuple{TeamColor::Blue, s.blue, s.blue_config}}) {
    replay::TeamInfo info;
    info.color = color;
    info.kind = kind;
    // The referee's sides, as sim/match_runner.cpp gives them to the teams.
    const TeamSides sides = s.referee.sides(color);
    info.defends_positive_x = sides.first_half_defends_positive_x;
    info.swaps_sides_at_half = sides.swap_at_half;
    info.name =
        kind.runs_strategy() && config ? kind.name() + " (" + config->origin + ")" : kind.name();
    if (config) info.config_files = config->files;
    meta.teams.push_back(std::move(info));
  }
  return meta;
}

void MatchLogRecorder::on_frame(const Frame& f) {
  log_.add_frame(f);
  if (next_) next_->on_frame(f);
}

void MatchLogRecorder::on_referee(std::int64_t frame, const RefereeCommand& c) {
  log_.add_referee(frame, c);
  if (next_) next_->on_referee(frame, c);
}

void MatchLogRecorder::on_trace(TeamColor team, const TickTrace& t) {
  log_.add_trace(team, t);
  if (next_) next_->on_trace(team, t);
}

void MatchLogRecorder::on_event(const RefereeEvent& e) {
  // The log keeps why a foul was called after its name: "PENALTY_KICK: 2 defenders in ...".
  log_.add_event({e.frame, e.time_s, e.kind, e.team, -1, e.detail, e.reason});
  if (next_) next_->on_event(e);
}

void MatchLogRecorder::on_progress(double fraction) {
  if (next_) next_->on_progress(fraction);
}

MatchSummary record_match(const MatchSettings& settings, const replay::MatchMetadata& meta,
                          const std::string& path, const Clock& clock, MatchObserver* next,
                          const replay::LogWriterOptions& options) {
  replay::MatchLogWriter log(path, meta, options);
  MatchLogRecorder recorder(log, next);
  const MatchSummary m = run_match(settings, &recorder, clock);
  log.set_final("score_yellow", std::to_string(m.score.yellow));
  log.set_final("score_blue", std::to_string(m.score.blue));
  log.set_final("frames", std::to_string(m.frames));
  log.set_final("final_state_hash", std::to_string(m.final_state_hash));
  log.close();
  return m;
}

}  // namespace vsss::sim

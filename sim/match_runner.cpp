#include "sim/match_runner.h"

#include <algorithm>

#include "sim/physics_jitter.h"
#include "sim/physics_world.h"

namespace vsss::sim {

namespace {
std::vector<std::pair<int, Pose>> to_pairs(const std::vector<PlacedRobot>& placed) {
  std::vector<std::pair<int, Pose>> out;
  for (const PlacedRobot& p : placed) out.emplace_back(p.id, p.pose);
  return out;
}
}  // namespace

MatchSummary run_match(const MatchSettings& s, MatchObserver* observer, const Clock& clock) {
  MatchObserver none;
  MatchObserver& obs = observer ? *observer : none;
  PhysicsWorld physics(s.field,
                       PhysicsJitter::draw(s.physics_jitter, s.seed).applied_to(s.physics));
  RefereeSettings ref_settings = s.referee;
  ref_settings.half_duration_s = s.duration_s / std::max(1, ref_settings.halves);
  Referee referee(s.field, ref_settings);
  physics.set_kickoff_positions(ref_settings.blue_on_left);
  VisionNoise noise = s.noise;
  noise.seed ^= s.seed * 0x9e3779b97f4a7c15ull;
  VisionModel vision(noise);

  // Each team on the referee's sides: the first half's (blue defends -x when blue_on_left), and
  // the change of ends at half time when the referee makes it.
  auto yellow =
      make_team_controller(s.yellow, TeamColor::Yellow, ref_settings.sides(TeamColor::Yellow),
                           s.yellow_config, s.seed, clock);
  auto blue = make_team_controller(s.blue, TeamColor::Blue, ref_settings.sides(TeamColor::Blue),
                                   s.blue_config, s.seed, clock);
  const double dt = s.physics.frame_dt_s;
  const auto total_frames = static_cast<std::int64_t>(s.duration_s / dt + 0.5);

  MatchSummary summary;
  RefereeCommand last_sent;
  bool sent_any = false;
  std::int64_t n = 0;
  for (; n < total_frames && !referee.finished(); ++n) {
    const double t = static_cast<double>(n) * dt;
    const Frame perfect = physics.observe(n, t);
    const Frame frame = vision.process(perfect);
    const RefereeCommand command = referee.command();
    obs.on_frame(frame);
    if (!sent_any || !(command == last_sent)) {
      obs.on_referee(n, command);
      last_sent = command;
      sent_any = true;
    }
    for (TeamController* team : {yellow.get(), blue.get()}) {
      const TeamColor color = team == yellow.get() ? TeamColor::Yellow : TeamColor::Blue;
      for (const auto& [id, wheels] : team->tick(frame, command))
        physics.set_command(color, id, wheels);
      if (const TickTrace* trace = team->last_trace()) obs.on_trace(color, *trace);
    }
    physics.step();
    referee.update(physics, n + 1, t + dt);
    if (referee.placement_due()) {
      // The set piece's placement, from each team's own strategy or the rules' default; the
      // teams see the world as it is when the foul is called.
      const Frame now = physics.observe(n + 1, t + dt);
      auto place_for = [&](TeamController& team, TeamColor color) {
        auto placed = to_pairs(team.placement(referee.command(), now));
        return placed.empty() ? referee.default_placement(color, s.physics.robots_per_team)
                              : placed;
      };
      referee.place(physics, place_for(*yellow, TeamColor::Yellow),
                    place_for(*blue, TeamColor::Blue));
    }
    for (const RefereeEvent& e : referee.take_events()) {
      if (e.kind == "foul") summary.fouls[e.detail][to_string(e.team)]++;
      obs.on_event(e);
    }
    if (n % 600 == 0) obs.on_progress(static_cast<double>(n) / static_cast<double>(total_frames));
  }
  obs.on_progress(1.0);
  summary.score = referee.score();
  summary.frames = n;
  summary.match_s = static_cast<double>(n) * dt;
  summary.final_state_hash = physics.state_hash();
  return summary;
}

}  // namespace vsss::sim

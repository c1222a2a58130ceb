#include "cli/simulation.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <sstream>
#include <stdexcept>

#include "analysis/quality_analysis_builder.h"
#include "analysis/trace_analysis_feed.h"
#include "cli/option_values.h"
#include "core/clock/match_timing.h"
#include "platform/tsc_clock.h"
#include "replay/match_log_writer.h"
#include "sim/match_recording.h"
#include "sim/physics_jitter.h"
#include "sim/physics_profile.h"

namespace vsss::cli {

namespace {

// The most frames of camera latency --noise takes: 10 frames is 0.17 s, past any real setup.
constexpr int kMaxLatencyFrames = 10;

// "position=0.002,angle=0.01,drop=0.02,latency=1" -> VisionNoise; "camera" stands for a real
// VSSS camera pipeline's position, angle and drop figures (sim::VisionNoise::camera()), and keys
// after it override them ("camera,latency=2").
sim::VisionNoise parse_noise(const std::string& text) {
  sim::VisionNoise n;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "camera") {
      const sim::VisionNoise camera = sim::VisionNoise::camera();
      n.position_sigma_m = camera.position_sigma_m;
      n.angle_sigma_rad = camera.angle_sigma_rad;
      n.drop_probability = camera.drop_probability;
      continue;
    }
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw std::runtime_error("--noise: expected key=value, got '" + item + "'");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    double value = 0;
    try {
      value = std::stod(v);
    } catch (const std::exception&) {
      throw std::runtime_error("--noise: '" + v + "' is not a number");
    }
    const auto bad = [&](const std::string& what) {
      return std::runtime_error("--noise: " + k + "=" + v + " " + what);
    };
    if (k == "position") {
      if (!(value >= 0.0)) throw bad("is negative (a standard deviation in metres)");
      n.position_sigma_m = value;
    } else if (k == "angle") {
      if (!(value >= 0.0)) throw bad("is negative (a standard deviation in radians)");
      n.angle_sigma_rad = value;
    } else if (k == "drop") {
      if (!(value >= 0.0 && value <= 1.0)) throw bad("is not a probability in 0..1");
      n.drop_probability = value;
    } else if (k == "latency") {
      if (!(value >= 0.0 && value <= kMaxLatencyFrames) || value != static_cast<int>(value))
        throw bad(fmt::format("is not a whole number of frames in 0..{}", kMaxLatencyFrames));
      n.latency_frames = static_cast<int>(value);
    } else {
      throw std::runtime_error("--noise: unknown key '" + k + "' (position, angle, drop, latency)");
    }
  }
  return n;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// A progress bar on a terminal, when shown.
class Progress : public sim::MatchObserver {
 public:
  explicit Progress(bool shown) : shown_(shown) {}
  void on_progress(double fraction) override {
    if (!shown_) return;
    const int width = 40, filled = static_cast<int>(fraction * width);
    fmt::print(stderr, "\r[{}{}] {:3.0f}%", std::string(filled, '#'),
               std::string(width - filled, ' '), fraction * 100);
    if (fraction >= 1.0) fmt::print(stderr, "\n");
  }

 private:
  bool shown_;
};

nlohmann::ordered_json spread_json(const analysis::RobotSpread& s) {
  return {{"mean", s.mean}, {"max", s.max}};
}

// The team figures of docs/analysis.md's quality_teams, and each robot's of quality_robots; null
// where the team has no traces.
nlohmann::ordered_json quality_json(const analysis::TeamQuality& t,
                                    const std::vector<analysis::RobotQuality>& robots) {
  auto optional = [](const std::optional<double>& v) -> nlohmann::ordered_json {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json j;
  j["robots"] = t.robots;
  j["reversals_per_min"] = spread_json(t.reversals_per_min);
  j["commanded_reversals_per_min"] =
      t.commanded_reversals_per_min ? spread_json(*t.commanded_reversals_per_min) : nullptr;
  j["stuck_pct"] = t.stuck_pct ? spread_json(*t.stuck_pct) : nullptr;
  j["wall_pct"] = spread_json(t.wall_pct);
  j["stationary_near_ball_pct"] = spread_json(t.stationary_near_ball_pct);
  j["jams"] = {{"count", t.jams}, {"seconds", t.jam_s}};
  j["per_robot"] = nlohmann::ordered_json::array();
  for (const analysis::RobotQuality& r : robots) {
    if (r.team != t.team) continue;
    j["per_robot"].push_back(
        {{"robot", r.robot_id},
         {"seen_s", r.seen_s},
         {"reversals_per_min", r.reversals_per_min},
         {"commanded_reversals_per_min", optional(r.commanded_reversals_per_min)},
         {"stuck_pct", optional(r.stuck_pct)},
         {"wall_pct", r.wall_pct},
         {"stationary_near_ball_pct", r.stationary_near_ball_pct},
         {"jams", r.jams}});
  }
  return j;
}

}  // namespace

sim::MatchSettings match_settings(const SimulateOptions& o) {
  sim::MatchSettings s;
  s.seed = o.seed;
  s.duration_s = o.duration_s;
  s.yellow = parse_team_kind(o.yellow, "--yellow");
  s.blue = parse_team_kind(o.blue, "--blue");
  s.noise = parse_noise(o.noise);
  s.physics = sim::physics_profile(o.physics);
  s.physics_profile = o.physics;
  s.physics_jitter = o.physics_jitter;
  s.physics.substeps = o.substeps;
  s.referee.swap_sides_at_half = !o.no_side_swap;
  if (s.yellow.runs_strategy())
    s.yellow_config =
        std::make_shared<const TeamConfig>(load_team_config(o.yellow_config, s.field));
  if (s.blue.runs_strategy())
    s.blue_config = std::make_shared<const TeamConfig>(load_team_config(o.blue_config, s.field));
  return s;
}

SimulationResult simulate(const SimulateOptions& o) {
  const sim::MatchSettings s = match_settings(o);
  replay::MatchMetadata meta = sim::match_metadata(s);
  meta.created_utc = utc_now();
  meta.extra["noise"] = o.noise;
  // The quality, role and timing figures from the match as it is played: the analysis' own
  // builders, so they are those `vsss report` finds in the log.
  analysis::QualityAnalysisBuilder quality({}, s.field, s.physics.frame_dt_s);
  analysis::RoleAnalysisBuilder roles({}, s.physics.frame_dt_s);
  analysis::TimingAnalysisBuilder timing({});
  analysis::QualityFeed<analysis::TraceAnalysisFeed<Progress>> observer(
      quality, roles, timing, !o.json && isatty(STDERR_FILENO));
  TscClock clock;
  const auto t0 = std::chrono::steady_clock::now();
  SimulationResult r;
  replay::LogWriterOptions output;
  output.option = "--out";
  output.replace = o.force;
  r.match = sim::record_match(s, meta, o.out, clock, &observer, output);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.quality = quality.finish();
  r.roles = roles.finish();
  r.timing = timing.finish();
  return r;
}

nlohmann::ordered_json result_json(const SimulationResult& r, const std::string& log) {
  const sim::MatchSummary& m = r.match;
  nlohmann::ordered_json j;
  j["score"] = {{"yellow", m.score.yellow}, {"blue", m.score.blue}};
  j["fouls"] = nlohmann::json::object();
  for (const auto& [kind, teams] : m.fouls)
    for (const auto& [team, count] : teams) j["fouls"][kind][team] = count;
  j["frames"] = m.frames;
  j["match_s"] = m.match_s;
  j["wall_s"] = r.wall_s;
  j["real_time_factor"] = r.real_time_factor();
  // Measured like wall_s, so beside it: everything after final_state_hash is decided.
  j["tick_ms"] = nlohmann::ordered_json::object();
  for (const analysis::PartTiming& p : r.timing.parts)
    if (p.part == "tick" && p.us.count > 0) {
      std::int64_t over = 0;
      for (const analysis::TickBreakdown& b : r.timing.over_budget) over += b.team == p.team;
      j["tick_ms"][to_string(p.team)] = {{"median", p.us.median / 1000.0},
                                         {"p99", p.us.p99 / 1000.0},
                                         {"max", p.us.max / 1000.0},
                                         {"over_budget", over}};
    }
  j["final_state_hash"] = m.final_state_hash;
  j["game_on_s"] = r.quality.game_on_s;
  j["quality"] = nlohmann::ordered_json::object();
  for (const analysis::TeamQuality& t : r.quality.teams)
    j["quality"][to_string(t.team)] = quality_json(t, r.quality.robots);
  j["roles"] = nlohmann::ordered_json::object();
  for (const analysis::TeamSwitchRate& t : r.roles.rates)
    j["roles"][to_string(t.team)] = {{"switches", t.switches},
                                     {"switches_per_min", t.switches_per_min},
                                     {"flickers", t.flickers}};
  j["log"] = log;
  return j;
}

void add_simulate_options(CLI::App& cmd, SimulateOptions& o) {
  cmd.add_option("--seed", o.seed, "Match seed (planner, vision noise)")->check(seed_value());
  cmd.add_option("--duration", o.duration_s, "Match length in seconds (two halves; a day at most)")
      ->check(finite_in(kCameraPeriodS, kMaxMatchS, "s"));
  cmd.add_option("--yellow", o.yellow, TeamKind::names());
  cmd.add_option("--blue", o.blue, TeamKind::names());
  cmd.add_option("--yellow-config", o.yellow_config,
                 "Configuration directory of a vsss yellow team");
  cmd.add_option("--blue-config", o.blue_config, "Configuration directory of a vsss blue team");
  cmd.add_option(
      "--noise", o.noise,
      fmt::format("Vision noise: position=SIGMA_M,angle=SIGMA_RAD,drop=P,latency=FRAMES "
                  "(0..{}); camera stands for 2 mm, 0.02 rad, 2 % drops, and takes overrides "
                  "(camera,latency=2)",
                  kMaxLatencyFrames));
  std::string profiles;
  for (const std::string& n : sim::physics_profile_names())
    profiles += (profiles.empty() ? "" : " | ") + n;
  cmd.add_option("--physics", o.physics, "Physics profile: " + profiles + " (docs/physics.md)");
  cmd.add_option("--physics-jitter", o.physics_jitter,
                 fmt::format("Per-match physics variation, 0 (none) to {}; 1 = motor +-15 %, "
                             "braking +-20 %, robot mass +-15 %, ball rolling +-15 %, ball "
                             "restitution +-0.1 (docs/physics.md)",
                             sim::PhysicsJitter::kMaxScale))
      ->check(finite_in(0.0, sim::PhysicsJitter::kMaxScale, ""));
  cmd.add_option("--substeps", o.substeps, "Physics substeps per frame")->check(CLI::Range(1, 64));
  cmd.add_option("--out", o.out,
                 "Match log to write (.vsslog); written as LOG.partial and renamed when the match "
                 "is over")
      ->required();
  add_force_flag(cmd, o.force, "an existing --out log");
  cmd.add_flag("--no-side-swap", o.no_side_swap,
               "Play every half on the first half's ends (the rules change ends at half time; "
               "matches simulated before the change did not)");
  cmd.add_flag("--json", o.json, "Print the summary as one JSON object");
}

SimulateOptions parse_simulate_options(const std::vector<std::string>& args) {
  SimulateOptions o;
  CLI::App app{"simulate", "simulate"};
  add_simulate_options(app, o);
  // CLI11 takes a vector of arguments last first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw std::runtime_error(std::string("simulate: ") + e.what());
  }
  return o;
}

}  // namespace vsss::cli

// A short simulated match recorded into a log once per test program: both teams play the
// strategy (so both sides are drawn and re-executed), and one goal event is staged at a known
// frame so that the report has a goal to snapshot.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/clock/clock.h"
#include "replay/match_log_reader.h"
#include "replay/match_log_writer.h"
#include "sim/match_recording.h"
#include "sim/physics_profile.h"
#include "tests/support/config_overrides.h"
#include "tests/support/temp_dir.h"

namespace vsss::reports::testing {

inline constexpr double kMatchS = 12.0;
inline constexpr std::int64_t kStagedGoalFrame = 400;

// Adds the staged goal to the log the match is recorded in.
class StagedGoal final : public sim::MatchObserver {
 public:
  explicit StagedGoal(replay::MatchLogWriter& log) : log_(log) {}
  void on_frame(const Frame& f) override {
    if (f.number == kStagedGoalFrame)
      log_.add_event({f.number, f.time_s, "goal", TeamColor::Blue, -1, "0-1", ""});
  }

 private:
  replay::MatchLogWriter& log_;
};

// The directory of this process's files, removed at exit.
inline const std::filesystem::path& test_dir() {
  static const vsss::test::TempDir dir("vsss-reports-test");
  return dir.path();
}

inline const std::string& simulated_log_path() {
  static const std::string path = [] {
    const std::string p = (test_dir() / "match.vsslog").string();
    sim::MatchSettings s;
    s.seed = 3;
    s.duration_s = kMatchS;
    s.yellow = s.blue = TeamKind::strategy();
    // RRT all the way (no univector field near the ball): the figures draw RRT trees.
    s.yellow_config = std::make_shared<const TeamConfig>(vsss::test::rrt_only_config(s.field));
    s.blue_config = s.yellow_config;
    // The figures need RRT trees on both sides: the strategy, tuned to the simulator before its
    // FIRASim calibration, grows them in these 12 s with that physics (with the calibrated one
    // one team grows none yet). Reports are the subject here, not physics.
    s.physics = sim::physics_profile("legacy");
    s.physics_profile = "legacy";
    replay::MatchLogWriter log(p, sim::match_metadata(s));
    StagedGoal goal(log);
    sim::MatchLogRecorder recorder(log, &goal);
    const SteadyClock clock;
    sim::run_match(s, &recorder, clock);
    log.close();
    return p;
  }();
  return path;
}

inline const replay::MatchLogReader& simulated_log() {
  static const replay::MatchLogReader log = replay::MatchLogReader::open(simulated_log_path());
  return log;
}

}  // namespace vsss::reports::testing

// Synthetic matches for the match log's tests and benchmarks (and anyone needing a plausible
// log without running the simulator): frames and traces shaped like a real VSSS match, random
// but reproducible from a seed. Per team tick: 3 robots, 8 to 12 ticked nodes each, 0 to 4 RRT
// calls with paths of 2 to 10 points, a role switch every couple of seconds.
#pragma once
#include <cstdint>
#include <random>

#include "core/clock/match_timing.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/match_log.h"

namespace vsss::replay {

struct SyntheticMatchOptions {
  std::uint64_t seed = 1;
  int robots_per_team = 3;
  double frame_rate_hz = kCameraRateHz;
  // Values a log must keep exactly although they are awkward: -0.0, NaN and infinities in
  // commands and frames, lost robots, robots without velocity. NaN makes operator== false.
  bool edge_cases = false;
};

class SyntheticMatch {
 public:
  explicit SyntheticMatch(SyntheticMatchOptions options = {});

  MatchMetadata metadata() const;
  // Call with consecutive numbers: the world moves on by one frame each time.
  Frame next_frame();
  // The trace of one team's tick on the last frame.
  TickTrace trace(TeamColor team);

 private:
  double uniform(double lo, double hi);
  int uniform_int(int lo, int hi);
  bool chance(double p);
  Vec2 field_point();
  // The parts of a tick's trace, drawn in this order; `ti` is the team's index in roles_.
  void add_role_switches(int ti, TickTrace& t);
  RobotTrace robot_trace(int ti, int robot);
  void add_rrt_calls(TeamColor team, TickTrace& t);

  SyntheticMatchOptions options_;
  std::mt19937_64 rng_;
  Frame frame_;
  std::int64_t next_number_ = 0;
  Role roles_[2][8] = {};
};

}  // namespace vsss::replay

// Re-execution: the strategy core run again over the frames and referee commands of a match log
// (docs/architecture.md, contracts 1 and 4). Because the core is deterministic, a team rebuilt from
// the log's configuration files, match seed and sides (replay/recorded_sides.h: the first
// half's side and the change of ends at half time) decides exactly what it recorded; verify
// checks that, diff runs another configuration over the same inputs, and inspect regenerates
// what the log does not store (the vertices of every RRT tree).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/clock/clock.h"
#include "core/team/team.h"
#include "core/trace/trace_diff.h"
#include "replay/match_log_reader.h"

namespace vsss::replay {

// The team of `color` in the metadata, or nullptr.
const TeamInfo* find_team(const MatchMetadata& meta, TeamColor color);
// The colours of the teams that ran the strategy core (TeamInfo::runs_strategy()), yellow
// first.
std::vector<TeamColor> strategy_teams(const MatchMetadata& meta);
// The configuration a team ran with, rebuilt from the log's copy of its files. Throws
// std::runtime_error when the log has no strategy team of that colour, ConfigError when the
// files do not load.
std::shared_ptr<const TeamConfig> recorded_config(const MatchMetadata& meta, TeamColor color);

// The inputs of a match as recorded: every readable frame from the first up to a last one, and
// the referee commands. Loaded once and shared by the re-execution of each team.
class RecordedInputs {
 public:
  // `last_frame` < 0: up to the log's last complete frame.
  static RecordedInputs load(const MatchLogReader& log, std::int64_t last_frame = -1);

  const std::vector<Frame>& frames() const { return frames_; }
  // The command in force at `frame` (the last one sent at or before it; HALT before the first).
  RefereeCommand referee_at(std::int64_t frame) const;
  // Frame numbers missing between the first and the last frame loaded (damage).
  std::int64_t missing_frames() const { return missing_; }

 private:
  std::vector<Frame> frames_;
  std::vector<std::pair<std::int64_t, RefereeCommand>> referee_;
  std::int64_t missing_ = 0;
};

// One team of a log re-executed: a fresh Team (so its world model and coach start as they did at
// frame 0), fed one recorded frame after the other.
class Reexecution {
 public:
  // `config` null: the recorded configuration.
  Reexecution(const MatchMetadata& meta, TeamColor color, std::shared_ptr<const TeamConfig> config,
              bool keep_rrt_trees, const Clock& clock);

  // `recorded`: the trace the log holds for this frame, or nullptr. Its commands, which moved
  // the robots of the recorded frames after this one, are what the world model takes as sent
  // (Team::sent_instead): where the re-execution decides otherwise, its world still follows the
  // record and the difference stays in the frames it decided otherwise, instead of shifting the
  // measured delay and every prediction after them.
  const TickTrace& tick(const Frame& frame, const RefereeCommand& referee,
                        const TickTrace* recorded);
  const Team& team() const { return team_; }
  Team& team() { return team_; }

 private:
  Team team_;
  std::vector<SentCommand> sent_;  // reused each tick
};

// verify: every decision of every strategy team re-executed and compared with the recorded one.
struct Divergence {
  std::int64_t frame = 0;
  TeamColor team = TeamColor::None;
  TraceDifference difference;
};

struct VerifyResult {
  std::vector<TeamColor> teams;      // the strategy teams checked
  std::int64_t frames_checked = 0;   // recorded ticks compared, all teams together
  std::int64_t frames_replayed = 0;  // frames the slowest team ticked
  std::int64_t traces_missing = 0;   // frames ticked without a recorded trace to compare (damage)
  std::optional<Divergence> first;   // the earliest divergence over all teams
  // Why the log does not show that its decisions re-execute although none diverged, one
  // sentence each: a strategy team none of whose decisions could be compared (a log cut short,
  // its frames or traces gone), a team whose traces the log announces (meta traced.<colour>)
  // but holds none of.
  std::vector<std::string> unverified;
  double wall_s = 0.0;

  // Every team's decisions compared, at least one, and all re-executed identically.
  bool ok() const { return !first && unverified.empty() && frames_checked > 0; }
};

// The strategy teams re-execute side by side, each on a thread of its own with a SteppingClock
// of its own (durations are not decisions).
VerifyResult verify(const MatchLogReader& log, const RecordedInputs& inputs);

// diff: a team re-executed with another configuration over the same frames. The world is the
// recorded one whatever the team decides, so each frame's difference stands on its own.
struct DiffRange {
  std::int64_t first_frame = 0, last_frame = 0;  // inclusive
  TraceDifference first;                         // at first_frame
};

struct DiffResult {
  TeamColor team = TeamColor::None;
  std::int64_t frames_compared = 0;
  std::int64_t frames_different = 0;
  std::int64_t role_changes = 0;         // frames where the roles or the switches differ
  std::int64_t node_status_changes = 0;  // frames where some robot ticked other nodes/statuses
  std::int64_t command_changes = 0;      // frames where some wheel command differs
  std::vector<DiffRange> ranges;         // contiguous frames with differences, in frame order
};

DiffResult diff(const MatchLogReader& log, const RecordedInputs& inputs, TeamColor team,
                std::shared_ptr<const TeamConfig> config, const Clock& clock);

// inspect: the team re-executed from the first frame up to `frame` with every RRT tree kept.
// Nullopt when the log does not hold that frame.
std::optional<TickTrace> regenerate(const MatchLogReader& log, TeamColor team, std::int64_t frame,
                                    const Clock& clock);
// The same for several frames at once (one re-execution up to the last of them): the traces of
// the frames the log holds, by frame number, RRT trees included.
std::map<std::int64_t, TickTrace> regenerate(const MatchLogReader& log, TeamColor team,
                                             const std::vector<std::int64_t>& frames,
                                             const Clock& clock);

// inspect's fast path. Re-executing from the first frame costs about a second at the end of a
// full match; most of the team's memory is short (the world model forgets every frame older than
// world.memory_frames(), one second by default, and restarts at each referee command; the coach's
// whole state is in the record), so a fresh team resumed a few seconds before the frame usually
// decides exactly what was recorded. The warm start begins no later than `settle_frames` before
// the frame, and no later than the referee command in force and the last set piece (the world
// model times commands and remembers which set piece GAME_ON restarts).
std::int64_t warm_start_frame(const std::vector<std::pair<std::int64_t, RefereeCommand>>& referee,
                              std::int64_t frame, std::int64_t settle_frames = 120);

struct Regeneration {
  TickTrace trace;              // the frame's trace, RRT trees included
  std::int64_t from_frame = 0;  // the first frame re-executed
  bool warm = false;            // resumed from the record rather than started at the first frame
  std::int64_t frames_ticked = 0;
};

// The trace of `frame` re-executed with every RRT tree, from a warm start when its decisions at
// `frame` equal the recorded ones (checked with first_difference), from the log's first frame
// otherwise. When warm_start_frame() is more than quick_when_further_than frames further back
// than the quick start (a long GAME_ON, a live friendly without a referee), the quick start
// (quick_start_frames(), 2 s by default) is tried first, under the same check. Every start
// ticks with the recorded commands as sent (Reexecution::tick), so a decision that differs in
// the first frames after the start, before the trees have settled, does not shift the world.
// Opens the log at `path` itself, reading only the frames it needs. Nullopt when the log holds
// no complete frame `frame` or no strategy team of that colour.
struct WarmStartSettings {
  // The quick start, and the least any start settles; never less than the recorded
  // configuration's world.memory_frames() (quick_start_frames).
  std::int64_t settle_frames = 120;
  // A failed quick try costs its frames again; it fails seldom (1 in 54 and 1 in 85 regenerations
  // on two 600 s matches, docs/replay.md), so it is tried whenever it saves more than this.
  std::int64_t quick_when_further_than = 100;  // frames beyond settle_frames
};
// How far before the frame the quick warm start begins: settle_frames, and at least the world
// model's memory, whose frames before the start prime it (Team::observe) with the recorded
// commands, as the delay estimate (core/world/delay_estimator.h) needs.
std::int64_t quick_start_frames(const WarmStartSettings& warm, const TeamConfig& config);
std::optional<Regeneration> regenerate_at(const std::string& path, TeamColor team,
                                          std::int64_t frame, const Clock& clock,
                                          const WarmStartSettings& warm = {});

}  // namespace vsss::replay

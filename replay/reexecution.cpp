#include "replay/reexecution.h"
#include "core/clock/match_timing.h"
#include "replay/recorded_sides.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace vsss::replay {

namespace {

// Thrown from inside the reader's scans to end them early: the reader lets callers' exceptions
// through, and a scan has no other way to stop.
struct StopScan {};

std::string color_name(TeamColor c) {
  return to_string(c);
}

bool same_roles(const TickTrace& a, const TickTrace& b) {
  if (a.switches != b.switches || a.robots.size() != b.robots.size()) return false;
  for (std::size_t i = 0; i < a.robots.size(); ++i)
    if (a.robots[i].robot_id != b.robots[i].robot_id || a.robots[i].role != b.robots[i].role)
      return false;
  return true;
}

// Durations aside: which nodes ran, in which order, with which result.
bool same_nodes(const TickTrace& a, const TickTrace& b) {
  if (a.robots.size() != b.robots.size()) return false;
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const auto& x = a.robots[i].nodes;
    const auto& y = b.robots[i].nodes;
    if (x.size() != y.size() || a.robots[i].halted != b.robots[i].halted) return false;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k].node_id != y[k].node_id || x[k].status != y[k].status) return false;
  }
  return true;
}

bool same_commands(const TickTrace& a, const TickTrace& b) {
  if (a.robots.size() != b.robots.size()) return false;
  for (std::size_t i = 0; i < a.robots.size(); ++i)
    if (!(a.robots[i].command == b.robots[i].command)) return false;
  return true;
}

// Walks the recorded traces of `team` in frame order, ticking `rx` on every loaded frame up to
// each one (frames without a trace are still ticked: the team ticked them when it played), and
// calls `compare(recorded, reexecuted)`; compare returns false to stop. Returns the frames
// ticked.
template <typename Compare>
std::int64_t run_against_recorded(const MatchLogReader& log, const RecordedInputs& inputs,
                                  TeamColor team, Reexecution& rx, std::int64_t& missing,
                                  Compare&& compare) {
  const auto& frames = inputs.frames();
  std::size_t i = 0;
  try {
    log.for_each_trace(team, [&](const TickTrace& recorded) {
      for (; i < frames.size() && frames[i].number < recorded.frame_number; ++i) {
        rx.tick(frames[i], inputs.referee_at(frames[i].number), nullptr);
        ++missing;
      }
      if (i == frames.size() || frames[i].number != recorded.frame_number) return;
      const TickTrace& actual = rx.tick(frames[i], inputs.referee_at(frames[i].number), &recorded);
      ++i;
      if (!compare(recorded, actual)) throw StopScan{};
    });
  } catch (const StopScan&) {
  }
  return static_cast<std::int64_t>(i);
}

}  // namespace

const TeamInfo* find_team(const MatchMetadata& meta, TeamColor color) {
  for (const TeamInfo& t : meta.teams)
    if (t.color == color) return &t;
  return nullptr;
}

std::vector<TeamColor> strategy_teams(const MatchMetadata& meta) {
  std::vector<TeamColor> out;
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
    if (const TeamInfo* t = find_team(meta, c); t && t->runs_strategy()) out.push_back(c);
  return out;
}

std::shared_ptr<const TeamConfig> recorded_config(const MatchMetadata& meta, TeamColor color) {
  const TeamInfo* t = find_team(meta, color);
  if (!t || !t->runs_strategy())
    throw std::runtime_error("the log has no strategy team playing " + color_name(color));
  return std::make_shared<const TeamConfig>(team_config_from_files(
      t->config_files, "the log's " + color_name(color) + " team", meta.field));
}

RecordedInputs RecordedInputs::load(const MatchLogReader& log, std::int64_t last_frame) {
  RecordedInputs in;
  in.referee_ = log.referee_commands();
  const std::int64_t last = last_frame < 0 ? log.last_frame() : last_frame;
  if (log.frame_count() > 0)
    in.frames_.reserve(
        static_cast<std::size_t>(std::min(last, log.last_frame()) - log.first_frame() + 1));
  try {
    log.for_each_frame([&](const Frame& f) {
      if (f.number > last) throw StopScan{};
      if (!in.frames_.empty()) in.missing_ += f.number - in.frames_.back().number - 1;
      in.frames_.push_back(f);
    });
  } catch (const StopScan&) {
  }
  return in;
}

RefereeCommand RecordedInputs::referee_at(std::int64_t frame) const {
  // The last command sent at or before `frame`.
  auto it = std::upper_bound(referee_.begin(), referee_.end(), frame,
                             [](std::int64_t f, const auto& entry) { return f < entry.first; });
  return it == referee_.begin() ? RefereeCommand{} : std::prev(it)->second;
}

namespace {

// The team as it played: its colour, seed and sides; the swap makes it follow the recorded
// referee commands' halves as it did in the match.
TeamSetup recorded_setup(const MatchMetadata& meta, TeamColor color, bool keep_rrt_trees) {
  const TeamSides sides = recorded_sides(meta, color);
  TeamSetup setup{color, sides.first_half_defends_positive_x, meta.match_seed, keep_rrt_trees};
  setup.swap_sides_at_half = sides.swap_at_half;
  return setup;
}

}  // namespace

Reexecution::Reexecution(const MatchMetadata& meta, TeamColor color,
                         std::shared_ptr<const TeamConfig> config, bool keep_rrt_trees,
                         const Clock& clock)
    : team_(config ? std::move(config) : recorded_config(meta, color),
            recorded_setup(meta, color, keep_rrt_trees), clock) {}

namespace {

// The commands a recorded tick sent.
void recorded_commands(const TickTrace& t, std::vector<SentCommand>& out) {
  out.clear();
  for (const RobotTrace& r : t.robots) out.push_back({r.robot_id, r.command});
}

}  // namespace

const TickTrace& Reexecution::tick(const Frame& frame, const RefereeCommand& referee,
                                   const TickTrace* recorded) {
  const TickTrace& t = team_.tick(frame, referee);
  if (recorded) {
    recorded_commands(*recorded, sent_);
    team_.sent_instead(frame.number, sent_);
  }
  return t;
}

namespace {

// Why none of `team`'s recorded decisions could be compared.
std::string nothing_compared(const MatchLogReader& log, TeamColor team) {
  const std::string c = color_name(team);
  if (log.trace_count(team) == 0) return c + ": the log holds no " + c + " trace to compare";
  if (log.frame_count() == 0)
    return c +
           ": no decision compared, the log holds no complete frame (a frame row with the "
           "trace of every traced team)";
  return c + ": no decision compared, none of its traces is on a complete frame";
}

// The teams the log says are traced (meta traced.<colour>) of which it holds no trace: their
// ticks were lost, and with them every frame is incomplete.
void announced_without_traces(const MatchLogReader& log, std::vector<std::string>& out) {
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    if (!log.traced(team) || log.trace_count(team) > 0) continue;
    const std::string c = color_name(team);
    out.push_back(c + ": the log announces " + c + "'s traces (meta traced." + c +
                  ") but holds none");
  }
}

}  // namespace

VerifyResult verify(const MatchLogReader& log, const RecordedInputs& inputs) {
  VerifyResult r;
  const auto t0 = std::chrono::steady_clock::now();
  r.teams = strategy_teams(log.metadata());
  announced_without_traces(log, r.unverified);
  // What one team's re-execution found; the teams run side by side, each on a thread, with a
  // clock and a Reexecution of its own (the reader and the inputs are only read), and their
  // findings are merged in team order: the answer is the one a team-after-team run gave.
  struct TeamRun {
    std::int64_t checked = 0, replayed = 0, missing = 0;
    std::optional<Divergence> first;
  };
  const std::size_t n = r.teams.size();
  std::vector<SteppingClock> clocks(n);  // durations are not decisions
  std::vector<std::unique_ptr<Reexecution>> runs;
  // Built here, one after the other: building a team sets OMPL's (global) log level.
  for (std::size_t i = 0; i < n; ++i)
    runs.push_back(
        std::make_unique<Reexecution>(log.metadata(), r.teams[i], nullptr, false, clocks[i]));
  std::vector<TeamRun> found(n);
  const auto run = [&](std::size_t i) {
    TeamRun& out = found[i];
    out.replayed =
        run_against_recorded(log, inputs, r.teams[i], *runs[i], out.missing,
                             [&](const TickTrace& recorded, const TickTrace& actual) {
                               ++out.checked;
                               auto d = first_difference(recorded, actual);
                               if (!d) return true;
                               out.first = Divergence{recorded.frame_number, r.teams[i], *d};
                               return false;
                             });
  };
  std::vector<std::future<void>> others;
  for (std::size_t i = 1; i < n; ++i) others.push_back(std::async(std::launch::async, run, i));
  if (n > 0) run(0);
  for (auto& f : others) f.get();
  for (std::size_t i = 0; i < n; ++i) {
    const TeamColor team = r.teams[i];
    const TeamRun& t = found[i];
    r.frames_checked += t.checked;
    r.traces_missing += t.missing;
    r.frames_replayed = std::max(r.frames_replayed, t.replayed);
    if (t.first && (!r.first || t.first->frame < r.first->frame)) r.first = t.first;
    // A team announced without traces has its sentence already.
    const bool announced_without = log.traced(team) && log.trace_count(team) == 0;
    if (t.checked == 0 && !announced_without) r.unverified.push_back(nothing_compared(log, team));
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

DiffResult diff(const MatchLogReader& log, const RecordedInputs& inputs, TeamColor team,
                std::shared_ptr<const TeamConfig> config, const Clock& clock) {
  DiffResult r;
  r.team = team;
  Reexecution rx(log.metadata(), team, std::move(config), false, clock);
  std::int64_t missing = 0;
  run_against_recorded(log, inputs, team, rx, missing,
                       [&](const TickTrace& recorded, const TickTrace& actual) {
                         ++r.frames_compared;
                         auto d = first_difference(recorded, actual);
                         if (!d) return true;
                         ++r.frames_different;
                         if (!same_roles(recorded, actual)) ++r.role_changes;
                         if (!same_nodes(recorded, actual)) ++r.node_status_changes;
                         if (!same_commands(recorded, actual)) ++r.command_changes;
                         const std::int64_t n = recorded.frame_number;
                         if (!r.ranges.empty() && r.ranges.back().last_frame == n - 1)
                           r.ranges.back().last_frame = n;
                         else
                           r.ranges.push_back({n, n, *d});
                         return true;
                       });
  return r;
}

std::optional<TickTrace> regenerate(const MatchLogReader& log, TeamColor team, std::int64_t frame,
                                    const Clock& clock) {
  auto traces = regenerate(log, team, std::vector<std::int64_t>{frame}, clock);
  if (traces.empty()) return std::nullopt;
  return std::move(traces.begin()->second);
}

std::map<std::int64_t, TickTrace> regenerate(const MatchLogReader& log, TeamColor team,
                                             const std::vector<std::int64_t>& frames,
                                             const Clock& clock) {
  std::map<std::int64_t, TickTrace> out;
  std::vector<std::int64_t> wanted;
  for (std::int64_t f : frames)
    if (f >= log.first_frame() && f <= log.last_frame()) wanted.push_back(f);
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  if (wanted.empty()) return out;
  // Frames are streamed rather than loaded: each is needed only once.
  const auto referee = log.referee_commands();
  Reexecution rx(log.metadata(), team, nullptr, true, clock);
  std::size_t next_command = 0, next_wanted = 0;
  RefereeCommand command;
  try {
    log.for_each_frame([&](const Frame& f) {
      while (next_wanted < wanted.size() && wanted[next_wanted] < f.number) ++next_wanted;
      if (next_wanted == wanted.size()) throw StopScan{};
      for (; next_command < referee.size() && referee[next_command].first <= f.number;
           ++next_command)
        command = referee[next_command].second;
      const auto recorded = log.trace(team, f.number);
      const TickTrace& t = rx.tick(f, command, recorded ? &*recorded : nullptr);
      if (f.number == wanted[next_wanted]) out.emplace(f.number, t);
    });
  } catch (const StopScan&) {
  }
  return out;
}

std::int64_t warm_start_frame(const std::vector<std::pair<std::int64_t, RefereeCommand>>& referee,
                              std::int64_t frame, std::int64_t settle_frames) {
  std::int64_t start = frame - settle_frames;
  std::optional<RefereeCommand> previous;
  std::int64_t run_start = 0;  // where the run of repeats of the current command began
  std::optional<std::int64_t> set_piece_start;  // the same for the last set piece
  for (const auto& [at, command] : referee) {
    if (at > frame) break;
    if (!previous || !same_command(*previous, command)) run_start = at;
    previous = command;
    if (is_set_piece(command.foul)) set_piece_start = run_start;
  }
  if (previous) start = std::min(start, run_start);
  if (set_piece_start) start = std::min(start, *set_piece_start);
  return start;
}

namespace {

// The coach's state just before `from`, from the recorded traces of `log` (which must reach back
// min_role_time_s before it): each robot's role at from - 1 and when it took it. Nullopt when the
// record does not reach back far enough or lacks the trace.
std::optional<std::vector<RoleSince>> recorded_roles(const MatchLogReader& log, TeamColor team,
                                                     std::int64_t from, double min_role_time_s) {
  const auto before = log.trace(team, from - 1);
  if (!before) return std::nullopt;
  std::vector<RoleSince> roles;
  for (const RobotTrace& r : before->robots)
    roles.push_back({r.robot_id, r.role, -std::numeric_limits<double>::infinity()});
  // Only a switch within min_role_time_s still restrains the coach; an older one is as good as
  // none.
  const double horizon_s = before->time_s - min_role_time_s;
  std::vector<bool> found(roles.size(), false);
  for (std::int64_t f = from - 1;; --f) {
    const auto t = f == from - 1 ? before : log.trace(team, f);
    if (!t) return std::nullopt;  // a gap: the last switch cannot be known
    for (auto it = t->switches.rbegin(); it != t->switches.rend(); ++it)
      for (std::size_t i = 0; i < roles.size(); ++i)
        if (!found[i] && roles[i].robot_id == it->robot_id) {
          found[i] = true;
          roles[i].since_s = t->time_s;
        }
    if (t->time_s < horizon_s) break;
    if (f <= log.first_frame()) return std::nullopt;
  }
  return roles;
}

// Ticks `rx` over the frames of `log` from `from` to `frame`; the trace of `frame`. The frames
// from `prime_from` to `from` only prime its world model, with the commands the record shows.
std::optional<TickTrace> tick_through(const MatchLogReader& log, Reexecution& rx,
                                      std::int64_t prime_from, std::int64_t from,
                                      std::int64_t frame, std::int64_t& ticked) {
  std::optional<TickTrace> out;
  std::vector<SentCommand> sent;
  try {
    log.for_each_frame([&](const Frame& f) {
      if (f.number < prime_from) return;
      if (f.number < from) {
        sent.clear();
        if (const auto t = log.trace(rx.team().setup().color, f.number))
          recorded_commands(*t, sent);
        rx.team().observe(f, log.referee_at(f.number), sent);
        return;
      }
      if (f.number > frame) throw StopScan{};
      const auto recorded = log.trace(rx.team().setup().color, f.number);
      const TickTrace& t = rx.tick(f, log.referee_at(f.number), recorded ? &*recorded : nullptr);
      ++ticked;
      if (f.number == frame) {
        out = t;
        throw StopScan{};
      }
    });
  } catch (const StopScan&) {
  }
  return out;
}

}  // namespace

std::int64_t quick_start_frames(const WarmStartSettings& warm, const TeamConfig& config) {
  return std::max<std::int64_t>(warm.settle_frames, config.world.memory_frames());
}

std::optional<Regeneration> regenerate_at(const std::string& path, TeamColor team,
                                          std::int64_t frame, const Clock& clock,
                                          const WarmStartSettings& warm) {
  // What was recorded at the frame, and the referee commands (always read whole).
  const MatchLogReader head = MatchLogReader::open(path, ReadWindow{frame, frame});
  const auto recorded = head.trace(team, frame);
  if (!recorded || !head.frame(frame) || head.last_frame() != frame) return std::nullopt;
  const auto config = recorded_config(head.metadata(), team);
  const double min_role_time_s = config->coach.min_role_time_s;
  WarmStartSettings settle = warm;
  settle.settle_frames = quick_start_frames(warm, *config);

  // The start that sees the referee command in force and the last set piece begin, and, when
  // that is far back, first a start only settle_frames before: the commands' timing matters
  // to few decisions (the restart of a set piece), and the check below says whether it did here.
  // (A failed quick try costs its frames again, so it is tried only when it saves many.)
  const std::int64_t safe = warm_start_frame(head.referee_commands(), frame, settle.settle_frames);
  std::vector<std::int64_t> starts;
  if (safe < frame - settle.settle_frames - settle.quick_when_further_than)
    starts.push_back(frame - settle.settle_frames);
  starts.push_back(safe);
  // A second of frames at 60 Hz before the start, for the coach's last switches; more is read
  // when the log's frames come slower.
  // ... and the world model's memory, which the frames before the start prime
  // (Team::observe).
  const std::int64_t prime = config->world.memory_frames();
  const std::int64_t lookback = std::max<std::int64_t>(
      prime, static_cast<std::int64_t>(std::ceil(min_role_time_s * kCameraRateHz * 2.0)) + 2);
  if (starts.back() > 0) {
    const MatchLogReader window =
        MatchLogReader::open(path, ReadWindow{starts.back() - lookback, frame});
    for (const std::int64_t from : starts) {
      if (from - 1 < window.first_frame()) continue;
      const auto roles = recorded_roles(window, team, from, min_role_time_s);
      if (!roles) continue;
      Reexecution rx(window.metadata(), team, config, true, clock);
      rx.team().resume_roles(*roles);
      Regeneration r;
      r.from_frame = from;
      r.warm = true;
      auto t = tick_through(window, rx, std::max(window.first_frame(), from - prime), from, frame,
                            r.frames_ticked);
      if (t && !first_difference(*recorded, *t)) {
        r.trace = std::move(*t);
        return r;
      }
    }
  }
  // The warm start did not reproduce the record (or could not be made): the whole match.
  const MatchLogReader whole =
      MatchLogReader::open(path, ReadWindow{std::numeric_limits<std::int64_t>::min(), frame});
  Reexecution rx(whole.metadata(), team, config, true, clock);
  Regeneration r;
  r.from_frame = whole.first_frame();
  auto t = tick_through(whole, rx, r.from_frame, r.from_frame, frame, r.frames_ticked);
  if (!t) return std::nullopt;
  r.trace = std::move(*t);
  return r;
}

}  // namespace vsss::replay

// The whole match at a glance, for the viewer's timeline: the frames of goals, fouls, referee
// commands, role switches (per team, with the coach's reason) and ticks over the budget, and the
// tick time of every frame. Built from the recorded traces in one pass, so that jumping to the
// next event never re-reads the log.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/clock/match_timing.h"
#include "replay/replay.h"

namespace vsss::view {

struct TimelineSwitch {
  std::int64_t frame = 0;
  int robot = -1;
  Role from = Role::Goalkeeper, to = Role::Goalkeeper;
  std::string reason;
};

struct TeamTimeline {
  std::vector<TimelineSwitch> switches;   // in frame order
  std::vector<std::int64_t> over_budget;  // frames whose tick took longer than the budget
  // The tick's total time of every frame from first_frame to last_frame, in microseconds
  // (rounded up, so that a tick over the budget never reads as on it); -1 where there is no trace.
  std::vector<std::int64_t> tick_us;
};

struct MatchTimeline {
  std::int64_t first_frame = 0, last_frame = -1;
  std::int64_t budget_ns = kTickBudgetNs;
  std::vector<replay::MatchEvent> events;  // goals, fouls, halves, in frame order
  std::vector<std::pair<std::int64_t, RefereeCommand>> referee;  // each command and its frame
  std::map<TeamColor, TeamTimeline> teams;                       // the teams with traces
  // Runs of frames inside [first_frame, last_frame] that the log does not hold (damage), inclusive.
  std::vector<std::pair<std::int64_t, std::int64_t>> gaps;
};

MatchTimeline build_timeline(const replay::MatchLogReader& log,
                             std::int64_t budget_ns = kTickBudgetNs);

// The timeline of a followed log: `base`'s, then `tail`'s frames after base's last frame (the
// tail's reader reads the events and referee commands whole, so those are the tail's).
MatchTimeline append_timeline(const MatchTimeline& base, const MatchTimeline& tail);

// As JSON: /api/timeline (everything but tick_us) and /api/timing (tick_us), docs/viewer.md.
std::string timeline_json(const MatchTimeline& t);
std::string timing_json(const MatchTimeline& t);

}  // namespace vsss::view

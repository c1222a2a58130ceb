#include "view/match_timeline.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "core/clock/clock.h"

namespace vsss::view {

using nlohmann::ordered_json;

MatchTimeline build_timeline(const replay::MatchLogReader& log, std::int64_t budget_ns) {
  MatchTimeline t;
  t.first_frame = log.first_frame();
  t.last_frame = log.last_frame();
  t.budget_ns = budget_ns;
  t.events = log.events();
  std::stable_sort(t.events.begin(), t.events.end(),
                   [](const auto& a, const auto& b) { return a.frame < b.frame; });
  t.referee = log.referee_commands();
  const std::size_t frames = t.last_frame >= t.first_frame
                                 ? static_cast<std::size_t>(t.last_frame - t.first_frame + 1)
                                 : 0;
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    if (!log.traced(c) || log.trace_count(c) == 0) continue;
    TeamTimeline& team = t.teams[c];
    team.tick_us.assign(frames, -1);
    log.for_each_trace(c, [&](const TickTrace& tr) {
      for (const RoleSwitch& s : tr.switches)
        team.switches.push_back({tr.frame_number, s.robot_id, s.from, s.to, s.reason});
      if (tr.total_ns > budget_ns) team.over_budget.push_back(tr.frame_number);
      if (tr.frame_number >= t.first_frame && tr.frame_number <= t.last_frame)
        team.tick_us[static_cast<std::size_t>(tr.frame_number - t.first_frame)] =
            (std::max<std::int64_t>(tr.total_ns, 0) + 999) / 1000;
    });
  }
  // Frames the log lost inside the range: for_each_frame gives only the readable ones.
  std::int64_t expected = t.first_frame;
  log.for_each_frame([&](const Frame& f) {
    if (f.number > expected) t.gaps.emplace_back(expected, f.number - 1);
    expected = f.number + 1;
  });
  if (frames > 0 && expected <= t.last_frame) t.gaps.emplace_back(expected, t.last_frame);
  return t;
}

MatchTimeline append_timeline(const MatchTimeline& base, const MatchTimeline& tail) {
  if (base.last_frame < base.first_frame) return tail;
  MatchTimeline t = base;
  if (tail.last_frame < tail.first_frame) return t;
  t.events = tail.events;
  t.referee = tail.referee;
  // Frames between the two that neither holds (damage) are a gap like any other.
  if (tail.first_frame > base.last_frame + 1)
    t.gaps.emplace_back(base.last_frame + 1, tail.first_frame - 1);
  for (const auto& g : tail.gaps) t.gaps.push_back(g);
  const auto frames = static_cast<std::size_t>(tail.last_frame - t.first_frame + 1);
  for (auto& [color, team] : t.teams) team.tick_us.resize(frames, -1);
  for (const auto& [color, from] : tail.teams) {
    TeamTimeline& team = t.teams[color];
    team.tick_us.resize(frames, -1);
    team.switches.insert(team.switches.end(), from.switches.begin(), from.switches.end());
    team.over_budget.insert(team.over_budget.end(), from.over_budget.begin(),
                            from.over_budget.end());
    std::copy(from.tick_us.begin(), from.tick_us.end(),
              team.tick_us.begin() + (tail.first_frame - t.first_frame));
  }
  t.last_frame = tail.last_frame;
  return t;
}

std::string timeline_json(const MatchTimeline& t) {
  ordered_json j;
  j["first_frame"] = t.first_frame;
  j["last_frame"] = t.last_frame;
  j["budget_ms"] = ns_to_ms(t.budget_ns);
  j["events"] = ordered_json::array();
  for (const replay::MatchEvent& e : t.events)
    j["events"].push_back({{"frame", e.frame},
                           {"time_s", e.time_s},
                           {"kind", e.kind},
                           {"team", to_string(e.team)},
                           {"robot", e.robot_id},
                           {"detail", e.detail},
                           {"reason", e.reason}});
  j["referee"] = ordered_json::array();
  for (const auto& [frame, c] : t.referee)
    j["referee"].push_back({{"frame", frame},
                            {"foul", std::string(to_string(c.foul))},
                            {"team", to_string(c.team)},
                            {"quadrant", static_cast<int>(c.quadrant)},
                            {"half", std::string(to_string(c.half))}});
  j["switches"] = ordered_json::object();
  j["over_budget"] = ordered_json::object();
  for (const auto& [color, team] : t.teams) {
    ordered_json switches = ordered_json::array();
    for (const TimelineSwitch& s : team.switches)
      switches.push_back({{"frame", s.frame},
                          {"robot", s.robot},
                          {"from", to_string(s.from)},
                          {"to", to_string(s.to)},
                          {"reason", s.reason}});
    j["switches"][to_string(color)] = std::move(switches);
    j["over_budget"][to_string(color)] = team.over_budget;
  }
  j["gaps"] = ordered_json::array();
  for (const auto& [from, to] : t.gaps) j["gaps"].push_back({from, to});
  return j.dump();
}

std::string timing_json(const MatchTimeline& t) {
  ordered_json j;
  j["first_frame"] = t.first_frame;
  j["last_frame"] = t.last_frame;
  j["budget_us"] = (t.budget_ns + 999) / 1000;
  j["tick_us"] = ordered_json::object();
  for (const auto& [color, team] : t.teams) j["tick_us"][to_string(color)] = team.tick_us;
  return j.dump();
}

}  // namespace vsss::view

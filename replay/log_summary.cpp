#include "replay/log_summary.h"

#include <fmt/core.h>

#include <charconv>
#include <nlohmann/json.hpp>

#include "core/clock/clock.h"
#include "replay/summary_recorder.h"

namespace vsss::replay {

namespace {

std::optional<int> whole_number(const std::string& s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<FinalScore> recorded_final_score(const MatchLogReader& log) {
  const auto y = whole_number(log.final_value("score_yellow"));
  const auto b = whole_number(log.final_value("score_blue"));
  if (!y || !b) return std::nullopt;
  return FinalScore{*y, *b};
}

namespace {

// What summarize_log counts from the small tables and the metadata.
LogSummary summarize_head(const MatchLogReader& log, std::int64_t budget_ns) {
  LogSummary s;
  s.path = log.path();
  s.meta = log.metadata();
  s.budget_ns = budget_ns;
  for (const TeamInfo& t : s.meta.teams) s.traces[t.color];
  s.score = recorded_final_score(log);
  s.referee_commands = static_cast<std::int64_t>(log.referee_commands().size());
  const auto events = log.events();
  s.events = static_cast<std::int64_t>(events.size());
  for (const MatchEvent& e : events) s.events_by_kind[e.kind]++;
  s.damage = log.damage();
  return s;
}

}  // namespace

LogSummary summarize_log_file(const std::string& path, std::int64_t budget_ns) {
  {
    // No frame: the metadata and the small tables only.
    const auto head = MatchLogReader::open(path, ReadWindow{.first_frame = 1, .last_frame = 0});
    if (!head.recorded_summary().empty()) {
      LogSummary s = summarize_head(head, budget_ns);
      if (detail::apply_recorded_summary(head.recorded_summary(), s)) return s;
    }
  }
  return summarize_log(MatchLogReader::open(path), budget_ns);
}

LogSummary summarize_log(const MatchLogReader& log, std::int64_t budget_ns) {
  LogSummary s = summarize_head(log, budget_ns);
  for (const TeamInfo& t : s.meta.teams) {
    TraceCounts& c = s.traces[t.color];
    log.for_each_trace(t.color, [&](const TickTrace& tr) {
      ++c.traces;
      c.switches += static_cast<std::int64_t>(tr.switches.size());
      if (tr.total_ns > budget_ns) ++c.over_budget;
      for (const RobotTrace& r : tr.robots)
        for (const RrtCall& call : r.rrt_calls) {
          ++c.rrt_calls;
          if (call.tree_vertices > 0) {
            ++c.rrt_trees;
            c.last_tree_frame = tr.frame_number;
          }
        }
    });
  }
  s.frames = log.frame_count();
  s.first_frame = log.first_frame();
  s.last_frame = log.last_frame();
  s.duration_s = s.frames > 0 ? static_cast<double>(s.last_frame + 1) / kCameraRateHz : 0.0;
  // Read after the traces, so that damage found while decoding them is listed too.
  s.damage = log.damage();
  return s;
}

std::string log_summary_text(const LogSummary& s) {
  const MatchMetadata& m = s.meta;
  std::string out =
      fmt::format("log:      {} (format {}.{})\n", s.path, m.format_major, m.format_minor);
  out += fmt::format("software: vsss {} (commit {})\n", m.software_version, m.software_commit);
  out += fmt::format("created:  {} ({}), match seed {}\n", m.created_utc, m.source, m.match_seed);
  for (const TeamInfo& t : m.teams)
    out += fmt::format("team:     {:<6} {} [{}]\n", to_string(t.color), t.name, t.kind.name());
  if (s.score)
    out += fmt::format("score:    yellow {} - {} blue\n", s.score->yellow, s.score->blue);
  out += fmt::format("duration: {:.1f} s, {} frames ({} to {})\n", s.duration_s, s.frames,
                     s.first_frame, s.last_frame);
  out += fmt::format("holds:    {} frames, {} referee commands, {} events\n", s.frames,
                     s.referee_commands, s.events);
  for (const auto& [color, c] : s.traces)
    out += fmt::format(
        "          {} traces: {} ({} role switches, {} RRT calls of which {} grew a tree, "
        "last at frame {}; {} ticks over the {:.0f} ms budget)\n",
        to_string(color), c.traces, c.switches, c.rrt_calls, c.rrt_trees, c.last_tree_frame,
        c.over_budget, ns_to_ms(s.budget_ns));
  for (const auto& [kind, n] : s.events_by_kind)
    out += fmt::format("          events {}: {}\n", kind, n);
  if (s.damage.empty()) out += "damage:   none\n";
  for (const auto& d : s.damage) out += fmt::format("damage:   {}\n", d);
  return out;
}

std::string log_summary_json(const LogSummary& s) {
  using nlohmann::ordered_json;
  const MatchMetadata& m = s.meta;
  ordered_json j;
  j["log"] = s.path;
  j["format"] = fmt::format("{}.{}", m.format_major, m.format_minor);
  j["software"] = {{"version", m.software_version}, {"commit", m.software_commit}};
  j["created_utc"] = m.created_utc;
  j["source"] = m.source;
  j["match_seed"] = m.match_seed;
  j["teams"] = ordered_json::array();
  for (const TeamInfo& t : m.teams)
    j["teams"].push_back({{"color", to_string(t.color)},
                          {"name", t.name},
                          {"kind", t.kind.name()},
                          {"config_files", t.config_files.size()}});
  j["score"] = s.score ? ordered_json{{"yellow", s.score->yellow}, {"blue", s.score->blue}}
                       : ordered_json(nullptr);
  j["frames"] = s.frames;
  j["first_frame"] = s.first_frame;
  j["last_frame"] = s.last_frame;
  j["duration_s"] = s.duration_s;
  ordered_json holds;
  holds["frames"] = s.frames;
  for (const char* k : {"traces", "role_switches", "rrt", "ticks_over_budget"})
    holds[k] = ordered_json::object();
  for (const auto& [color, c] : s.traces) {
    holds["traces"][to_string(color)] = c.traces;
    holds["role_switches"][to_string(color)] = c.switches;
    holds["rrt"][to_string(color)] = {
        {"calls", c.rrt_calls}, {"trees", c.rrt_trees}, {"last_tree_frame", c.last_tree_frame}};
    holds["ticks_over_budget"][to_string(color)] = c.over_budget;
  }
  holds["referee_commands"] = s.referee_commands;
  holds["events"] = s.events;
  holds["events_by_kind"] = s.events_by_kind;
  j["holds"] = holds;
  j["damage"] = s.damage;
  return j.dump();
}

}  // namespace vsss::replay

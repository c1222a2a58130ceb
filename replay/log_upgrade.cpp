#include "replay/log_upgrade.h"

#include <stdexcept>

#include "replay/match_log_reader.h"

namespace vsss::replay {

UpgradeResult upgrade_log(const std::string& old_path, const std::string& new_path,
                          const LogWriterOptions& options) {
  const MatchLogReader log = MatchLogReader::open(old_path);
  const auto damage = log.damage();
  if (!damage.empty())
    throw std::runtime_error(old_path + " is damaged (" + std::to_string(damage.size()) +
                             " reports, `vsss replay info` lists them), first: " + damage.front() +
                             "; a damaged log is not upgraded");
  UpgradeResult r;
  r.from_major = log.metadata().format_major;
  r.from_minor = log.metadata().format_minor;
  // The old log's version, commit and creation time are kept: they say what played the match.
  MatchLogWriter w(new_path, log.metadata(), options);
  // The small tables first, in their order (the reader keeps it for commands of one frame).
  for (const auto& [frame, command] : log.referee_commands()) w.add_referee(frame, command);
  for (const MatchEvent& e : log.events()) w.add_event(e);
  const TeamColor teams[] = {TeamColor::Blue, TeamColor::Yellow};
  std::vector<LatencySample> latency[2];
  std::size_t next_latency[2] = {0, 0};
  for (int i = 0; i < 2; ++i) latency[i] = log.latency(teams[i]);
  // Every frame and trace read, complete frames or not.
  for (std::int64_t n = log.first_recorded_frame(); n <= log.last_recorded_frame(); ++n) {
    if (const auto f = log.frame(n)) {
      w.add_frame(*f);
      ++r.frames;
    }
    for (int i = 0; i < 2; ++i) {
      if (auto t = log.trace(teams[i], n)) {
        w.add_trace(teams[i], std::move(*t));
        ++r.traces;
      }
      auto& k = next_latency[i];
      for (; k < latency[i].size() && latency[i][k].frame <= n; ++k) {
        const LatencySample& s = latency[i][k];
        w.add_latency(s.team, s.frame, s.arrival_to_command_ns, s.frames_skipped);
      }
    }
  }
  for (int i = 0; i < 2; ++i)
    for (auto k = next_latency[i]; k < latency[i].size(); ++k) {
      const LatencySample& s = latency[i][k];
      w.add_latency(s.team, s.frame, s.arrival_to_command_ns, s.frames_skipped);
    }
  for (const auto& [key, value] : log.final_values()) w.set_final(key, value);
  w.close();
  return r;
}

}  // namespace vsss::replay

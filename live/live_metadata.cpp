#include "live/live_metadata.h"

#include <arpa/inet.h>
#include <fmt/core.h>

namespace vsss::live {

replay::MatchMetadata live_metadata(const LiveSettings& s, const TeamConfig& config,
                                    const std::string& output_description,
                                    const std::string& created_utc) {
  replay::MatchMetadata meta;
  meta.created_utc = created_utc;
  meta.match_seed = s.match_seed;
  meta.source = "live";
  meta.field = config.field;
  meta.extra["vision"] = s.vision.to_string();
  meta.extra["referee"] = s.referee ? s.referee->to_string() : "none (GAME_ON throughout)";
  meta.extra["placement"] = s.placement.to_string();
  char interface[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &s.interface, interface, sizeof interface);
  meta.extra["interface"] = interface;
  meta.extra["output"] = output_description;
  meta.extra["vision_timeout_s"] = fmt::format("{}", s.vision_timeout_s);
  replay::TeamInfo us;
  us.color = s.team;
  us.kind = TeamKind::strategy();
  us.name = fmt::format("{} ({})", us.kind.name(), config.origin);
  us.defends_positive_x = s.defends_positive_x;
  us.swaps_sides_at_half = s.swap_sides_at_half;
  us.config_files = config.files;
  meta.teams.push_back(us);
  // The opponent is another program: its decisions are not ours to re-execute.
  replay::TeamInfo them;
  them.color = opponent_of(s.team);
  them.kind = TeamKind::of(TeamKind::Id::External);
  them.defends_positive_x = !s.defends_positive_x;
  them.swaps_sides_at_half = s.swap_sides_at_half;
  them.name = "opponent (live)";
  meta.teams.push_back(them);
  return meta;
}

}  // namespace vsss::live

// The metadata of a live match log, written so that replay rebuilds the team exactly as it
// played (replay/reexecution.h reads the side from extra.blue_on_left and the configuration
// from the team's files).
#pragma once
#include <string>

#include "core/team/team_config.h"
#include "live/live_loop.h"
#include "replay/match_log.h"

namespace vsss::live {

// `blue_on_left` as sim/referee.h means it, from the side our team defends.
bool blue_on_left(TeamColor team, bool defends_positive_x);

replay::MatchMetadata live_metadata(const LiveSettings& settings, const TeamConfig& config,
                                    const std::string& output_description,
                                    const std::string& created_utc);

}  // namespace vsss::live

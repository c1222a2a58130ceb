// The metadata of a live match log, written so that replay rebuilds the team exactly as it
// played (the side each team defended, and the configuration from the team's files).
#pragma once
#include <string>

#include "core/team/team_config.h"
#include "live/live_loop.h"
#include "replay/match_log.h"

namespace vsss::live {

replay::MatchMetadata live_metadata(const LiveSettings& settings, const TeamConfig& config,
                                    const std::string& output_description,
                                    const std::string& created_utc);

}  // namespace vsss::live

// `vsss replay upgrade OLD NEW`: rewrites a match log of an older format (1.x) in the current
// one, item by item through MatchLogReader and MatchLogWriter, so that the new log holds exactly
// what the old one did (verify, inspect and report give the same answers on both).
#pragma once
#include <cstdint>
#include <string>

#include "replay/match_log_writer.h"

namespace vsss::replay {

struct UpgradeResult {
  int from_major = 0, from_minor = 0;
  std::int64_t frames = 0, traces = 0;
};

// Throws std::runtime_error when OLD cannot be read or is damaged (what a damaged log lost cannot
// be carried over, so it is refused rather than rewritten short), or NEW cannot be written
// (`options` as for MatchLogWriter: NEW is replaced only with options.replace).
UpgradeResult upgrade_log(const std::string& old_path, const std::string& new_path,
                          const LogWriterOptions& options);

}  // namespace vsss::replay

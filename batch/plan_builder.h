// `vsss batch plan`: a plan from what the user asked, every configuration checked by the
// strategy's own configuration loader, and its writing into DIR (plan.json, plan.tsv, configs/)
// so that DIR never holds half a plan.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "batch/batch_plan.h"
#include "core/team/team_config.h"

namespace vsss::batch {

// The most matches one plan holds: past any real sweep (a day of a 100-node cluster), so that a
// typo in --seeds cannot ask for a plan.json of gigabytes.
inline constexpr std::int64_t kMaxPlannedMatches = 1000000;

struct PlanRequest {
  std::uint64_t first_seed = 1, last_seed = 10;
  std::string subject = "vsss";                     // --yellow
  std::vector<std::string> opponents{"univector"};  // --blue, one or more
  std::string subject_config = "config";            // --yellow-config
  std::string opponent_config = "config";           // --blue-config
  std::vector<std::string> sets;                    // --set key=v1,v2,..., each swept
  bool swap_sides = false;
  std::vector<std::string> match_options;  // simulate options for every match
};

struct PlanContents {
  BatchPlan plan;
  std::map<std::string, ConfigFiles> files;  // by configuration id
};

// "A-B" (inclusive) or "A": throws std::runtime_error naming --seeds.
std::pair<std::uint64_t, std::uint64_t> parse_seed_range(const std::string& text);

// Every combination of seeds, opponents, swept values and (with swap_sides) colours, seeds
// outermost: a plan grown by more seeds keeps the ids it had. Throws std::runtime_error (or
// ConfigError naming the file and the key) on an unknown team kind, a --set on a team that runs
// no strategy, a key given twice, or a value the configuration loader refuses.
PlanContents make_plan(const PlanRequest& request);

// Checks a match's options as `vsss simulate` would, with its configuration directories under
// `dir`; throws on anything wrong.
using MatchCheck = std::function<void(const std::vector<std::string>& simulate_args)>;

enum class PlanWritten { Written, Unchanged };

// Writes the plan into `dir`: created when absent; an empty directory; the same plan again
// (nothing is written: Unchanged); or, with force, a directory holding another plan and no
// match results (its plan files and configs/ are replaced). The plan is staged in
// DIR/.plan-XXXXXX, its matches checked there with `check` (each pairing once), then moved into
// place, plan.json last. Throws std::runtime_error naming --out otherwise.
PlanWritten write_plan(const PlanContents& contents, const std::string& dir, bool force,
                       const MatchCheck& check);

}  // namespace vsss::batch

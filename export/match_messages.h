// The project's own messages of the export (schemas export/schemas/vsss.*.json, docs/export.md),
// as JSON text: what a Raw Messages, Plot, Table or State Transitions panel shows of a tick. Plain
// numbers with the unit in the key, so that every one can be plotted; names as the log and
// `vsss replay inspect --json` spell them.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/bt/tree_definition.h"
#include "core/referee/referee_command.h"
#include "core/trace/tick_trace.h"

namespace vsss::mcap {

inline constexpr const char* kRefereeSchema = "vsss.RefereeCommand";
inline constexpr const char* kTeamRolesSchema = "vsss.TeamRoles";
inline constexpr const char* kRobotBehaviourSchema = "vsss.RobotBehaviour";
inline constexpr const char* kTickTimingSchema = "vsss.TickTiming";

std::string referee_message(std::int64_t frame, const RefereeCommand& referee);
// The roles of the tick's robots and its switches with the coach's reasons.
std::string team_roles_message(const TickTrace& trace);
// `tree`: the role's tree, for the node names and the executing leaf; null when the log's
// configuration cannot be rebuilt (names then empty).
std::string robot_behaviour_message(std::int64_t frame, const RobotTrace& robot,
                                    const bt::TreeDefinition* tree);
std::string tick_timing_message(const TickTrace& trace, std::int64_t budget_ns);

}  // namespace vsss::mcap

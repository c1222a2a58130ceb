// Frame inspections as people read them: the full account of `vsss replay inspect`, the
// one-screen summary `vsss replay step` shows at every move, and one robot's tree.
#pragma once
#include <string>

#include "replay/frame_inspection.h"

namespace vsss::replay {

// "FOUL for TEAM quadrant Q": the command a referee line names.
std::string referee_text(const RefereeCommand& c);

std::string inspection_text(const FrameInspection& f);
std::string inspection_summary_text(const FrameInspection& f);
// The tree of robot `robot` of `team` with this frame's statuses, or why it cannot be shown.
std::string robot_tree_text(const FrameInspection& f, TeamColor team, int robot);

}  // namespace vsss::replay

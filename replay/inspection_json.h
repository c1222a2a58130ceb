// A frame inspection as one JSON object: what `vsss replay inspect --json` prints and the
// viewer's /api/frame serves (docs/replay.md lists the fields and their units).
#pragma once
#include <string>

#include "replay/frame_inspection.h"

namespace vsss::replay {

// `wall_s`: the time the inspection took, reported as "wall_s".
std::string inspection_json(const FrameInspection& f, double wall_s);

}  // namespace vsss::replay

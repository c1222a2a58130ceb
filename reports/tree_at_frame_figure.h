// One robot's behaviour tree at one frame (tree_drawing.h): each node's status by its colour and
// by a symbol, so that it reads in greyscale; nodes not ticked dashed and in the not-ticked
// colour; the executing leaf with a thick outline. The statuses are FrameInspection's, those
// `vsss replay inspect` prints.
#pragma once
#include "replay/frame_inspection.h"
#include "reports/tree_drawing.h"

namespace vsss::reports {

// Throws std::runtime_error when the robot's tree is unknown (its configuration did not rebuild).
TreeFigure tree_at_frame_figure(const replay::RobotInspection& robot,
                                const TreeFigureSettings& settings, GraphvizRenderer& graphviz);

}  // namespace vsss::reports

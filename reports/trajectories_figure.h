// The trajectories of every robot over the match (analysis' trajectories, cut at vision jumps),
// one small field per robot, a row per team, with the distance each ran.
#pragma once
#include "analysis/play_analysis.h"
#include "core/geometry/field_geometry.h"
#include "reports/canvas.h"

namespace vsss::reports {

Canvas trajectories_figure(const analysis::PlayAnalysis& play, const FieldGeometry& field);

}  // namespace vsss::reports

// The ball heat map: how long the ball spent in each cell of the field (analysis' heat map),
// on a logarithmic colour scale so that the rarely visited cells still show, over the field.
#pragma once
#include "analysis/play_analysis.h"
#include "core/geometry/field_geometry.h"
#include "reports/canvas.h"

namespace vsss::reports {

Canvas ball_heat_map_figure(const analysis::BallHeatmap& heatmap, const FieldGeometry& field,
                            double duration_s);

}  // namespace vsss::reports

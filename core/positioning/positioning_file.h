// The positioning sample file (docs/positioning-format.md): one sample a line, `ball_x_m ball_y_m
// robot_x_m robot_y_m robot_heading_deg`, `#` comments, and the `mirror y` directive. Kept apart
// from the triangulation so tools (an editor, the viewer) read samples without CGAL.
#pragma once
#include <string>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/positioning/positioning_sample.h"

namespace vsss {

// Slack beyond the walls for a sample's ball or robot: hand measurements, and the outermost
// samples sit just beyond the walls so that no in-field query falls outside their hull.
inline constexpr double kPositioningFieldTolerance_m = 0.02;

// The samples of `text` in file order, then (with `mirror y`) the mirrored copies in file order.
// Throws ConfigError "origin:line: what" on a malformed line or a ball or robot outside `field`
// (plus kPositioningFieldTolerance_m). Duplicates and degenerate sets are the triangulation's to
// reject (DelaunayPositioning's constructor).
std::vector<PositioningSample> parse_positioning_samples(
    const std::string& text, const std::string& origin,
    const FieldGeometry& field = FieldGeometry::division_b());

}  // namespace vsss

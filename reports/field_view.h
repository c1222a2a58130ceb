// Where the field lies on a canvas: metres (origin at the centre, x along the length, y up) to
// pixels (y down), for the field frames, the heat map and the trajectories.
#pragma once
#include <algorithm>

#include "core/geometry/field_geometry.h"
#include "reports/canvas.h"

namespace vsss::reports {

struct FieldView {
  FieldGeometry field;
  double px_per_m = 400.0;
  PixelPoint centre_px;  // where the field's origin is drawn

  // The view that fits the field, its goals and walls into the rectangle from `top_left`,
  // `width_px` x `height_px`, centred.
  static FieldView fit(const FieldGeometry& field, PixelPoint top_left, double width_px,
                       double height_px) {
    const double length_m = field.length_m + 2.0 * (field.goal_depth_m + field.wall_thickness_m);
    const double width_m = field.width_m + 2.0 * field.wall_thickness_m;
    FieldView v;
    v.field = field;
    v.px_per_m = std::min(width_px / length_m, height_px / width_m);
    v.centre_px = {top_left.x + width_px / 2.0, top_left.y + height_px / 2.0};
    return v;
  }

  // The view that fits the rectangle from `min_m` to `max_m` (field coordinates) into the
  // rectangle from `top_left`, centred: a crop.
  static FieldView fit_region(const FieldGeometry& field, Vec2 min_m, Vec2 max_m,
                              PixelPoint top_left, double width_px, double height_px) {
    FieldView v;
    v.field = field;
    v.px_per_m = std::min(width_px / (max_m.x - min_m.x), height_px / (max_m.y - min_m.y));
    const Vec2 mid = (min_m + max_m) * 0.5;
    v.centre_px = {top_left.x + width_px / 2.0 - mid.x * v.px_per_m,
                   top_left.y + height_px / 2.0 + mid.y * v.px_per_m};
    return v;
  }

  PixelPoint to_px(Vec2 p_m) const {
    return {centre_px.x + p_m.x * px_per_m, centre_px.y - p_m.y * px_per_m};
  }
  double to_px(double length_m) const { return length_m * px_per_m; }
};

}  // namespace vsss::reports

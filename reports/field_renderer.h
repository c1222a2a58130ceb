// Draws a field frame (field_scene.h): the markings of the field, then the assistant's Delaunay
// triangulation, RRT trees (thin), chosen paths (thick), targets, the ball's predicted course,
// the robots with ids, roles and headings in team colours, the ball, a legend and a caption.
// Used by `vsss replay render`, `vsss replay video` and the report's snapshots.
#pragma once
#include "reports/canvas.h"
#include "reports/field_scene.h"
#include "reports/field_view.h"

namespace vsss::reports {

struct FieldRenderSettings {
  int width_px = 700;
  int height_px = 620;
  bool legend = true;  // and the caption, in a strip under the field
};

Canvas render_field(const FieldScene& scene, const FieldRenderSettings& settings = {});
// Where render_field draws the field.
FieldView field_view_of(const FieldGeometry& field, const FieldRenderSettings& settings);

// The empty field in `view`: also the background of the heat map and the trajectories.
// draw_field_markings = draw_field_floor (walls around, `floor` inside the walls and the goals),
// then draw_field_lines (walls' edge, centre line and circle, goal areas, goals, marks), so
// that a figure can paint the floor between the two.
void draw_field_markings(Canvas& canvas, const FieldView& view);
void draw_field_floor(Canvas& canvas, const FieldView& view, Rgb floor);
void draw_field_lines(Canvas& canvas, const FieldView& view, Rgb colour);

}  // namespace vsss::reports

// Draws a field frame (field_scene.h): the markings of the field, then the assistant's Delaunay
// triangulation, RRT trees (thin), chosen paths (thick), trails, targets, the ball's predicted
// course, the robots with ids, roles and headings in team colours, the ball, a legend of what is
// drawn and a caption. Used by `vsss replay render`, `vsss replay video`, the report's snapshots
// (screen pixels, the default settings) and `vsss figure --field` (points, sized for print).
#pragma once
#include <optional>

#include "reports/canvas.h"
#include "reports/field_layers.h"
#include "reports/field_scene.h"
#include "reports/field_view.h"
#include "reports/figure_palette.h"

namespace vsss::reports {

// A part of the field, in metres (field coordinates).
struct FieldRegion {
  Vec2 min_m, max_m;
};

struct FieldRenderSettings {
  double width_px = 700.0;
  // 0: as tall as the field (or the crop) at that width, plus the legend.
  double height_px = 620.0;
  bool legend = true;   // of what is drawn, in a strip under the field
  bool caption = true;  // the match time, frame and referee command, under the legend
  CanvasOptions canvas;
  double stroke_px = 1.0;  // the width of a thin line; the others are multiples of it
  double text_px = 10.0;   // the capital height of the legend's text
  FigurePalette colours = FigurePalette::of(PaletteKind::Default);
  FieldLayers show;
  std::optional<TeamColor> team;  // draw the planning of this team only
  std::optional<int> robot;       // and of this robot only
  std::optional<FieldRegion> crop;
  enum class Trail { Colour, Dots };
  Trail trail = Trail::Colour;  // time by colour along the trail, or by dots every 0.5 s
};

Canvas render_field(const FieldScene& scene, const FieldRenderSettings& settings = {});
// Where render_field draws the field.
FieldView field_view_of(const FieldGeometry& field, const FieldRenderSettings& settings);

// The empty field in `view`: also the background of the heat map and the trajectories.
// draw_field_markings = draw_field_floor (walls around, `floor` inside the walls and the goals),
// then draw_field_lines (walls' edge, centre line and circle, goal areas, goals, marks), so
// that a figure can paint the floor between the two.
void draw_field_markings(Canvas& canvas, const FieldView& view);
void draw_field_floor(Canvas& canvas, const FieldView& view, Rgb floor,
                      Rgb surround = {60, 66, 62});
void draw_field_lines(Canvas& canvas, const FieldView& view, Rgb colour, double stroke_px = 1.0);

// The SVG group ids of a robot and the ball (tests and editors find them by these).
std::string robot_group_id(TeamColor team, int id);
inline constexpr const char* kBallGroupId = "ball";
// The edges of a robot's RRT call (its index among the robot's calls of the tick), one line each.
std::string rrt_group_id(TeamColor team, int robot_id, int call);

}  // namespace vsss::reports

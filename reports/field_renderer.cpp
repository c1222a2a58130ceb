#include "reports/field_renderer.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "reports/palette.h"

namespace vsss::reports {

namespace {

constexpr double kLegendStripPx = 84.0;
constexpr double kLegendTextPx = 10.0;

std::vector<PixelPoint> to_px(const FieldView& v, const std::vector<Vec2>& pts) {
  std::vector<PixelPoint> out;
  out.reserve(pts.size());
  for (Vec2 p : pts) out.push_back(v.to_px(p));
  return out;
}

// The inside of the walls with the corner triangles cut off, counter-clockwise from the
// bottom-left.
std::vector<Vec2> field_outline(const FieldGeometry& f) {
  const double x = f.half_length_m(), y = f.half_width_m(), c = f.corner_triangle_m;
  return {{-x + c, -y}, {x - c, -y}, {x, -y + c}, {x, y - c},
          {x - c, y},   {-x + c, y}, {-x, y - c}, {-x, -y + c}};
}

void draw_robot(Canvas& canvas, const FieldView& v, const RobotMark& r) {
  const double half = v.field.robot_size_m / 2.0;
  const Vec2 f = r.pose.forward(), s = f.perpendicular();
  const Vec2 c = r.pose.position_m;
  std::vector<Vec2> body{c + (f + s) * half, c + (-f + s) * half, c + (-f - s) * half,
                         c + (f - s) * half};
  canvas.fill_polygon(to_px(v, body), team_colour(r.team));
  canvas.polyline(to_px(v, body), true, palette::kBlack, 1.0);
  // The heading sticks out of the front edge, so that it never covers the id.
  const PixelPoint front = v.to_px(c + f * half), tip = v.to_px(c + f * (half * 2.0));
  canvas.line(front, tip, palette::kBlack, 4.0);
  canvas.line(front, tip, team_colour(r.team), 2.0);
  canvas.text(v.to_px(c), std::to_string(r.id), v.to_px(half) * 0.85, palette::kBlack,
              HAlign::Centre, VAlign::Middle, true);
}

// The role letter at the robot's upper right, drawn after every robot so none hides it.
void draw_role(Canvas& canvas, const FieldView& v, const RobotMark& r) {
  if (r.role == 0) return;
  const PixelPoint centre = v.to_px(r.pose.position_m);
  const double off = v.to_px(v.field.robot_size_m / 2.0) * 1.2;
  const std::string text(1, r.role);
  const PixelPoint at{centre.x + off, centre.y - off};
  const TextSize size = canvas.text_size(text, 10.0, true);
  canvas.fill_rectangle({at.x - 2.0, at.y - size.height_px - 2.0},
                        {at.x + size.width_px + 2.0, at.y + 2.0}, palette::kBlack);
  canvas.text(at, text, 10.0, palette::kWhite, HAlign::Left, VAlign::Bottom, true);
}

void draw_cross(Canvas& canvas, PixelPoint p, double half_px, Rgb colour, double thickness) {
  canvas.line({p.x - half_px, p.y - half_px}, {p.x + half_px, p.y + half_px}, colour, thickness);
  canvas.line({p.x - half_px, p.y + half_px}, {p.x + half_px, p.y - half_px}, colour, thickness);
}

void draw_target(Canvas& canvas, const FieldView& v, const TargetMark& t) {
  const PixelPoint p = v.to_px(t.position_m);
  draw_cross(canvas, p, 5.0, palette::kBlack, 4.0);
  draw_cross(canvas, p, 5.0, team_colour(t.team), 2.0);
}

Rgb tree_colour(TeamColor team) {
  return mix(team_colour(team), palette::kFieldFloor, 0.55);
}

Rgb triangulation_colour() {
  // Faint: the triangulation covers the whole field and must not hide the play.
  return mix(palette::kPurple, palette::kFieldFloor, 0.6);
}

void draw_dotted(Canvas& canvas, const std::vector<PixelPoint>& pts, Rgb colour) {
  // Dots every few pixels along the polyline: the prediction must not look like a path.
  double carry = 0.0;
  const double step = 7.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
    const double len = std::hypot(dx, dy);
    double d = carry;
    for (; d < len; d += step)
      canvas.fill_circle({pts[i - 1].x + dx * d / len, pts[i - 1].y + dy * d / len}, 1.6, colour);
    carry = d - len;
  }
}

// One legend entry: a symbol drawn in a box of 18 x 12 px at `at`, and its text.
struct LegendEntry {
  std::string text;
  std::function<void(Canvas&, PixelPoint)> symbol;  // gets the symbol box's centre
};

void draw_legend(Canvas& canvas, const std::vector<LegendEntry>& entries, double top_px) {
  const double left = 10.0, right = canvas.width() - 10.0, row_h = 18.0, symbol_w = 22.0;
  double x = left, y = top_px + row_h / 2.0;
  for (const LegendEntry& e : entries) {
    const double w = symbol_w + canvas.text_size(e.text, kLegendTextPx).width_px + 16.0;
    if (x + w > right && x > left) {
      x = left;
      y += row_h;
    }
    e.symbol(canvas, {x + 9.0, y});
    canvas.text({x + symbol_w, y}, e.text, kLegendTextPx, palette::kWhite, HAlign::Left,
                VAlign::Middle);
    x += w;
  }
}

std::vector<LegendEntry> legend_for(const FieldScene& scene) {
  std::vector<LegendEntry> out;
  std::vector<TeamColor> teams;
  for (const RobotMark& r : scene.robots)
    if (std::find(teams.begin(), teams.end(), r.team) == teams.end()) teams.push_back(r.team);
  for (TeamColor t : teams)
    out.push_back(
        {fmt::format("{} robot (id, heading)", to_string(t)), [t](Canvas& c, PixelPoint p) {
           c.fill_rectangle({p.x - 6, p.y - 6}, {p.x + 6, p.y + 6}, team_colour(t));
           c.rectangle({p.x - 6, p.y - 6}, {p.x + 6, p.y + 6}, palette::kBlack, 1.0);
           c.line({p.x + 6, p.y}, {p.x + 9, p.y}, palette::kBlack, 3.0);
         }});
  out.push_back({"ball", [](Canvas& c, PixelPoint p) { c.fill_circle(p, 4.5, palette::kBall); }});
  out.push_back({fmt::format("ball prediction ({:.1f} s)", scene.ball_prediction_horizon_s),
                 [](Canvas& c, PixelPoint p) {
                   draw_dotted(c, {{p.x - 9, p.y}, {p.x + 9, p.y}}, palette::kBall);
                 }});
  // One planning team: its colours; several: a neutral grey, and the text says so.
  std::vector<TeamColor> planners;
  for (const PlanMark& p : scene.plans)
    if (std::find(planners.begin(), planners.end(), p.team) == planners.end())
      planners.push_back(p.team);
  const bool one = planners.size() <= 1;
  const TeamColor team = planners.empty() ? TeamColor::Yellow : planners.front();
  const Rgb path = one ? team_colour(team) : Rgb{200, 200, 200};
  const Rgb tree = one ? tree_colour(team) : Rgb{130, 130, 130};
  const std::string suffix = one ? "" : " (team colours)";
  out.push_back({"RRT tree" + suffix, [tree](Canvas& c, PixelPoint p) {
                   c.line({p.x - 9, p.y + 4}, {p.x, p.y}, tree, 1.0);
                   c.line({p.x, p.y}, {p.x + 9, p.y + 5}, tree, 1.0);
                   c.line({p.x, p.y}, {p.x + 7, p.y - 5}, tree, 1.0);
                 }});
  out.push_back({"chosen path", [path](Canvas& c, PixelPoint p) {
                   c.line({p.x - 9, p.y}, {p.x + 9, p.y}, path, 3.0);
                 }});
  out.push_back({"other RRT path", [path](Canvas& c, PixelPoint p) {
                   c.line({p.x - 9, p.y}, {p.x + 9, p.y}, path, 1.0);
                 }});
  out.push_back({"target", [path](Canvas& c, PixelPoint p) { draw_cross(c, p, 5.0, path, 2.0); }});
  out.push_back({"Delaunay triangulation (assistant)", [](Canvas& c, PixelPoint p) {
                   c.polyline({{p.x - 8, p.y + 5}, {p.x + 8, p.y + 5}, {p.x, p.y - 6}}, true,
                              triangulation_colour(), 1.0);
                 }});
  out.push_back({"G/M/A role", [](Canvas& c, PixelPoint p) {
                   c.fill_rectangle({p.x - 6, p.y - 7}, {p.x + 6, p.y + 7}, palette::kBlack);
                   c.text(p, "M", 10.0, palette::kWhite, HAlign::Centre, VAlign::Middle, true);
                 }});
  return out;
}

}  // namespace

void draw_field_floor(Canvas& canvas, const FieldView& v, Rgb floor) {
  const FieldGeometry& f = v.field;
  const double hx = f.half_length_m(), hy = f.half_width_m(), t = f.wall_thickness_m;
  canvas.fill_rectangle(v.to_px({-hx - f.goal_depth_m - t, hy + t}),
                        v.to_px({hx + f.goal_depth_m + t, -hy - t}), palette::kFieldSurround);
  canvas.fill_polygon(to_px(v, field_outline(f)), floor);
  const double gy = f.goal_width_m / 2.0;
  for (double side : {-1.0, 1.0})
    canvas.fill_polygon(to_px(v, {{side * hx, gy},
                                  {side * (hx + f.goal_depth_m), gy},
                                  {side * (hx + f.goal_depth_m), -gy},
                                  {side * hx, -gy}}),
                        floor);
}

void draw_field_lines(Canvas& canvas, const FieldView& v, Rgb colour) {
  const FieldGeometry& f = v.field;
  const double hx = f.half_length_m(), hy = f.half_width_m(), gy = f.goal_width_m / 2.0;
  for (double side : {-1.0, 1.0}) {
    canvas.polyline(to_px(v, {{side * hx, gy},
                              {side * (hx + f.goal_depth_m), gy},
                              {side * (hx + f.goal_depth_m), -gy},
                              {side * hx, -gy}}),
                    false, colour, 2.0);
    const double ay = f.goal_area_width_m / 2.0, ax = side * (hx - f.goal_area_depth_m);
    canvas.polyline(to_px(v, {{side * hx, ay}, {ax, ay}, {ax, -ay}, {side * hx, -ay}}), false,
                    colour, 1.0);
    // The small arc in front of the goal area: 0.20 m along its line, 0.05 m deep.
    std::vector<Vec2> arc;
    for (int i = 0; i <= 16; ++i) {
      const double a = std::numbers::pi * (i / 16.0 - 0.5);
      arc.push_back({ax - side * 0.05 * std::cos(a), 0.10 * std::sin(a)});
    }
    canvas.polyline(to_px(v, arc), false, colour, 1.0);
    draw_cross(canvas, v.to_px({side * f.penalty_mark_x_m, 0.0}), 3.0, colour, 1.0);
    for (double sy : {-1.0, 1.0})
      draw_cross(canvas, v.to_px({side * f.free_ball_mark_x_m, sy * f.free_ball_mark_y_m}), 3.0,
                 colour, 1.0);
  }
  canvas.polyline(to_px(v, field_outline(f)), true, colour, 2.0);
  canvas.line(v.to_px({0.0, hy}), v.to_px({0.0, -hy}), colour, 1.0);
  canvas.circle(v.to_px({0.0, 0.0}), v.to_px(f.centre_radius_m), colour, 1.0);
}

void draw_field_markings(Canvas& canvas, const FieldView& v) {
  draw_field_floor(canvas, v, palette::kFieldFloor);
  draw_field_lines(canvas, v, palette::kFieldLine);
}

FieldView field_view_of(const FieldGeometry& field, const FieldRenderSettings& settings) {
  const double strip = settings.legend ? kLegendStripPx : 0.0;
  return FieldView::fit(field, {4.0, 4.0}, settings.width_px - 8.0,
                        settings.height_px - 8.0 - strip);
}

Canvas render_field(const FieldScene& scene, const FieldRenderSettings& settings) {
  Canvas canvas(settings.width_px, settings.height_px, palette::kFieldSurround);
  const double strip = settings.legend ? kLegendStripPx : 0.0;
  const FieldView v = field_view_of(scene.field, settings);
  draw_field_markings(canvas, v);

  for (const TriangulationMark& tri : scene.triangulations) {
    for (std::size_t k = 0; k < tri.triangles.size(); ++k) {
      std::vector<Vec2> corners;
      for (int i : tri.triangles[k]) corners.push_back(tri.vertex_m[static_cast<std::size_t>(i)]);
      if (static_cast<int>(k) == tri.ball_triangle)
        canvas.fill_polygon_alpha(to_px(v, corners), palette::kPurple, 0.25);
      canvas.polyline(to_px(v, corners), true, triangulation_colour(), 1.0);
    }
    for (Vec2 p : tri.vertex_m) canvas.fill_circle(v.to_px(p), 1.5, triangulation_colour());
  }
  for (const PlanMark& p : scene.plans)
    for (const RrtEdge& e : p.tree_edge) {
      const auto n = static_cast<std::int32_t>(p.tree_vertex_m.size());
      if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n) continue;
      canvas.line(v.to_px(p.tree_vertex_m[static_cast<std::size_t>(e.from)]),
                  v.to_px(p.tree_vertex_m[static_cast<std::size_t>(e.to)]), tree_colour(p.team),
                  1.0);
    }
  for (const PlanMark& p : scene.plans)
    if (!p.chosen) canvas.polyline(to_px(v, p.path_m), false, team_colour(p.team), 1.0);
  for (const PlanMark& p : scene.plans)
    if (p.chosen) canvas.polyline(to_px(v, p.path_m), false, team_colour(p.team), 3.0);
  for (const TargetMark& t : scene.targets) draw_target(canvas, v, t);
  if (scene.ball_prediction_m.size() >= 2) {
    draw_dotted(canvas, to_px(v, scene.ball_prediction_m), palette::kBall);
    canvas.circle(v.to_px(scene.ball_prediction_m.back()), v.to_px(scene.field.ball_radius_m),
                  palette::kBall, 1.0);
  }
  for (const RobotMark& r : scene.robots) draw_robot(canvas, v, r);
  for (const RobotMark& r : scene.robots) draw_role(canvas, v, r);
  if (scene.ball_m) {
    canvas.fill_circle(v.to_px(*scene.ball_m), v.to_px(scene.field.ball_radius_m), palette::kBall);
    canvas.circle(v.to_px(*scene.ball_m), v.to_px(scene.field.ball_radius_m), palette::kBlack, 1.0);
  }

  if (settings.legend) {
    const double top = settings.height_px - strip;
    draw_legend(canvas, legend_for(scene), top + 4.0);
    canvas.text({10.0, settings.height_px - 8.0}, scene.caption, 11.0, palette::kWhite,
                HAlign::Left, VAlign::Bottom, true);
  }
  return canvas;
}

}  // namespace vsss::reports

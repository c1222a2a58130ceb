#include "reports/field_renderer.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reports/legend.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

// The screen frame's legend strip: room for four rows and the caption.
constexpr double kScreenLegendStripPx = 84.0;
// Trails' dots: one every half second of match time.
constexpr double kTrailDotPeriodS = 0.5;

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

// What a frame is drawn with: the settings, the view and the unit of line width.
struct Style {
  const FieldRenderSettings& s;
  const FigurePalette& c;
  FieldView v;
  double w;  // a thin line
};

void draw_cross(Canvas& canvas, PixelPoint p, double half_px, Rgb colour, double thickness) {
  canvas.line({p.x - half_px, p.y - half_px}, {p.x + half_px, p.y + half_px}, colour, thickness);
  canvas.line({p.x - half_px, p.y + half_px}, {p.x + half_px, p.y - half_px}, colour, thickness);
}

void draw_robot(Canvas& canvas, const Style& st, const RobotMark& r) {
  const FieldView& v = st.v;
  const double half = v.field.robot_size_m / 2.0;
  const Vec2 f = r.pose.forward(), s = f.perpendicular();
  const Vec2 c = r.pose.position_m;
  std::vector<Vec2> body{c + (f + s) * half, c + (-f + s) * half, c + (-f - s) * half,
                         c + (f - s) * half};
  canvas.begin_group(robot_group_id(r.team, r.id));
  canvas.fill_polygon(to_px(v, body), st.c.team(r.team));
  canvas.polyline(to_px(v, body), true, st.c.outline, st.w);
  // The heading sticks out of the front edge, so that it never covers the id.
  const PixelPoint front = v.to_px(c + f * half), tip = v.to_px(c + f * (half * 2.0));
  canvas.line(front, tip, st.c.outline, 4.0 * st.w);
  canvas.line(front, tip, st.c.team(r.team), 2.0 * st.w);
  if (st.s.show.labels) {
    // The id in black or white, whichever reads on the body.
    const Rgb ink = grey_level(st.c.team(r.team)) < 110 ? palette::kWhite : palette::kBlack;
    canvas.text(v.to_px(c), std::to_string(r.id), v.to_px(half) * 0.85, ink, HAlign::Centre,
                VAlign::Middle, true);
  }
  canvas.end_group();
}

// The role letter at the robot's upper right, drawn after every robot so none hides it.
void draw_role(Canvas& canvas, const Style& st, const RobotMark& r) {
  if (r.role == 0) return;
  const FieldView& v = st.v;
  const PixelPoint centre = v.to_px(r.pose.position_m);
  const double off = v.to_px(v.field.robot_size_m / 2.0) * 1.2;
  const std::string text(1, r.role);
  const PixelPoint at{centre.x + off, centre.y - off};
  const double h = st.s.text_px, pad = 0.2 * h;
  const TextSize size = canvas.text_size(text, h, true);
  canvas.fill_rectangle({at.x - pad, at.y - size.height_px - pad},
                        {at.x + size.width_px + pad, at.y + pad}, palette::kBlack);
  canvas.text(at, text, h, palette::kWhite, HAlign::Left, VAlign::Bottom, true);
}

void draw_target(Canvas& canvas, const Style& st, const TargetMark& t) {
  const PixelPoint p = st.v.to_px(t.position_m);
  draw_cross(canvas, p, 5.0 * st.w, st.c.outline, 4.0 * st.w);
  draw_cross(canvas, p, 5.0 * st.w, st.c.team(t.team), 2.0 * st.w);
}

void draw_dotted(Canvas& canvas, const std::vector<PixelPoint>& pts, Rgb colour, double w) {
  // Dots every few pixels along the polyline: the prediction must not look like a path.
  double carry = 0.0;
  const double step = 7.0 * w;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
    const double len = std::hypot(dx, dy);
    double d = carry;
    for (; d < len; d += step)
      canvas.fill_circle({pts[i - 1].x + dx * d / len, pts[i - 1].y + dy * d / len}, 1.6 * w,
                         colour);
    carry = d - len;
  }
}

bool plans_of(const FieldRenderSettings& s, TeamColor team, int robot_id) {
  return (!s.team || *s.team == team) && (!s.robot || *s.robot == robot_id);
}

// A robot moves at most a few centimetres a frame: a longer step is a placement by the referee
// or a vision jump, and the trail breaks there rather than draw a line across the field.
constexpr double kTrailJumpM = 0.1;

Rgb trail_colour(const FigurePalette& c, const FieldScene& scene, double t_s) {
  const double span = std::max(scene.trail_to_s - scene.trail_from_s, 1e-9);
  return c.sequential((t_s - scene.trail_from_s) / span);
}

void draw_trail(Canvas& canvas, const Style& st, const FieldScene& scene, const TrailMark& t) {
  if (t.position_m.size() < 2) return;
  const Rgb own = t.team == TeamColor::None ? st.c.ball : st.c.team(t.team);
  const bool by_colour = st.s.trail == FieldRenderSettings::Trail::Colour;
  std::vector<PixelPoint> piece;
  const auto flush = [&] {
    if (!by_colour) canvas.polyline(piece, false, own, st.w);
    piece.clear();
  };
  for (std::size_t i = 0; i < t.position_m.size(); ++i) {
    if (i > 0 && distance(t.position_m[i], t.position_m[i - 1]) > kTrailJumpM) flush();
    if (by_colour && !piece.empty())
      canvas.line(piece.back(), st.v.to_px(t.position_m[i]), trail_colour(st.c, scene, t.time_s[i]),
                  2.0 * st.w);
    piece.push_back(st.v.to_px(t.position_m[i]));
  }
  flush();
  if (by_colour) return;
  double next = t.time_s.front();
  for (std::size_t i = 0; i < t.position_m.size(); ++i) {
    if (t.time_s[i] + 1e-9 < next) continue;
    canvas.fill_circle(st.v.to_px(t.position_m[i]), 2.2 * st.w, own);
    canvas.circle(st.v.to_px(t.position_m[i]), 2.2 * st.w, st.c.outline, 0.5 * st.w);
    next += kTrailDotPeriodS;
  }
}

// What the frame draws, so that the legend lists only that.
struct Drawn {
  std::vector<TeamColor> robot_teams;
  bool ball = false, prediction = false, trees = false, chosen = false, other_paths = false,
       targets = false, triangulation = false, roles = false, trails = false;
  std::vector<TeamColor> planners;
};

Drawn what_is_drawn(const FieldScene& scene, const FieldRenderSettings& s) {
  Drawn d;
  const auto add_team = [](std::vector<TeamColor>& v, TeamColor t) {
    if (std::find(v.begin(), v.end(), t) == v.end()) v.push_back(t);
  };
  if (s.show.robots)
    for (const RobotMark& r : scene.robots) {
      add_team(d.robot_teams, r.team);
      d.roles = d.roles || (s.show.labels && r.role != 0);
    }
  d.ball = s.show.ball && scene.ball_m.has_value();
  d.prediction = s.show.prediction && scene.ball_prediction_m.size() >= 2;
  for (const PlanMark& p : scene.plans) {
    if (!plans_of(s, p.team, p.robot_id)) continue;
    const bool tree = s.show.rrt && !p.tree_edge.empty();
    const bool path = s.show.paths && p.path_m.size() >= 2;
    d.trees = d.trees || tree;
    d.chosen = d.chosen || (path && p.chosen);
    d.other_paths = d.other_paths || (path && !p.chosen);
    if (tree || path) add_team(d.planners, p.team);
  }
  for (const TargetMark& t : scene.targets)
    if (s.show.targets && plans_of(s, t.team, t.robot_id)) {
      d.targets = true;
      add_team(d.planners, t.team);
    }
  for (const TriangulationMark& t : scene.triangulations)
    if (s.show.triangulation && (!s.team || *s.team == t.team) && !t.triangles.empty())
      d.triangulation = true;
  d.trails = s.show.trails && !scene.trails.empty();
  return d;
}

std::vector<LegendEntry> legend_for(const FieldScene& scene, const Style& st) {
  const Drawn d = what_is_drawn(scene, st.s);
  const FigurePalette c = st.c;
  const double w = st.w;
  std::vector<LegendEntry> out;
  for (TeamColor t : d.robot_teams)
    out.push_back(
        {fmt::format("{} robot (id, heading)", to_string(t)),
         [c, t, w](Canvas& cv, PixelPoint p, double u) {
           cv.fill_rectangle({p.x - 6 * u, p.y - 6 * u}, {p.x + 6 * u, p.y + 6 * u}, c.team(t));
           cv.rectangle({p.x - 6 * u, p.y - 6 * u}, {p.x + 6 * u, p.y + 6 * u}, c.outline, w);
           cv.line({p.x + 6 * u, p.y}, {p.x + 9 * u, p.y}, c.outline, 3.0 * w);
         }});
  if (d.ball)
    out.push_back({"ball", [c, w](Canvas& cv, PixelPoint p, double u) {
                     cv.fill_circle(p, 4.5 * u, c.ball);
                     cv.circle(p, 4.5 * u, c.outline, w);
                   }});
  if (d.prediction)
    out.push_back({fmt::format("ball prediction ({:.1f} s)", scene.ball_prediction_horizon_s),
                   [c, w](Canvas& cv, PixelPoint p, double u) {
                     draw_dotted(cv, {{p.x - 9 * u, p.y}, {p.x + 9 * u, p.y}}, c.ball, w);
                   }});
  // One planning team: its colours; several: a neutral grey, and the text says so.
  const bool one = d.planners.size() <= 1;
  const TeamColor team = d.planners.empty() ? TeamColor::Yellow : d.planners.front();
  const Rgb path = one ? c.team(team) : Rgb{200, 200, 200};
  const Rgb tree = one ? c.tree(team) : Rgb{130, 130, 130};
  const std::string suffix = one ? "" : " (team colours)";
  if (d.trees)
    out.push_back({"RRT tree" + suffix, [tree, w](Canvas& cv, PixelPoint p, double u) {
                     cv.line({p.x - 9 * u, p.y + 4 * u}, p, tree, w);
                     cv.line(p, {p.x + 9 * u, p.y + 5 * u}, tree, w);
                     cv.line(p, {p.x + 7 * u, p.y - 5 * u}, tree, w);
                   }});
  if (d.chosen)
    out.push_back({"chosen path", [path, w](Canvas& cv, PixelPoint p, double u) {
                     cv.line({p.x - 9 * u, p.y}, {p.x + 9 * u, p.y}, path, 3.0 * w);
                   }});
  if (d.other_paths)
    out.push_back({"other RRT path", [path, w](Canvas& cv, PixelPoint p, double u) {
                     cv.line({p.x - 9 * u, p.y}, {p.x + 9 * u, p.y}, path, w);
                   }});
  if (d.targets)
    out.push_back({"target", [path, w](Canvas& cv, PixelPoint p, double u) {
                     draw_cross(cv, p, 5.0 * u, path, 2.0 * w);
                   }});
  if (d.triangulation)
    out.push_back(
        {"Delaunay triangulation (assistant)", [c, w](Canvas& cv, PixelPoint p, double u) {
           cv.polyline({{p.x - 8 * u, p.y + 5 * u}, {p.x + 8 * u, p.y + 5 * u}, {p.x, p.y - 6 * u}},
                       true, c.triangulation, w);
         }});
  if (d.roles)
    out.push_back({"G/M/A role", [](Canvas& cv, PixelPoint p, double u) {
                     cv.fill_rectangle({p.x - 6 * u, p.y - 7 * u}, {p.x + 6 * u, p.y + 7 * u},
                                       palette::kBlack);
                     cv.text(p, "M", 10.0 * u, palette::kWhite, HAlign::Centre, VAlign::Middle,
                             true);
                   }});
  if (d.trails) {
    if (st.s.trail == FieldRenderSettings::Trail::Colour) {
      out.push_back(
          {fmt::format("trail, t = {:.1f} s ({}) to {:.1f} s ({})", scene.trail_from_s,
                       c.sequential_start(), scene.trail_to_s, c.sequential_end()),
           [c, w](Canvas& cv, PixelPoint p, double u) {
             for (int i = 0; i < 6; ++i) {
               const double x0 = p.x - 9 * u + 3 * u * i;
               cv.line({x0, p.y}, {x0 + 3 * u, p.y}, c.sequential((i + 0.5) / 6.0), 2.0 * w);
             }
           }});
    } else {
      out.push_back({fmt::format("trail, a dot every {:.1f} s ({:.1f} s to {:.1f} s)",
                                 kTrailDotPeriodS, scene.trail_from_s, scene.trail_to_s),
                     [c, w](Canvas& cv, PixelPoint p, double u) {
                       cv.line({p.x - 9 * u, p.y}, {p.x + 9 * u, p.y}, c.outline, w);
                       for (double x : {-6.0, 0.0, 6.0})
                         cv.fill_circle({p.x + x * u, p.y}, 2.2 * w, c.outline);
                     }});
    }
  }
  return out;
}

double legend_strip(const FieldScene& scene, const FieldRenderSettings& s) {
  if (!s.legend) return 0.0;
  if (s.height_px > 0.0) return kScreenLegendStripPx * s.text_px / 10.0;
  // Sized to the legend's rows: measured on a scratch canvas of the same font.
  const Canvas measure(s.width_px, 10.0, {255, 255, 255}, s.canvas);
  const FieldView v = FieldView::fit(scene.field, {0, 0}, s.width_px, s.width_px);
  const Style st{s, s.colours, v, s.stroke_px};
  double h =
      legend_height(measure, legend_for(scene, st), s.width_px - 2.0 * s.text_px, s.text_px) +
      0.8 * s.text_px;
  if (s.caption) h += 2.2 * s.text_px;
  return h;
}

FieldRegion region_of(const FieldGeometry& field, const FieldRenderSettings& s) {
  if (s.crop) return *s.crop;
  const double x = field.half_length_m() + field.goal_depth_m + field.wall_thickness_m;
  const double y = field.half_width_m() + field.wall_thickness_m;
  return {{-x, -y}, {x, y}};
}

double field_height(const FieldGeometry& field, const FieldRenderSettings& s) {
  const FieldRegion r = region_of(field, s);
  const double margin = 4.0 * s.stroke_px;
  return (s.width_px - 2.0 * margin) * (r.max_m.y - r.min_m.y) / (r.max_m.x - r.min_m.x) +
         2.0 * margin;
}

FieldView view_of(const FieldGeometry& field, const FieldRenderSettings& s, double height,
                  double strip) {
  const double m = 4.0 * s.stroke_px;
  if (!s.crop) return FieldView::fit(field, {m, m}, s.width_px - 2.0 * m, height - 2.0 * m - strip);
  return FieldView::fit_region(field, s.crop->min_m, s.crop->max_m, {m, m}, s.width_px - 2.0 * m,
                               height - 2.0 * m - strip);
}

}  // namespace

std::string robot_group_id(TeamColor team, int id) {
  return fmt::format("robot-{}-{}", to_string(team), id);
}

std::string rrt_group_id(TeamColor team, int robot_id, int call) {
  return fmt::format("rrt-{}-{}-{}", to_string(team), robot_id, call);
}

void draw_field_floor(Canvas& canvas, const FieldView& v, Rgb floor, Rgb surround) {
  const FieldGeometry& f = v.field;
  const double hx = f.half_length_m(), hy = f.half_width_m(), t = f.wall_thickness_m;
  canvas.fill_rectangle(v.to_px({-hx - f.goal_depth_m - t, hy + t}),
                        v.to_px({hx + f.goal_depth_m + t, -hy - t}), surround);
  canvas.fill_polygon(to_px(v, field_outline(f)), floor);
  const double gy = f.goal_width_m / 2.0;
  for (double side : {-1.0, 1.0})
    canvas.fill_polygon(to_px(v, {{side * hx, gy},
                                  {side * (hx + f.goal_depth_m), gy},
                                  {side * (hx + f.goal_depth_m), -gy},
                                  {side * hx, -gy}}),
                        floor);
}

void draw_field_lines(Canvas& canvas, const FieldView& v, Rgb colour, double w) {
  const FieldGeometry& f = v.field;
  const double hx = f.half_length_m(), hy = f.half_width_m(), gy = f.goal_width_m / 2.0;
  for (double side : {-1.0, 1.0}) {
    canvas.polyline(to_px(v, {{side * hx, gy},
                              {side * (hx + f.goal_depth_m), gy},
                              {side * (hx + f.goal_depth_m), -gy},
                              {side * hx, -gy}}),
                    false, colour, 2.0 * w);
    const double ay = f.goal_area_width_m / 2.0, ax = side * (hx - f.goal_area_depth_m);
    canvas.polyline(to_px(v, {{side * hx, ay}, {ax, ay}, {ax, -ay}, {side * hx, -ay}}), false,
                    colour, w);
    // The small arc in front of the goal area: 0.20 m along its line, 0.05 m deep.
    std::vector<Vec2> arc;
    for (int i = 0; i <= 16; ++i) {
      const double a = std::numbers::pi * (i / 16.0 - 0.5);
      arc.push_back({ax - side * 0.05 * std::cos(a), 0.10 * std::sin(a)});
    }
    canvas.polyline(to_px(v, arc), false, colour, w);
    draw_cross(canvas, v.to_px({side * f.penalty_mark_x_m, 0.0}), 3.0 * w, colour, w);
    for (double sy : {-1.0, 1.0})
      draw_cross(canvas, v.to_px({side * f.free_ball_mark_x_m, sy * f.free_ball_mark_y_m}), 3.0 * w,
                 colour, w);
  }
  canvas.polyline(to_px(v, field_outline(f)), true, colour, 2.0 * w);
  canvas.line(v.to_px({0.0, hy}), v.to_px({0.0, -hy}), colour, w);
  canvas.circle(v.to_px({0.0, 0.0}), v.to_px(f.centre_radius_m), colour, w);
}

void draw_field_markings(Canvas& canvas, const FieldView& v) {
  draw_field_floor(canvas, v, palette::kFieldFloor, palette::kFieldSurround);
  draw_field_lines(canvas, v, palette::kFieldLine);
}

FieldView field_view_of(const FieldGeometry& field, const FieldRenderSettings& settings) {
  FieldScene scene;
  scene.field = field;
  const double strip = legend_strip(scene, settings);
  const double height =
      settings.height_px > 0.0 ? settings.height_px : field_height(field, settings) + strip;
  return view_of(field, settings, height, strip);
}

Canvas render_field(const FieldScene& scene, const FieldRenderSettings& settings) {
  const FieldRenderSettings& s = settings;
  const FigurePalette& c = s.colours;
  const double strip = legend_strip(scene, s);
  const double height = s.height_px > 0.0 ? s.height_px : field_height(scene.field, s) + strip;
  Canvas canvas(s.width_px, height, c.field_surround, s.canvas);
  const Style st{s, c, view_of(scene.field, s, height, strip), s.stroke_px};
  const FieldView& v = st.v;
  const double w = st.w;
  const double m = 4.0 * w;
  canvas.begin_clip({m, m}, {s.width_px - m, height - m - strip});
  draw_field_floor(canvas, v, c.field_floor, c.field_surround);
  draw_field_lines(canvas, v, c.field_line, w);

  if (s.show.triangulation)
    for (const TriangulationMark& tri : scene.triangulations) {
      if (s.team && *s.team != tri.team) continue;
      for (std::size_t k = 0; k < tri.triangles.size(); ++k) {
        std::vector<Vec2> corners;
        for (int i : tri.triangles[k]) corners.push_back(tri.vertex_m[static_cast<std::size_t>(i)]);
        if (static_cast<int>(k) == tri.ball_triangle)
          canvas.fill_polygon_alpha(to_px(v, corners), palette::kPurple, 0.25);
        canvas.polyline(to_px(v, corners), true, c.triangulation, w);
      }
      for (Vec2 p : tri.vertex_m) canvas.fill_circle(v.to_px(p), 1.5 * w, c.triangulation);
    }
  if (s.show.rrt)
    for (const PlanMark& p : scene.plans) {
      if (!plans_of(s, p.team, p.robot_id)) continue;
      if (p.tree_edge.empty()) continue;
      const auto n = static_cast<std::int32_t>(p.tree_vertex_m.size());
      canvas.begin_group(rrt_group_id(p.team, p.robot_id, p.call));
      for (const RrtEdge& e : p.tree_edge) {
        if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n) continue;
        canvas.line(v.to_px(p.tree_vertex_m[static_cast<std::size_t>(e.from)]),
                    v.to_px(p.tree_vertex_m[static_cast<std::size_t>(e.to)]), c.tree(p.team), w);
      }
      // Every vertex as a dot: a tree's size is read off the figure (and two vertices at one
      // place still count twice in its SVG).
      for (Vec2 q : p.tree_vertex_m) canvas.fill_circle(v.to_px(q), 1.2 * w, c.tree(p.team));
      canvas.end_group();
    }
  if (s.show.paths) {
    for (const PlanMark& p : scene.plans)
      if (!p.chosen && plans_of(s, p.team, p.robot_id))
        canvas.polyline(to_px(v, p.path_m), false, c.team(p.team), w);
    for (const PlanMark& p : scene.plans)
      if (p.chosen && plans_of(s, p.team, p.robot_id))
        canvas.polyline(to_px(v, p.path_m), false, c.team(p.team), 3.0 * w);
  }
  if (s.show.trails)
    for (const TrailMark& t : scene.trails) draw_trail(canvas, st, scene, t);
  if (s.show.targets)
    for (const TargetMark& t : scene.targets)
      if (plans_of(s, t.team, t.robot_id)) draw_target(canvas, st, t);
  if (s.show.prediction && scene.ball_prediction_m.size() >= 2) {
    draw_dotted(canvas, to_px(v, scene.ball_prediction_m), c.ball, w);
    canvas.circle(v.to_px(scene.ball_prediction_m.back()), v.to_px(scene.field.ball_radius_m),
                  c.ball, w);
  }
  if (s.show.robots) {
    for (const RobotMark& r : scene.robots) draw_robot(canvas, st, r);
    if (s.show.labels)
      for (const RobotMark& r : scene.robots) draw_role(canvas, st, r);
  }
  if (s.show.ball && scene.ball_m) {
    canvas.begin_group(kBallGroupId);
    canvas.fill_circle(v.to_px(*scene.ball_m), v.to_px(scene.field.ball_radius_m), c.ball);
    canvas.circle(v.to_px(*scene.ball_m), v.to_px(scene.field.ball_radius_m), c.outline, w);
    canvas.end_group();
  }
  canvas.end_clip();

  if (s.legend) {
    const double top = height - strip;
    draw_legend_rows(canvas, legend_for(scene, st), {s.text_px, top + 0.4 * s.text_px},
                     s.width_px - 2.0 * s.text_px, s.text_px, c.legend_text);
    if (s.caption)
      canvas.text({s.text_px, height - 0.8 * s.text_px}, scene.caption, 1.1 * s.text_px,
                  c.legend_text, HAlign::Left, VAlign::Bottom, true);
  }
  return canvas;
}

}  // namespace vsss::reports

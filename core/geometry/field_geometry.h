// The field as data (IEEE VSSS rules, see docs/vsss-rules.md): the 3 vs 3 field by
// default, the 5 vs 5 field loadable. Metres, origin at the centre, x along the length.
#pragma once
#include <string>

#include "core/geometry/vec2.h"

namespace vsss {

enum class Quadrant : int { None = 0, Q1 = 1, Q2 = 2, Q3 = 3, Q4 = 4 };

struct FieldGeometry {
  double length_m = 1.50;  // inside the walls, along x
  double width_m = 1.30;   // inside the walls, along y
  double wall_thickness_m = 0.025;
  double corner_triangle_m = 0.07;  // legs of the right triangles filling each corner
  double centre_radius_m = 0.20;
  double goal_width_m = 0.40;
  double goal_depth_m = 0.10;
  double goal_area_width_m = 0.70;
  double goal_area_depth_m = 0.15;
  double penalty_mark_x_m = 0.375;
  double free_ball_mark_x_m = 0.375;
  double free_ball_mark_y_m = 0.25;
  double free_ball_robot_distance_m = 0.20;
  double robot_size_m = 0.075;
  double ball_radius_m = 0.0215;

  static FieldGeometry division_b() { return {}; }
  static FieldGeometry division_a();

  double half_length_m() const { return length_m / 2.0; }
  double half_width_m() const { return width_m / 2.0; }

  // Inside the walls (corner triangles excluded), shrunk by `margin_m`.
  bool contains(Vec2 p, double margin_m = 0.0) const;
  // Inside the rectangle of the goal area in front of the goal at x = -L/2 (own, when the team
  // attacks +x) or x = +L/2 (enemy).
  bool in_own_goal_area(Vec2 p, double margin_m = 0.0) const;
  bool in_enemy_goal_area(Vec2 p, double margin_m = 0.0) const;
  Vec2 own_goal_centre() const { return {-half_length_m(), 0.0}; }
  Vec2 enemy_goal_centre() const { return {half_length_m(), 0.0}; }
  Vec2 free_ball_mark(Quadrant q) const;
  static Quadrant quadrant_of(Vec2 p);
};

// Reads a field from JSON (keys as the member names); absent keys keep the 3 vs 3 values.
// Throws ConfigError naming the file on a malformed value.
FieldGeometry load_field_geometry(const std::string& path);
std::string field_geometry_to_json(const FieldGeometry& field);
FieldGeometry field_geometry_from_json(const std::string& json_text, const std::string& origin);

}  // namespace vsss

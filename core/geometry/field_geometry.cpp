#include "core/geometry/field_geometry.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/config_error.h"

namespace vsss {

FieldGeometry FieldGeometry::division_a() {
  FieldGeometry f;
  f.length_m = 2.20;
  f.width_m = 1.80;
  f.goal_width_m = 0.40;
  f.goal_depth_m = 0.15;
  f.goal_area_width_m = 0.80;
  f.goal_area_depth_m = 0.35;
  f.penalty_mark_x_m = 0.725;
  f.free_ball_mark_x_m = 0.55;
  f.free_ball_mark_y_m = 0.40;
  f.centre_radius_m = 0.25;
  return f;
}

bool FieldGeometry::contains(Vec2 p, double margin_m) const {
  const double hx = half_length_m() - margin_m, hy = half_width_m() - margin_m;
  if (!(std::abs(p.x) <= hx && std::abs(p.y) <= hy)) return false;
  // The corner triangle's hypotenuse: |x| + |y| <= hx + hy - leg, shrunk by the margin along
  // its normal.
  const double limit =
      half_length_m() + half_width_m() - corner_triangle_m - margin_m * std::sqrt(2.0);
  return std::abs(p.x) + std::abs(p.y) <= limit;
}

bool FieldGeometry::in_own_goal_area(Vec2 p, double margin_m) const {
  return p.x <= -half_length_m() + goal_area_depth_m + margin_m &&
         std::abs(p.y) <= goal_area_width_m / 2.0 + margin_m;
}

bool FieldGeometry::in_enemy_goal_area(Vec2 p, double margin_m) const {
  return p.x >= half_length_m() - goal_area_depth_m - margin_m &&
         std::abs(p.y) <= goal_area_width_m / 2.0 + margin_m;
}

Vec2 FieldGeometry::free_ball_mark(Quadrant q) const {
  switch (q) {
    case Quadrant::Q1: return {free_ball_mark_x_m, free_ball_mark_y_m};
    case Quadrant::Q2: return {-free_ball_mark_x_m, free_ball_mark_y_m};
    case Quadrant::Q3: return {-free_ball_mark_x_m, -free_ball_mark_y_m};
    case Quadrant::Q4: return {free_ball_mark_x_m, -free_ball_mark_y_m};
    case Quadrant::None: break;
  }
  return {};
}

Quadrant FieldGeometry::quadrant_of(Vec2 p) {
  if (p.x >= 0.0) return p.y >= 0.0 ? Quadrant::Q1 : Quadrant::Q4;
  return p.y >= 0.0 ? Quadrant::Q2 : Quadrant::Q3;
}

namespace {

// clang-format 14 does not settle on one layout for this list.
// clang-format off
#define VSSS_FIELD_MEMBERS(X)                                                         \
  X(length_m) X(width_m) X(wall_thickness_m) X(corner_triangle_m) X(centre_radius_m)  \
  X(goal_width_m) X(goal_depth_m) X(goal_area_width_m) X(goal_area_depth_m)           \
  X(penalty_mark_x_m) X(free_ball_mark_x_m) X(free_ball_mark_y_m)                     \
  X(free_ball_robot_distance_m) X(robot_size_m) X(ball_radius_m)
// clang-format on

}  // namespace

namespace {
// Every dimension at most this: several times a 5-a-side field (2.2 x 1.8 m). A field kilometres
// wide in a log would size grids and images past any memory.
constexpr int kMaxFieldDimension_m = 10;
}  // namespace

FieldGeometry field_geometry_from_json(const std::string& json_text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(origin + ": " + e.what());
  }
  if (!j.is_object()) throw ConfigError(origin + ": a field is a JSON object");
  FieldGeometry f;
  for (const auto& [key, value] : j.items()) {
    bool known = false;
#define VSSS_READ(member)                                                                       \
  if (key == #member) {                                                                         \
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0 || \
        value.get<double>() > kMaxFieldDimension_m)                                             \
      throw ConfigError(origin + ": field key '" + key + "' must be a number from 0 to " +      \
                        std::to_string(kMaxFieldDimension_m) + " m");                           \
    f.member = value.get<double>();                                                             \
    known = true;                                                                               \
  }
    VSSS_FIELD_MEMBERS(VSSS_READ)
#undef VSSS_READ
    if (!known) throw ConfigError(origin + ": unknown field key '" + key + "'");
  }
  if (f.length_m <= 0 || f.width_m <= 0) throw ConfigError(origin + ": the field needs a size");
  return f;
}

std::string field_geometry_to_json(const FieldGeometry& f) {
  nlohmann::ordered_json j;
#define VSSS_WRITE(member) j[#member] = f.member;
  VSSS_FIELD_MEMBERS(VSSS_WRITE)
#undef VSSS_WRITE
  return j.dump(2);
}

FieldGeometry load_field_geometry(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the field file");
  std::stringstream ss;
  ss << in.rdbuf();
  return field_geometry_from_json(ss.str(), path);
}

}  // namespace vsss

#include "export/scene_messages.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

namespace vsss::mcap {

using nlohmann::json;

namespace {

// 0.1 mm and 1e-4 rad (see the header).
double round_to(double v, double step) {
  return std::round(v / step) * step;
}
double len(double m) {
  return round_to(m, 1e-4);
}

json time_json(std::uint64_t ns) {
  return {{"sec", ns / 1'000'000'000u}, {"nsec", ns % 1'000'000'000u}};
}
json zero_duration() {
  return {{"sec", 0}, {"nsec", 0}};
}

struct Rgba {
  double r, g, b, a;
};
json color(const Rgba& c) {
  return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}};
}
constexpr Rgba kYellow{1.0, 0.85, 0.0, 1.0};
constexpr Rgba kBlue{0.15, 0.45, 1.0, 1.0};
constexpr Rgba kWhite{0.95, 0.95, 0.95, 1.0};
constexpr Rgba kPitch{0.05, 0.25, 0.1, 1.0};
constexpr Rgba kBall{1.0, 0.45, 0.0, 1.0};
Rgba team_color(TeamColor t, double alpha = 1.0) {
  Rgba c = t == TeamColor::Yellow ? kYellow : kBlue;
  c.a = alpha;
  return c;
}

json point(Vec2 p, double z = 0.0) {
  return {{"x", len(p.x)}, {"y", len(p.y)}, {"z", len(z)}};
}
json vector3(double x, double y, double z) {
  return {{"x", len(x)}, {"y", len(y)}, {"z", len(z)}};
}
// A rotation about z by `yaw_rad`, as a quaternion.
json pose(Vec2 p, double z = 0.0, double yaw_rad = 0.0) {
  const double half = round_to(yaw_rad, 1e-4) / 2.0;
  return {{"position", point(p, z)},
          {"orientation",
           {{"x", 0.0},
            {"y", 0.0},
            {"z", round_to(std::sin(half), 1e-6)},
            {"w", round_to(std::cos(half), 1e-6)}}}};
}

// An entity with every required field, its primitive lists empty.
json entity(const std::string& id, std::uint64_t ns) {
  json e = {
      {"timestamp", time_json(ns)},  {"frame_id", kFieldFrameId}, {"id", id},
      {"lifetime", zero_duration()}, {"frame_locked", false},     {"metadata", json::array()}};
  for (const char* k :
       {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"})
    e[k] = json::array();
  return e;
}

// foxglove.LineType
enum class LineType { Strip = 0, Loop = 1, List = 2 };
json line(LineType type, const std::vector<Vec2>& points, double thickness_m, const Rgba& c,
          double z = 0.002) {
  json pts = json::array();
  for (Vec2 p : points) pts.push_back(point(p, z));
  return {{"type", static_cast<int>(type)}, {"pose", pose({0.0, 0.0})}, {"thickness", thickness_m},
          {"scale_invariant", false},       {"points", std::move(pts)}, {"color", color(c)},
          {"colors", json::array()},        {"indices", json::array()}};
}

json scene(std::vector<json> entities, std::uint64_t ns) {
  json deletion = {{"timestamp", time_json(ns)}, {"type", 1}, {"id", ""}};  // ALL
  return {{"deletions", json::array({deletion})}, {"entities", std::move(entities)}};
}

std::string team_prefix(TeamColor t) {
  return to_string(t);
}

std::vector<Vec2> circle(Vec2 c, double r, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    pts.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return pts;
}

}  // namespace

std::string field_scene(const FieldGeometry& f, std::uint64_t time_ns) {
  json e = entity("field", time_ns);
  const double hl = f.half_length_m(), hw = f.half_width_m(), c = f.corner_triangle_m;
  const double gw = f.goal_width_m / 2.0, gd = f.goal_depth_m;
  // The pitch: a thin floor under everything, with the goals' depth.
  e["cubes"].push_back({{"pose", pose({0.0, 0.0}, -0.002)},
                        {"size", vector3(f.length_m + 2.0 * gd, f.width_m, 0.002)},
                        {"color", color(kPitch)}});
  // The walls inside, corner triangles cut off, open at the goal mouths: one loop from the
  // +x goal's mouth round the field and both goals.
  const std::vector<Vec2> walls{{hl, gw},      {hl + gd, gw},   {hl + gd, -gw}, {hl, -gw},
                                {hl, -hw + c}, {hl - c, -hw},   {-hl + c, -hw}, {-hl, -hw + c},
                                {-hl, -gw},    {-hl - gd, -gw}, {-hl - gd, gw}, {-hl, gw},
                                {-hl, hw - c}, {-hl + c, hw},   {hl - c, hw},   {hl, hw - c}};
  e["lines"].push_back(line(LineType::Loop, walls, 0.01, kWhite));
  // Goal lines across the mouths, the halfway line, the goal areas, the centre circle.
  e["lines"].push_back(line(LineType::List,
                            {{hl, gw}, {hl, -gw}, {-hl, gw}, {-hl, -gw}, {0.0, hw}, {0.0, -hw}},
                            0.004, kWhite));
  const double aw = f.goal_area_width_m / 2.0, ad = f.goal_area_depth_m;
  e["lines"].push_back(
      line(LineType::Strip, {{hl, aw}, {hl - ad, aw}, {hl - ad, -aw}, {hl, -aw}}, 0.004, kWhite));
  e["lines"].push_back(line(
      LineType::Strip, {{-hl, aw}, {-hl + ad, aw}, {-hl + ad, -aw}, {-hl, -aw}}, 0.004, kWhite));
  e["lines"].push_back(
      line(LineType::Loop, circle({0.0, 0.0}, f.centre_radius_m, 48), 0.004, kWhite));
  // The goals tinted: which goal is which is named in the referee channel, not here.
  return scene({std::move(e)}, time_ns).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string robots_scene(const FieldGeometry& f, const std::vector<RobotMarker>& robots,
                         const std::optional<Vec2>& ball_m, std::uint64_t time_ns) {
  std::vector<json> entities;
  const double size = f.robot_size_m;
  const double height = 0.05;
  for (const RobotMarker& r : robots) {
    json e = entity(team_prefix(r.team) + "/" + std::to_string(r.id), time_ns);
    e["metadata"].push_back({{"key", "team"}, {"value", team_prefix(r.team)}});
    e["metadata"].push_back({{"key", "robot"}, {"value", std::to_string(r.id)}});
    if (!r.role.empty()) e["metadata"].push_back({{"key", "role"}, {"value", r.role}});
    e["cubes"].push_back({{"pose", pose(r.pose.position_m, height / 2.0, r.pose.heading_rad)},
                          {"size", vector3(size, size, height)},
                          {"color", color(team_color(r.team))}});
    e["arrows"].push_back({{"pose", pose(r.pose.position_m, height + 0.005, r.pose.heading_rad)},
                           {"shaft_length", 0.05},
                           {"shaft_diameter", 0.008},
                           {"head_length", 0.025},
                           {"head_diameter", 0.02},
                           {"color", color(kWhite)}});
    e["texts"].push_back({{"pose", pose(r.pose.position_m, height + 0.04)},
                          {"billboard", true},
                          {"font_size", 14.0},
                          {"scale_invariant", true},
                          {"color", color(kWhite)},
                          {"text", r.label}});
    entities.push_back(std::move(e));
  }
  if (ball_m) {
    json e = entity("ball", time_ns);
    const double d = 2.0 * f.ball_radius_m;
    e["spheres"].push_back({{"pose", pose(*ball_m, f.ball_radius_m)},
                            {"size", vector3(d, d, d)},
                            {"color", color(kBall)}});
    entities.push_back(std::move(e));
  }
  return scene(std::move(entities), time_ns).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string plans_scene(const std::vector<PlanMarker>& plans,
                        const std::vector<TargetMarker>& targets, std::uint64_t time_ns) {
  std::map<std::string, json> by_robot;  // one entity per robot, in a stable order
  auto robot_entity = [&](TeamColor t, int robot) -> json& {
    const std::string id = team_prefix(t) + "/" + std::to_string(robot);
    auto it = by_robot.find(id);
    if (it == by_robot.end()) it = by_robot.emplace(id, entity(id, time_ns)).first;
    return it->second;
  };
  for (const PlanMarker& p : plans) {
    if (p.path_m.size() < 2) continue;
    robot_entity(p.team, p.robot)["lines"].push_back(
        line(LineType::Strip, p.path_m, p.chosen ? 0.008 : 0.003,
             team_color(p.team, p.chosen ? 1.0 : 0.5), p.chosen ? 0.004 : 0.003));
  }
  for (const TargetMarker& t : targets) {
    robot_entity(t.team, t.robot)["cylinders"].push_back(
        {{"pose", pose(t.target_m, 0.003)},
         {"size", vector3(0.03, 0.03, 0.004)},
         {"bottom_scale", 1.0},
         {"top_scale", 1.0},
         {"color", color(team_color(t.team, 0.8))}});
  }
  std::vector<json> entities;
  for (auto& [id, e] : by_robot) entities.push_back(std::move(e));
  return scene(std::move(entities), time_ns).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string rrt_trees_scene(const std::vector<TreeMarker>& trees, std::uint64_t time_ns) {
  std::vector<json> entities;
  for (const TreeMarker& t : trees) {
    json e = entity(
        team_prefix(t.team) + "/" + std::to_string(t.robot) + "/rrt/" + std::to_string(t.call),
        time_ns);
    std::vector<Vec2> segments;
    segments.reserve(2 * t.edge.size());
    const auto n = static_cast<std::int32_t>(t.vertex_m.size());
    for (const RrtEdge& edge : t.edge) {
      if (edge.from < 0 || edge.to < 0 || edge.from >= n || edge.to >= n) continue;
      segments.push_back(t.vertex_m[static_cast<std::size_t>(edge.from)]);
      segments.push_back(t.vertex_m[static_cast<std::size_t>(edge.to)]);
    }
    e["lines"].push_back(line(LineType::List, segments, 0.0015, team_color(t.team, 0.4), 0.001));
    entities.push_back(std::move(e));
  }
  return scene(std::move(entities), time_ns).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string triangulation_scene(const std::vector<TriangulationMarker>& marks,
                                std::uint64_t time_ns) {
  std::vector<json> entities;
  for (const TriangulationMarker& m : marks) {
    json e = entity(team_prefix(m.team) + "/triangulation", time_ns);
    std::vector<Vec2> segments;
    const auto n = static_cast<int>(m.vertex_m.size());
    auto valid = [n](const std::array<int, 3>& t) {
      for (int i : t)
        if (i < 0 || i >= n) return false;
      return true;
    };
    for (const auto& t : m.triangles) {
      if (!valid(t)) continue;
      for (int k = 0; k < 3; ++k) {
        segments.push_back(m.vertex_m[static_cast<std::size_t>(t[k])]);
        segments.push_back(m.vertex_m[static_cast<std::size_t>(t[(k + 1) % 3])]);
      }
    }
    e["lines"].push_back(line(LineType::List, segments, 0.002, team_color(m.team, 0.5), 0.001));
    if (m.ball_triangle >= 0 && m.ball_triangle < static_cast<int>(m.triangles.size()) &&
        valid(m.triangles[static_cast<std::size_t>(m.ball_triangle)])) {
      json pts = json::array();
      for (int i : m.triangles[static_cast<std::size_t>(m.ball_triangle)])
        pts.push_back(point(m.vertex_m[static_cast<std::size_t>(i)], 0.0005));
      e["triangles"].push_back({{"pose", pose({0.0, 0.0})},
                                {"points", std::move(pts)},
                                {"color", color(team_color(m.team, 0.25))},
                                {"colors", json::array()},
                                {"indices", json::array()}});
    }
    entities.push_back(std::move(e));
  }
  return scene(std::move(entities), time_ns).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string log_message(LogLevel level, const std::string& name, const std::string& message,
                        std::uint64_t time_ns) {
  return json{{"timestamp", time_json(time_ns)},
              {"level", static_cast<int>(level)},
              {"message", message},
              {"name", name},
              {"file", ""},
              {"line", 0}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace vsss::mcap

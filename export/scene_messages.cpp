#include "export/scene_messages.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "export/json_text.h"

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

bool valid_triangle(const TriangulationMarker& m, const std::array<int, 3>& t) {
  for (int i : t)
    if (i < 0 || i >= static_cast<int>(m.vertex_m.size())) return false;
  return true;
}

std::string text(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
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

namespace {

// The same shapes written straight into text (json_text.h), for the messages of every frame.
void write_time(JsonText& j, std::uint64_t ns) {
  j.begin_object()
      .field("sec", ns / 1'000'000'000u)
      .field("nsec", ns % 1'000'000'000u)
      .end_object();
}
void write_color(JsonText& j, const Rgba& c) {
  j.begin_object().field("r", c.r).field("g", c.g).field("b", c.b).field("a", c.a).end_object();
}
void write_vector3(JsonText& j, double x, double y, double z) {
  j.begin_object().field("x", len(x)).field("y", len(y)).field("z", len(z)).end_object();
}
void write_pose(JsonText& j, Vec2 p, double z = 0.0, double yaw_rad = 0.0) {
  const double half = round_to(yaw_rad, 1e-4) / 2.0;
  j.begin_object().key("position");
  write_vector3(j, p.x, p.y, z);
  j.key("orientation")
      .begin_object()
      .field("x", 0.0)
      .field("y", 0.0)
      .field("z", round_to(std::sin(half), 1e-5))
      .field("w", round_to(std::cos(half), 1e-5))
      .end_object()
      .end_object();
}
// A path's points to the millimetre: the paths are new at every tick, so each digit costs its
// bytes after compression, and a path drawn 0.1 mm off is the same on any screen.
void write_point_mm(JsonText& j, Vec2 p, double z) {
  j.begin_object()
      .field("x", round_to(p.x, 1e-3))
      .field("y", round_to(p.y, 1e-3))
      .field("z", round_to(z, 1e-4))
      .end_object();
}
// An entity's fields up to its metadata list, which is left open.
void open_entity(JsonText& j, std::string_view id, std::uint64_t ns) {
  j.begin_object().key("timestamp");
  write_time(j, ns);
  j.field("frame_id", kFieldFrameId).field("id", id).key("lifetime");
  write_time(j, 0);
  j.field("frame_locked", false).key("metadata").begin_array();
}
void empty_list(JsonText& j, std::string_view key) {
  j.key(key).begin_array().end_array();
}
void metadata(JsonText& j, std::string_view key, std::string_view value) {
  j.begin_object().field("key", key).field("value", value).end_object();
}
void open_scene(JsonText& j, std::uint64_t ns) {
  j.begin_object().key("deletions").begin_array().begin_object().key("timestamp");
  write_time(j, ns);
  j.field("type", 1).field("id", "").end_object().end_array().key("entities").begin_array();
}

}  // namespace

std::string robots_scene(const FieldGeometry& f, const std::vector<RobotMarker>& robots,
                         const std::optional<Vec2>& ball_m, std::uint64_t time_ns) {
  JsonText j;
  open_scene(j, time_ns);
  const double size = f.robot_size_m;
  const double height = 0.05;
  for (const RobotMarker& r : robots) {
    const std::string robot = std::to_string(r.id);
    open_entity(j, team_prefix(r.team) + "/" + robot, time_ns);
    metadata(j, "team", to_string(r.team));
    metadata(j, "robot", robot);
    if (!r.role.empty()) metadata(j, "role", r.role);
    j.end_array().key("arrows").begin_array().begin_object().key("pose");
    write_pose(j, r.pose.position_m, height + 0.005, r.pose.heading_rad);
    j.field("shaft_length", 0.05)
        .field("shaft_diameter", 0.008)
        .field("head_length", 0.025)
        .field("head_diameter", 0.02)
        .key("color");
    write_color(j, kWhite);
    j.end_object().end_array().key("cubes").begin_array().begin_object().key("pose");
    write_pose(j, r.pose.position_m, height / 2.0, r.pose.heading_rad);
    j.key("size");
    write_vector3(j, size, size, height);
    j.key("color");
    write_color(j, team_color(r.team));
    j.end_object().end_array();
    for (const char* k : {"spheres", "cylinders", "lines", "triangles"}) empty_list(j, k);
    j.key("texts").begin_array().begin_object().key("pose");
    write_pose(j, r.pose.position_m, height + 0.04);
    j.field("billboard", true).field("font_size", 14.0).field("scale_invariant", true).key("color");
    write_color(j, kWhite);
    j.field("text", r.label).end_object().end_array();
    empty_list(j, "models");
    j.end_object();
  }
  if (ball_m) {
    open_entity(j, "ball", time_ns);
    j.end_array();
    for (const char* k : {"arrows", "cubes"}) empty_list(j, k);
    const double d = 2.0 * f.ball_radius_m;
    j.key("spheres").begin_array().begin_object().key("pose");
    write_pose(j, *ball_m, f.ball_radius_m);
    j.key("size");
    write_vector3(j, d, d, d);
    j.key("color");
    write_color(j, kBall);
    j.end_object().end_array();
    for (const char* k : {"cylinders", "lines", "triangles", "texts", "models"}) empty_list(j, k);
    j.end_object();
  }
  j.end_array().end_object();
  return j.take();
}

std::string plans_scene(const std::vector<PlanMarker>& plans,
                        const std::vector<TargetMarker>& targets, std::uint64_t time_ns) {
  // One entity per robot, in team then robot order.
  std::map<std::pair<int, int>,
           std::pair<std::vector<const PlanMarker*>, std::vector<const TargetMarker*>>>
      by_robot;
  for (const PlanMarker& p : plans)
    if (p.path_m.size() >= 2) by_robot[{static_cast<int>(p.team), p.robot}].first.push_back(&p);
  for (const TargetMarker& t : targets)
    by_robot[{static_cast<int>(t.team), t.robot}].second.push_back(&t);
  JsonText j;
  open_scene(j, time_ns);
  for (const auto& [key, marks] : by_robot) {
    const auto team = static_cast<TeamColor>(key.first);
    open_entity(j, team_prefix(team) + "/" + std::to_string(key.second), time_ns);
    j.end_array();
    for (const char* k : {"arrows", "cubes", "spheres"}) empty_list(j, k);
    j.key("cylinders").begin_array();
    for (const TargetMarker* t : marks.second) {
      j.begin_object().key("pose");
      write_pose(j, t->target_m, 0.003);
      j.key("size");
      write_vector3(j, 0.03, 0.03, 0.004);
      j.field("bottom_scale", 1.0).field("top_scale", 1.0).key("color");
      write_color(j, team_color(team, 0.8));
      j.end_object();
    }
    j.end_array().key("lines").begin_array();
    for (const PlanMarker* p : marks.first) {
      const double z = p->chosen ? 0.004 : 0.003;
      j.begin_object().field("type", static_cast<int>(LineType::Strip)).key("pose");
      write_pose(j, {0.0, 0.0});
      j.field("thickness", p->chosen ? 0.008 : 0.003)
          .field("scale_invariant", false)
          .key("points")
          .begin_array();
      for (Vec2 q : p->path_m) write_point_mm(j, q, z);
      j.end_array().key("color");
      write_color(j, team_color(team, p->chosen ? 1.0 : 0.5));
      empty_list(j, "colors");
      empty_list(j, "indices");
      j.end_object();
    }
    j.end_array();
    for (const char* k : {"triangles", "texts", "models"}) empty_list(j, k);
    j.end_object();
  }
  j.end_array().end_object();
  return j.take();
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
  std::vector<std::string> triangles;
  for (const TriangulationMarker& m : marks) {
    json e = entity(team_prefix(m.team) + "/triangulation", time_ns);
    std::vector<Vec2> segments;
    for (const auto& t : m.triangles) {
      if (!valid_triangle(m, t)) continue;
      for (int k = 0; k < 3; ++k) {
        segments.push_back(m.vertex_m[static_cast<std::size_t>(t[k])]);
        segments.push_back(m.vertex_m[static_cast<std::size_t>(t[(k + 1) % 3])]);
      }
    }
    e["lines"].push_back(line(LineType::List, segments, 0.002, team_color(m.team, 0.5), 0.001));
    entities.push_back(std::move(e));
    triangles.push_back(ball_triangle_entity(m, time_ns));
  }
  return with_entities(text(scene(std::move(entities), time_ns)), triangles);
}

std::string ball_triangle_entity(const TriangulationMarker& m, std::uint64_t time_ns) {
  if (m.ball_triangle < 0 || m.ball_triangle >= static_cast<int>(m.triangles.size())) return "";
  const auto& t = m.triangles[static_cast<std::size_t>(m.ball_triangle)];
  if (!valid_triangle(m, t)) return "";
  json e = entity(team_prefix(m.team) + "/ball_triangle", time_ns);
  json pts = json::array();
  for (int i : t) pts.push_back(point(m.vertex_m[static_cast<std::size_t>(i)], 0.0005));
  e["triangles"].push_back({{"pose", pose({0.0, 0.0})},
                            {"points", std::move(pts)},
                            {"color", color(team_color(m.team, 0.25))},
                            {"colors", json::array()},
                            {"indices", json::array()}});
  return text(e);
}

std::string with_entities(std::string scene, const std::vector<std::string>& entities) {
  // The scene's text ends with its entity list and the object: "...]}" (keys in nlohmann's
  // sorted order, "entities" after "deletions").
  if (scene.size() < 2 || scene.compare(scene.size() - 2, 2, "]}") != 0)
    throw std::logic_error("with_entities: not a SceneUpdate's text");
  scene.resize(scene.size() - 2);
  bool empty = scene.back() == '[';
  for (const std::string& e : entities) {
    if (e.empty()) continue;
    if (!empty) scene += ',';
    scene += e;
    empty = false;
  }
  scene += "]}";
  return scene;
}

namespace {

// A time no match reaches: its text is found and replaced in a TimedText.
constexpr std::uint64_t kSentinelNs = 4'294'967'295ull * 1'000'000'000ull + 999'999'999ull;

}  // namespace

TimedText::TimedText(const std::function<std::string(std::uint64_t)>& build) {
  const std::string whole = build(kSentinelNs);
  const std::string sentinel = text(time_json(kSentinelNs));
  std::size_t from = 0;
  for (std::size_t at; (at = whole.find(sentinel, from)) != std::string::npos;
       from = at + sentinel.size())
    pieces_.push_back(whole.substr(from, at - from));
  pieces_.push_back(whole.substr(from));
}

std::string TimedText::at(std::uint64_t time_ns) const {
  const std::string time = text(time_json(time_ns));
  std::string out;
  out.reserve(pieces_.front().size() * pieces_.size() + time.size() * pieces_.size());
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (i > 0) out += time;
    out += pieces_[i];
  }
  return out;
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

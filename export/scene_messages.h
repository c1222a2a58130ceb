// The Foxglove messages of the export, as JSON text in the shape of the JSON schemas Foxglove
// publishes (`@foxglove/schemas`, kept in export/schemas/): `foxglove.SceneUpdate` for what the
// 3D panel draws on the field, `foxglove.Log` for the Log panel. Each function is given plain
// data in field coordinates (metres, radians; frame id "field") and the message's time, and knows
// nothing of match logs. Every field the schema marks required is written, empty when unused.
// Lengths are rounded to 0.1 mm and angles to 1e-4 rad: far below what a panel shows, and the
// JSON stays short (nlohmann prints the shortest text that reads back the rounded double).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/geometry/vec2.h"
#include "core/referee/team_color.h"
#include "core/trace/tick_trace.h"

namespace vsss::mcap {

inline constexpr const char* kSceneUpdateSchema = "foxglove.SceneUpdate";
inline constexpr const char* kLogSchema = "foxglove.Log";
inline constexpr const char* kFieldFrameId = "field";

struct RobotMarker {
  TeamColor team = TeamColor::None;
  int id = 0;
  Pose pose;
  std::string label;  // drawn above the robot: "Y1 main"
  std::string role;   // "" when the team has no trace; also the entity's metadata
};

// Every SceneUpdate starts by deleting what its channel drew before (a deletion of type ALL), so
// a robot that leaves the view, or a path no longer planned, does not linger. Foxglove applies
// deletions before entities, and per channel.

// The pitch (a dark floor), its walls with the corner triangles, both goals, the goal areas, the
// halfway line and the centre circle. The same for every frame: drawn anew each time so that a
// seek anywhere in the timeline shows it.
std::string field_scene(const FieldGeometry& field, std::uint64_t time_ns);
// Robots as cubes of the robot's size with a heading arrow and a label; the ball as a sphere.
std::string robots_scene(const FieldGeometry& field, const std::vector<RobotMarker>& robots,
                         const std::optional<Vec2>& ball_m, std::uint64_t time_ns);

struct PlanMarker {
  TeamColor team = TeamColor::None;
  int robot = 0;
  std::vector<Vec2> path_m;  // an RRT call's path
  bool chosen = false;       // the tick's last call: the path the robot follows
};
struct TargetMarker {
  TeamColor team = TeamColor::None;
  int robot = 0;
  Vec2 target_m;
};
// The paths (the chosen one thick, the others thin) and each robot's target (a small disc).
std::string plans_scene(const std::vector<PlanMarker>& plans,
                        const std::vector<TargetMarker>& targets, std::uint64_t time_ns);

struct TreeMarker {
  TeamColor team = TeamColor::None;
  int robot = 0;
  int call = 0;  // the RRT call's index in the robot's tick
  std::vector<Vec2> vertex_m;
  std::vector<RrtEdge> edge;
};
// RRT trees as line lists, one entity per call.
std::string rrt_trees_scene(const std::vector<TreeMarker>& trees, std::uint64_t time_ns);

struct TriangulationMarker {
  TeamColor team = TeamColor::None;
  std::vector<Vec2> vertex_m;                 // the samples' ball positions, field coordinates
  std::vector<std::array<int, 3>> triangles;  // indices into vertex_m
  int ball_triangle = -1;                     // the triangle holding the ball, or -1
};
// The assistant's Delaunay triangulation: every edge (an entity "<team>/triangulation"), and the
// triangle holding the ball filled (an entity "<team>/ball_triangle", when it is inside).
std::string triangulation_scene(const std::vector<TriangulationMarker>& marks,
                                std::uint64_t time_ns);
// The ball's triangle entity alone; "" when the ball is in none.
std::string ball_triangle_entity(const TriangulationMarker& mark, std::uint64_t time_ns);
// A SceneUpdate's text with more entities (each an entity's JSON text; "" ones skipped) added at
// the end of its list.
std::string with_entities(std::string scene, const std::vector<std::string>& entities);

// A message that changes from one frame to the next only in its time stamps (the field; the
// triangulation's edges in one half): built once at a sentinel time and then re-timed by splicing
// each frame's time in. Building the JSON anew for each frame cost most of the export's time.
class TimedText {
 public:
  explicit TimedText(const std::function<std::string(std::uint64_t time_ns)>& build);
  std::string at(std::uint64_t time_ns) const;

 private:
  std::vector<std::string> pieces_;  // the text between the sentinel's occurrences
};

// foxglove.LogLevel
enum class LogLevel { Unknown = 0, Debug = 1, Info = 2, Warning = 3, Error = 4, Fatal = 5 };
// `name` is the Log panel's node column (who says it: "referee", "coach.yellow").
std::string log_message(LogLevel level, const std::string& name, const std::string& message,
                        std::uint64_t time_ns);

}  // namespace vsss::mcap

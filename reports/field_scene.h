// What one field frame shows, as plain data in field coordinates (metres, before any team's
// mirroring): the robots of both teams, the ball and its predicted course, each strategy robot's
// RRT trees, chosen path and target, and the assistant's Delaunay triangulation. The renderer
// draws a scene; field_scene_builder.h fills one from a match log.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"

namespace vsss::reports {

struct RobotMark {
  TeamColor team = TeamColor::None;
  int id = 0;
  Pose pose;
  char role = 0;  // 'G', 'M' or 'A' when the team's trace says, else 0
};

struct PlanMark {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  std::vector<Vec2> path_m;  // empty when the call found none
  bool chosen = false;       // the path the robot followed (its last call of the tick)
  std::vector<Vec2> tree_vertex_m;
  std::vector<RrtEdge> tree_edge;
  int call = 0;  // the RRT call's index among the robot's calls of the tick
};

struct TargetMark {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  Vec2 position_m;
};

// The triangulated ball positions of a team's positioning samples, in field coordinates.
struct TriangulationMark {
  TeamColor team = TeamColor::None;
  std::vector<Vec2> vertex_m;
  std::vector<std::array<int, 3>> triangles;
  int ball_triangle = -1;  // the triangle holding the ball, -1 when outside
};

// Where a robot (or the ball: team None) was over a window of frames, for trails.
struct TrailMark {
  TeamColor team = TeamColor::None;
  int id = 0;
  std::vector<double> time_s;  // match time of each position
  std::vector<Vec2> position_m;
};

struct FieldScene {
  FieldGeometry field;
  std::optional<Vec2> ball_m;              // nullopt when the camera did not see it
  std::vector<Vec2> ball_prediction_m;     // the predicted course, from the ball on
  double ball_prediction_horizon_s = 0.0;  // how far ahead it reaches, for the legend
  std::vector<RobotMark> robots;
  std::vector<PlanMark> plans;
  std::vector<TargetMark> targets;
  std::vector<TriangulationMark> triangulations;
  std::vector<TrailMark> trails;                // empty unless asked for
  double trail_from_s = 0.0, trail_to_s = 0.0;  // the window the trails cover
  std::string caption;                          // time, frame, referee state
};

}  // namespace vsss::reports

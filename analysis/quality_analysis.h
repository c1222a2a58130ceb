// Behaviour quality: how each robot moved during play, beyond the goals. Direction reversals a
// minute (the robot rocking between two behaviours), time still near the ball, time stuck (no
// progress while commanded to move), time against a wall, and jams of robots pushing each other.
// Definitions and thresholds are in docs/analysis.md ("Behaviour quality") and AnalysisOptions.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/table.h"
#include "core/geometry/vec2.h"
#include "core/trace/role.h"
#include "core/world/frame.h"

namespace vsss::analysis {

// One robot's figures. Times are seconds of GAME_ON frames; a share is a percentage of the
// match's GAME_ON time. The commanded figures and stuck need the wheel commands: nullopt for a
// team without traces.
struct RobotQuality {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  double seen_s = 0.0;  // GAME_ON time the robot was seen
  int reversals = 0;    // of the travel direction along the heading
  double reversals_per_min = 0.0;
  std::optional<int> commanded_reversals;
  std::optional<double> commanded_reversals_per_min;
  double stationary_near_ball_s = 0.0, stationary_near_ball_pct = 0.0;
  std::optional<double> stuck_s, stuck_pct;
  double wall_s = 0.0, wall_pct = 0.0;
  int jams = 0;  // jam episodes it was part of
  double jam_s = 0.0;
};

// Mean and max over a team's robots.
struct RobotSpread {
  double mean = 0.0, max = 0.0;
};

struct TeamQuality {
  TeamColor team = TeamColor::None;
  int robots = 0;  // robots seen during play
  bool traced = false;
  RobotSpread reversals_per_min;
  std::optional<RobotSpread> commanded_reversals_per_min;
  RobotSpread stationary_near_ball_pct;
  std::optional<RobotSpread> stuck_pct;
  RobotSpread wall_pct;
  // Totals over the team's robots.
  double stationary_near_ball_s = 0.0;
  std::optional<double> stuck_s;
  double wall_s = 0.0;
  int jams = 0;  // episodes with at least one of its robots
  double jam_s = 0.0;
};

struct JamRobot {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  bool operator==(const JamRobot&) const = default;
};

struct JamEpisode {
  std::int64_t first_frame = 0, last_frame = 0;
  double start_s = 0.0;
  double duration_s = 0.0;       // frames x frame period
  std::vector<JamRobot> robots;  // every robot that was part of it, yellow first, by id
  Vec2 place_m;                  // the mean of the jammed robots' centres over the episode
};

// A run of consecutive stuck frames of one robot (see RobotQuality::stuck_s): where and as what a
// robot was blocked, for finding the situations that block it.
struct StuckEpisode {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  std::int64_t first_frame = 0, last_frame = 0;
  double start_s = 0.0;
  double duration_s = 0.0;      // its stuck frames x frame period
  Vec2 place_m;                 // the robot's mean position over the episode
  Role role = Role::Assistant;  // its role at the episode's first frame
};

// One direction reversal of a robot's travel (see RobotQuality::reversals): the frame at which
// its velocity along the heading crossed to beyond the threshold the other way, for finding the
// behaviours that rock it.
struct Reversal {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  std::int64_t frame = 0;
  double time_s = 0.0;
  Vec2 place_m;              // the robot's centre at that frame
  double speed_mps = 0.0;    // along the heading: the sign is the new direction
  std::optional<Role> role;  // its role at that frame, for a team with traces
};

struct QualityAnalysis {
  std::int64_t game_on_frames = 0;
  double game_on_s = 0.0;
  std::vector<RobotQuality> robots;  // yellow first, by robot id
  std::vector<TeamQuality> teams;    // yellow first; teams with a robot seen during play
  std::vector<JamEpisode> jams;      // in frame order
  std::vector<StuckEpisode> stuck;   // yellow first, by robot id, then in frame order
  std::vector<Reversal> reversals;   // yellow first, by robot id, then in frame order
};

// quality_teams, quality_robots, quality_jams, quality_stuck, quality_reversals.
std::vector<Table> tables(const QualityAnalysis& quality);

}  // namespace vsss::analysis

// Play: what happened on the field, from the frames and the logged events: the score and the
// goals, the fouls, ball possession, where the ball was, shots on goal and how far each robot
// ran. Definitions (possession, shots, distance) are in docs/analysis.md and AnalysisOptions.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/table.h"
#include "core/geometry/vec2.h"
#include "core/world/frame.h"

namespace vsss::analysis {

struct Goal {
  std::int64_t frame = 0;
  double time_s = 0.0;
  TeamColor team = TeamColor::None;  // the team credited with the goal
  // The scorer: the event's robot when the log names one ("log"); else the robot of the
  // credited team that touched the ball last, at most scorer_window_s before the goal
  // ("last_touch"); else -1 ("unknown").
  int robot_id = -1;
  std::string robot_source;
  std::string score;  // as the referee wrote it: "yellow-blue" after the goal, "2-1"
};

struct Foul {
  std::int64_t frame = 0;
  double time_s = 0.0;
  std::string kind;  // "PENALTY_KICK", "FREE_BALL", ...: the event's detail
  // The team the restart was awarded to (VSSReferee's convention); None for a free ball.
  TeamColor team = TeamColor::None;
  std::string reason;  // the event detail after ": ", "" when absent
};

struct FoulCount {
  std::string kind;
  TeamColor team = TeamColor::None;
  int count = 0;
};

enum class Possession : std::uint8_t { Blue = 0, Yellow = 1, Contested = 2, Free = 3, Unseen = 4 };
constexpr int kPossessionStates = 5;
const char* to_string(Possession p);  // "blue", "yellow", "contested", "free", "unseen"

struct PossessionShare {
  Possession state = Possession::Free;
  std::int64_t frames = 0;
  double time_s = 0.0;    // frames x frame period
  double fraction = 0.0;  // of the frames read
};

// Consecutive frames with the same possession; end_s as RoleInterval's.
struct PossessionInterval {
  Possession state = Possession::Free;
  std::int64_t first_frame = 0, last_frame = 0;
  double start_s = 0.0, end_s = 0.0;
};

// The field cut in three along x at -L/6 and +L/6 (the goals belong to the end thirds).
struct ThirdShare {
  std::string third;                        // "x_negative", "middle", "x_positive"
  TeamColor defended_by = TeamColor::None;  // the team whose goal is in it; None for the middle
  double x_min_m = 0.0, x_max_m = 0.0;
  std::int64_t frames = 0;  // frames with the ball seen there
  double time_s = 0.0;
  double fraction = 0.0;  // of the frames with the ball seen
};

struct Shot {
  TeamColor team = TeamColor::None;      // the attacking team
  TeamColor defender = TeamColor::None;  // whose goal
  int robot_id = -1;  // the attacker that touched the ball last before it, -1 when none did
  std::int64_t first_frame = 0, last_frame = 0;
  double start_s = 0.0;
  double speed_mps = 0.0;     // at the first frame
  double crossing_y_m = 0.0;  // where the first frame predicted it to cross the goal line
  bool scored = false;        // a goal for `team` by shot_scored_window_s after last_frame
};

struct RobotDistance {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  double distance_m = 0.0;
  std::int64_t frames_seen = 0;
  std::int64_t steps = 0;          // consecutive seen frames whose step was added
  std::int64_t jumps_skipped = 0;  // steps faster than max_robot_speed_mps
};

struct TrajectoryPoint {
  std::int64_t frame = 0;
  double time_s = 0.0;
  Vec2 position_m;
};

// Where a robot was seen, in pieces: a new segment starts after a frame without it and after a
// skipped jump, so a figure never draws a line across a jump.
struct RobotTrajectory {
  TeamColor team = TeamColor::None;
  int robot_id = 0;
  std::vector<std::vector<TrajectoryPoint>> segments;
};

// Seconds the ball was seen in each cell of a grid of square cells covering the field and the
// goals: x from -(L/2 + goal depth), y from -W/2 (the last column and row may reach past the
// far edge), cell (col, row) at seconds[row * columns + col]; a ball outside the grid counts in
// the nearest cell.
struct BallHeatmap {
  double cell_m = 0.0;
  double x_min_m = 0.0, y_min_m = 0.0;
  int columns = 0, rows = 0;
  std::vector<double> seconds;
};

struct PlayAnalysis {
  int score_yellow = 0, score_blue = 0;
  bool score_from_log_end = false;          // from the log's final score; false: the goals counted
  std::vector<Goal> goals;                  // in time order
  std::vector<Foul> fouls;                  // in time order
  std::vector<FoulCount> foul_counts;       // by kind, then team
  std::vector<PossessionShare> possession;  // one per state, in enum order
  std::vector<PossessionInterval> possession_intervals;
  std::vector<ThirdShare> thirds;             // x_negative, middle, x_positive
  std::vector<Shot> shots;                    // in time order
  std::vector<RobotDistance> distances;       // yellow first, by robot id
  std::vector<RobotTrajectory> trajectories;  // same order
  BallHeatmap ball_heatmap;
};

// play_goals, play_fouls, play_foul_counts, play_possession, play_thirds, play_shots,
// play_distance.
std::vector<Table> tables(const PlayAnalysis& play);

}  // namespace vsss::analysis

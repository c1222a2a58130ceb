// The simulator's referee: what VSSReferee does for a FIRASim match (docs/protocols.md,
// docs/vsss-rules.md). Each frame it reads the physics world, detects goals and the
// fouls the league's referee calls (FREE_BALL, PENALTY_KICK, GOAL_KICK), keeps the score and the
// halves, and runs every restart as VSSReferee does: the set-piece command (teams placed at its
// start), STOP some time later, then GAME_ON. Field coordinates throughout (blue defends x < 0
// in the first half by default; the teams change ends at half time, core/referee/team_sides.h).
// Deterministic: match time comes in as an argument, nothing is random.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/referee/referee_command.h"
#include "core/referee/team_sides.h"
#include "core/world/frame.h"
#include "sim/physics_world.h"

namespace vsss::sim {

struct RefereeSettings {
  double half_duration_s = 300.0;  // rules: two halves of 300 s
  int halves = 2;                  // 3 and 4 are the overtime halves
  double stuck_speed_mps = 0.1;    // FREE_BALL: the ball slower than this ...
  double stuck_time_s = 5.0;       // ... for this long, during GAME_ON
  // PENALTY_KICK: the ball kept in a team's own goal area, with one of its robots in the area,
  // for more than this (the goalkeeper holding it).
  double goalkeeper_hold_s = 3.0;
  // The set-piece command stays in force this long (teams are placed at its start), then STOP.
  double placement_s = 1.0;
  double stop_s = 0.5;       // STOP lasts this long, then GAME_ON
  bool blue_on_left = true;  // blue defends the goal at x < 0 in the first half
  // The rules: the teams change ends at half time and between the overtime halves. Off: every
  // half on the first half's ends (how matches were simulated before, to reproduce them).
  bool swap_sides_at_half = true;

  // The sides `team` plays on over the match.
  TeamSides sides(TeamColor team) const {
    return {(team == TeamColor::Blue) != blue_on_left, swap_sides_at_half};
  }
};

struct RefereeEvent {
  std::int64_t frame = 0;
  double time_s = 0.0;
  std::string kind;  // "goal", "foul", "half", "end"
  // goal: the scorer; foul: the team the restart is for (None for FREE_BALL); half/end: None.
  TeamColor team = TeamColor::None;
  // goal: "1-0" (yellow-blue after the goal); foul: the foul's wire name ("PENALTY_KICK");
  // half: the half that ended ("FIRST_HALF"); end: the final score.
  std::string detail;
  std::string reason;  // foul only: why it was called, for logs ("2 defenders in own goal area")
};

struct Score {
  int yellow = 0, blue = 0;
  bool operator==(const Score&) const = default;
};

class Referee {
 public:
  // Starts in the first half's KICKOFF for blue at time 0, placement due: a runner that puts the
  // robots on their kick-off poses itself may ignore that first placement.
  Referee(const FieldGeometry& field, RefereeSettings settings);

  // Called once per frame AFTER physics stepped: detects goals and fouls from the world and
  // advances the command sequence. Returns the command in force for this frame (what both
  // teams receive, as VSSReferee sends it; timestamp = the match time it was issued).
  const RefereeCommand& update(const PhysicsWorld& world, std::int64_t frame, double time_s);
  const RefereeCommand& command() const { return command_; }

  // True on the frame a set piece begins (kick-off at each half and after a goal, FREE_BALL,
  // PENALTY_KICK, GOAL_KICK): the runner then gets each team's placement and calls place().
  bool placement_due() const { return placement_due_; }

  // The rules' placement of `team` for the current set piece (field coordinates), for a team
  // that sends none or an invalid one. Robot 0 takes the ball (kicker, free-ball robot), robot
  // min(2, n - 1) is the goalkeeper (FIRASim's kick-off slots put it nearest its goal).
  std::vector<std::pair<int, Pose>> default_placement(TeamColor team, int robots_per_team) const;
  // Where the current set piece puts the ball.
  Vec2 ball_placement() const;

  // Teleports the ball to ball_placement() and the listed robots (unlisted ones stay where they
  // are; non-finite poses and unknown ids are ignored). Every robot ends inside the walls, not
  // overlapping another robot or the ball: clamped, then nudged to the nearest free spot.
  void place(PhysicsWorld& world, const std::vector<std::pair<int, Pose>>& yellow,
             const std::vector<std::pair<int, Pose>>& blue) const;

  const Score& score() const { return score_; }
  std::vector<RefereeEvent> take_events();     // events since the last call
  bool finished() const { return finished_; }  // after the last half; the command is then HALT
  Half half() const { return command_.half; }

  // The side of the goal `team` defends in the current half: -1 (x < 0) or +1. Goals, goal
  // areas, set-piece marks and default placements all follow it.
  double defended_side(TeamColor team) const;
  // Centre of `p` inside the goal-area rectangle in front of the goal `team` defends.
  bool in_goal_area_of(TeamColor team, Vec2 p) const;

 private:
  enum class Phase { SetPiece, Stop, GameOn, Finished };

  void begin_set_piece(Foul foul, TeamColor team, Quadrant quadrant, double time_s);
  void call_foul(Foul foul, TeamColor team, Quadrant quadrant, std::string reason,
                 std::int64_t frame, double time_s);
  bool check_fouls(const PhysicsWorld& world, std::int64_t frame, double time_s);
  void push_event(std::int64_t frame, double time_s, std::string kind, TeamColor team,
                  std::string detail, std::string reason = {});

  FieldGeometry field_;
  RefereeSettings settings_;
  RefereeCommand command_;
  RefereeCommand set_piece_;  // the last set piece called: what placements are for
  Phase phase_ = Phase::SetPiece;
  double phase_start_s_ = 0.0;
  double half_start_s_ = 0.0;
  int half_index_ = 1;  // 1-based
  bool placement_due_ = true;
  bool finished_ = false;
  Score score_;
  std::vector<RefereeEvent> events_;
  // Start of the current stretch of a slow ball, and of each team's goalkeeper holding the ball
  // in its area (index: TeamColor); negative = not running.
  double stuck_since_s_ = -1.0;
  double hold_since_s_[2] = {-1.0, -1.0};
};

}  // namespace vsss::sim

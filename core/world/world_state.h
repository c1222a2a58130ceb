// The world as the strategy thinks of it: in the team's own frame (it always attacks +x, its goal
// is at x = -L/2), with velocities estimated and lost objects predicted or marked absent.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/referee/referee_command.h"

namespace vsss {

struct BallState {
  bool present = false;
  Vec2 position_m;
  Vec2 velocity_mps;
  int frames_unseen = 0;  // 0 when seen in this frame
};

struct RobotState {
  int id = 0;
  bool present = false;
  Pose pose;
  Vec2 velocity_mps;
  double angular_velocity_radps = 0.0;
  int frames_unseen = 0;
};

// The referee's state as the team's strategy needs it, in its own frame.
struct GameState {
  Foul foul = Foul::Halt;              // the command in force
  bool ours = false;                   // the command is for this team (we kick)
  Quadrant quadrant = Quadrant::None;  // in the team's frame
  // The set piece the current GAME_ON restarts; nullopt when play resumed after a STOP or HALT
  // that followed no set piece (or before the first GAME_ON).
  std::optional<Foul> last_set_piece;
  bool last_set_piece_ours = false;
  double since_command_s = 0.0;  // time since the command in force was given
  Half half = Half::None;
};

struct WorldState {
  std::int64_t frame = 0;
  double time_s = 0.0;
  FieldGeometry field;
  BallState ball;
  std::vector<RobotState> allies;     // in id order
  std::vector<RobotState> opponents;  // in id order
  GameState game;
};

}  // namespace vsss

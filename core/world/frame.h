// One vision frame as the core receives it, in field coordinates (metres, radians), before any
// mirroring: the ball and every robot of both teams.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry/pose.h"
#include "core/referee/team_color.h"

namespace vsss {

// The most robots of one team a frame may hold: a team fields 3 (5 in the 5-a-side league); more
// than this is damage in a log and garbage in a packet, never a team to plan around (a frame of
// 200 robots would make every drawing and re-execution crawl).
inline constexpr std::size_t kMaxRobotsPerTeam = 16;

struct BallObservation {
  bool seen = false;
  Vec2 position_m;
  bool has_velocity = false;  // false when the source gives none (the world model estimates it)
  Vec2 velocity_mps;

  bool operator==(const BallObservation&) const = default;
};

struct RobotObservation {
  int id = 0;
  bool seen = false;
  Pose pose;
  bool has_velocity = false;
  Vec2 velocity_mps;
  double angular_velocity_radps = 0.0;

  bool operator==(const RobotObservation&) const = default;
};

struct Frame {
  std::int64_t number = 0;  // 0-based, one per camera frame
  double time_s = 0.0;      // since the start of the match
  BallObservation ball;
  std::vector<RobotObservation> yellow;
  std::vector<RobotObservation> blue;

  bool operator==(const Frame&) const = default;
  std::vector<RobotObservation>& team(TeamColor c) {
    return c == TeamColor::Yellow ? yellow : blue;
  }
  const std::vector<RobotObservation>& team(TeamColor c) const {
    return c == TeamColor::Yellow ? yellow : blue;
  }
};

}  // namespace vsss

// Where the team puts its robots for a set piece (the placement a team sends to the referee,
// docs/vsss-rules.md): one list of spots per restart and side, in the team's own frame (it
// attacks +x), in priority order: goalkeeper, main, assistant, then any further robots. The
// numbers live in strategy.json, section "placement" (docs/strategy-config.md); the defaults
// below are the shipped ones.
#pragma once
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/referee/referee_command.h"

namespace vsss {

// What a spot's coordinates are measured from, so that one configuration fits any field size.
enum class PlacementAnchor {
  Field,             // the field centre (plain team-frame coordinates)
  OwnGoalLine,       // x from the own goal line (x = -L/2), y from the centre line
  EnemyPenaltyMark,  // from the penalty mark in front of the enemy goal
  FreeBallKicker,    // from the rules' spot of our free-ball robot: the mark, less the distance
};
std::optional<PlacementAnchor> placement_anchor_from_string(std::string_view s);
const char* to_string(PlacementAnchor a);

struct PlacementSpot {
  PlacementAnchor anchor = PlacementAnchor::Field;
  Vec2 offset_m;  // from the anchor, team frame
  double heading_rad = 0.0;

  bool operator==(const PlacementSpot&) const = default;
};

struct SetPiecePlacement {
  using Spots = std::vector<PlacementSpot>;
  Spots kickoff_ours, kickoff_theirs;
  Spots penalty_kick_ours, penalty_kick_theirs;
  Spots goal_kick_ours, goal_kick_theirs;
  // A free ball's spots are given for a mark in the upper half (y > 0) and mirrored in y for one
  // in the lower half; "attacking" when the mark is in the enemy half.
  Spots free_ball_attacking, free_ball_defending;

  // The shipped placement (config/strategy.json holds the same numbers).
  static SetPiecePlacement defaults();
};

// The spots for `foul` (anything but a penalty, goal kick or free ball places as a kick-off),
// `ours` when the restart is for this team, `quadrant` (team frame) for a free ball.
std::vector<Pose> placement_spots(const SetPiecePlacement& placement, const FieldGeometry& field,
                                  Foul foul, bool ours, Quadrant quadrant);

}  // namespace vsss

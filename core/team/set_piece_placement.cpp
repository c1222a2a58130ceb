#include "core/team/set_piece_placement.h"

#include <numbers>

namespace vsss {

namespace {

constexpr std::pair<PlacementAnchor, const char*> kAnchorNames[] = {
    {PlacementAnchor::Field, "field"},
    {PlacementAnchor::OwnGoalLine, "own_goal_line"},
    {PlacementAnchor::EnemyPenaltyMark, "enemy_penalty_mark"},
    {PlacementAnchor::FreeBallKicker, "free_ball_kicker"},
};

PlacementSpot at(PlacementAnchor anchor, double x, double y, double heading = 0.0) {
  return {anchor, {x, y}, heading};
}
PlacementSpot at(double x, double y, double heading = 0.0) {
  return at(PlacementAnchor::Field, x, y, heading);
}

}  // namespace

std::optional<PlacementAnchor> placement_anchor_from_string(std::string_view s) {
  for (const auto& [a, name] : kAnchorNames)
    if (s == name) return a;
  return std::nullopt;
}

const char* to_string(PlacementAnchor a) {
  for (const auto& [anchor, name] : kAnchorNames)
    if (anchor == a) return name;
  return "?";
}

SetPiecePlacement SetPiecePlacement::defaults() {
  constexpr double kFacingAlongLine = std::numbers::pi / 2;  // the goalkeeper guards its line
  const PlacementSpot keeper = at(PlacementAnchor::OwnGoalLine, 0.05, 0, kFacingAlongLine);
  SetPiecePlacement p;
  p.kickoff_ours = {keeper, at(-0.10, 0), at(-0.40, 0.25), at(-0.40, -0.25), at(-0.55, 0.10)};
  p.kickoff_theirs = {keeper, at(-0.25, 0), at(-0.40, 0.25), at(-0.40, -0.25), at(-0.55, 0.10)};
  p.penalty_kick_ours = {keeper, at(PlacementAnchor::EnemyPenaltyMark, -0.08, 0), at(-0.15, 0.35),
                         at(-0.15, -0.35), at(-0.30, 0)};
  p.penalty_kick_theirs = {at(PlacementAnchor::OwnGoalLine, 0.04, 0, kFacingAlongLine),
                           at(0.15, 0.30), at(0.15, -0.30), at(0.30, 0.45), at(0.30, -0.45)};
  p.goal_kick_ours = {at(PlacementAnchor::OwnGoalLine, 0.045, 0), at(-0.20, 0.25), at(-0.20, -0.25),
                      at(-0.35, 0.45), at(-0.35, -0.45)};
  p.goal_kick_theirs = {keeper, at(0.20, 0.30), at(0.20, -0.30), at(0.0, 0.45), at(0.0, -0.45)};
  const PlacementSpot kicker = at(PlacementAnchor::FreeBallKicker, 0, 0);
  p.free_ball_attacking = {keeper, kicker, at(-0.20, -0.35), at(0.0, -0.35), at(-0.55, -0.35)};
  p.free_ball_defending = {keeper, kicker, at(-0.45, -0.35), at(0.0, -0.35), at(-0.55, -0.35)};
  return p;
}

std::vector<Pose> placement_spots(const SetPiecePlacement& placement, const FieldGeometry& f,
                                  Foul foul, bool ours, Quadrant quadrant) {
  const SetPiecePlacement::Spots* spots = nullptr;
  Vec2 free_ball_mark;
  bool mirror_y = false;
  switch (foul) {
    case Foul::PenaltyKick:
      spots = ours ? &placement.penalty_kick_ours : &placement.penalty_kick_theirs;
      break;
    case Foul::GoalKick:
      spots = ours ? &placement.goal_kick_ours : &placement.goal_kick_theirs;
      break;
    case Foul::FreeBall:
      free_ball_mark = f.free_ball_mark(quadrant == Quadrant::None ? Quadrant::Q1 : quadrant);
      spots =
          free_ball_mark.x > 0 ? &placement.free_ball_attacking : &placement.free_ball_defending;
      mirror_y = free_ball_mark.y < 0;
      break;
    default: spots = ours ? &placement.kickoff_ours : &placement.kickoff_theirs; break;
  }
  std::vector<Pose> out;
  for (const PlacementSpot& s : *spots) {
    // The free-ball robot's own spot follows its mark; the others mirror with the mark's half
    // (0.0 - y, not -y: a spot on the centre line stays at +0.0).
    const double dy =
        mirror_y && s.anchor != PlacementAnchor::FreeBallKicker ? 0.0 - s.offset_m.y : s.offset_m.y;
    Vec2 p;
    switch (s.anchor) {
      case PlacementAnchor::Field: p = {s.offset_m.x, dy}; break;
      case PlacementAnchor::OwnGoalLine: p = {-f.half_length_m() + s.offset_m.x, dy}; break;
      case PlacementAnchor::EnemyPenaltyMark: p = {f.penalty_mark_x_m + s.offset_m.x, dy}; break;
      case PlacementAnchor::FreeBallKicker:
        p = {free_ball_mark.x - f.free_ball_robot_distance_m + s.offset_m.x, free_ball_mark.y + dy};
        break;
    }
    out.push_back({p, s.heading_rad});
  }
  return out;
}

}  // namespace vsss

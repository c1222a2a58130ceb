#include "sim/univector_team.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/control/differential_drive.h"
#include "core/geometry/angle.h"

namespace vsss::sim {

namespace {

// The ball's rolling deceleration (docs/physics.md), for where a rolling ball will be.
constexpr double kBallDecelMps2 = 0.0756;
// Below this a tracked velocity counts as none: camera noise differentiated over a few frames.
constexpr double kStillMps = 0.05;
// A robot whose faster wheel is commanded slower than this is not driving, for the progress check.
constexpr double kDrivingMps = 0.15;
// Switch to driving the other way only when that is nearer the wanted direction by this much:
// a heading near 90 degrees off would otherwise flip the robot's direction every frame.
constexpr double kReverseHysteresisRad = 0.3;
// A robot backing off turns this fast too (one way for even ids, the other for odd), so that the
// next try comes at the obstacle from elsewhere.
constexpr double kBackOffTurnRadps = 3.0;
// Places are kept this far from the side walls: a robot's half diagonal and a little.
constexpr double kPlaceWallMarginM = 0.06;
// A robot going to its place slows down near it, but to no less than this share of its speed.
constexpr double kArriveMinShare = 0.3;
// The keeper leans back onto its line by at most this.
constexpr double kMaxLeanRad = std::numbers::pi / 4;

double sign_of(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

// The robot's heading error to `direction` and the way to drive (+1, -1) that makes it smaller,
// keeping `current` unless the other way is better by the hysteresis.
std::pair<double, double> heading_error(double heading_rad, double direction_rad, double current) {
  const double forward = angle_difference_rad(direction_rad, heading_rad);
  const double backward = wrap_angle_rad(forward + std::numbers::pi);
  const double kept = current > 0 ? forward : backward;
  const double other = current > 0 ? backward : forward;
  if (std::abs(other) + kReverseHysteresisRad < std::abs(kept)) return {other, -current};
  return {kept, current};
}

}  // namespace

UnivectorTeam::UnivectorTeam(TeamColor color, TeamSides sides, UnivectorTeamSettings settings)
    : color_(color), sides_(sides), s_(settings) {}

std::vector<std::pair<int, WheelCommand>> UnivectorTeam::tick(const Frame& f,
                                                              const RefereeCommand& r) {
  sign_ = sides_.defends_positive_x(r.half) ? -1.0 : 1.0;  // the ends change at half time
  observe(f);

  std::vector<int> ids;
  for (const RobotObservation& robot : f.team(color_)) ids.push_back(robot.id);
  std::vector<std::pair<int, WheelCommand>> out;
  const bool play = r.foul == Foul::GameOn && ball_.known;
  if (!play) {
    // Rules: nothing moves but on GAME_ON. The progress windows start again with play.
    for (const int id : ids) out.emplace_back(id, WheelCommand{});
    progress_.clear();
    return out;
  }
  choose_roles(ids);
  for (const int id : ids) {
    WheelCommand cmd;
    if (ours_[id].known) {
      switch (roles_.at(id)) {
        case UnivectorRole::Goalkeeper: cmd = goalkeeper(id); break;
        case UnivectorRole::Defender: cmd = defender(id); break;
        case UnivectorRole::Attacker: cmd = attacker(id); break;
      }
      cmd = unstuck(id, cmd, f.time_s);
    }
    out.emplace_back(id, cmd);
  }
  return out;
}

void UnivectorTeam::update_track(Track& t, bool seen, Vec2 position_m, double heading_rad,
                                 bool has_velocity, Vec2 velocity_mps, double time_s) const {
  if (!seen) return;  // a missed detection: keep what was known
  t.known = true;
  t.position_m = position_m;
  t.heading_rad = heading_rad;
  t.history.emplace_back(time_s, position_m);
  if (t.history.size() > static_cast<std::size_t>(s_.velocity_frames))
    t.history.erase(t.history.begin());
  if (has_velocity) {
    t.velocity_mps = velocity_mps;
  } else if (t.history.size() >= 2) {
    const auto& [t0, p0] = t.history.front();
    const double dt = time_s - t0;
    t.velocity_mps = dt > 0 ? (position_m - p0) / dt : Vec2{};
  }
}

void UnivectorTeam::observe(const Frame& f) {
  update_track(ball_, f.ball.seen, f.ball.position_m, 0.0, f.ball.has_velocity, f.ball.velocity_mps,
               f.time_s);
  for (const RobotObservation& r : f.team(color_))
    update_track(ours_[r.id], r.seen, r.pose.position_m, r.pose.heading_rad, r.has_velocity,
                 r.velocity_mps, f.time_s);
  for (const RobotObservation& r : f.team(opponent_of(color_)))
    update_track(theirs_[r.id], r.seen, r.pose.position_m, r.pose.heading_rad, r.has_velocity,
                 r.velocity_mps, f.time_s);
}

Pose UnivectorTeam::own_pose(int id) const {
  const Track& t = ours_.at(id);
  return {own(t.position_m), wrap_angle_rad(t.heading_rad + (sign_ < 0 ? std::numbers::pi : 0.0))};
}

Vec2 UnivectorTeam::ball_ahead_m(double t_s) const {
  const Vec2 p = own(ball_.position_m), v = own(ball_.velocity_mps);
  const double speed = v.norm();
  Vec2 ahead = p;
  if (speed > kStillMps) {
    const double t = std::min(t_s, speed / kBallDecelMps2);  // it stops rolling
    ahead = p + v.normalized() * (speed * t - 0.5 * kBallDecelMps2 * t * t);
  }
  const double margin = field_.ball_radius_m;
  return {std::clamp(ahead.x, -field_.half_length_m() + margin, field_.half_length_m() - margin),
          std::clamp(ahead.y, -field_.half_width_m() + margin, field_.half_width_m() - margin)};
}

void UnivectorTeam::choose_roles(const std::vector<int>& ids) {
  std::vector<int> known;
  for (const int id : ids)
    if (ours_[id].known) known.push_back(id);
  roles_.clear();
  for (const int id : ids) roles_[id] = UnivectorRole::Defender;
  if (known.empty()) return;

  // The goalkeeper: the robot nearest its own goal, the current one unless another is nearer by
  // the margin.
  const Vec2 goal = field_.own_goal_centre();
  auto to_goal = [&](int id) { return distance(own_pose(id).position_m, goal); };
  int keeper = *std::min_element(known.begin(), known.end(),
                                 [&](int a, int b) { return to_goal(a) < to_goal(b); });
  if (std::find(known.begin(), known.end(), keeper_) != known.end() &&
      to_goal(keeper_) < to_goal(keeper) + s_.keeper_switch_margin_m)
    keeper = keeper_;
  keeper_ = keeper;
  roles_[keeper] = UnivectorRole::Goalkeeper;

  // The attacker: of the others, the nearest the ball, counting a detour for a robot ahead of it.
  const Vec2 ball = own(ball_.position_m);
  auto cost = [&](int id) {
    const Vec2 p = own_pose(id).position_m;
    return distance(p, ball) + (p.x > ball.x ? s_.behind_ball_penalty_m : 0.0);
  };
  std::vector<int> field_players;
  for (const int id : known)
    if (id != keeper) field_players.push_back(id);
  if (field_players.empty()) return;
  int attacker = *std::min_element(field_players.begin(), field_players.end(),
                                   [&](int a, int b) { return cost(a) < cost(b); });
  if (std::find(field_players.begin(), field_players.end(), attacker_) != field_players.end() &&
      cost(attacker_) < cost(attacker) + s_.attacker_switch_margin_m)
    attacker = attacker_;
  attacker_ = attacker;
  roles_[attacker] = UnivectorRole::Attacker;
}

WheelCommand UnivectorTeam::steer(int id, double direction_rad, double speed_mps,
                                  double curvature_radpm) {
  Progress& p = progress_[id];
  const auto [error, sign] = heading_error(own_pose(id).heading_rad, direction_rad, p.drive_sign);
  p.drive_sign = sign;
  const DriveSettings& d = s_.drive;
  // Turn first when far off; full speed when aligned.
  const double v = sign * speed_mps * std::max(0.0, std::cos(error));
  // The turn the field itself makes at this speed, and the heading error's correction.
  const double w = std::clamp(curvature_radpm * std::abs(v) + d.heading_gain * error,
                              -d.max_turn_radps, d.max_turn_radps);
  return wheels_from_twist(v, w, d);
}

WheelCommand UnivectorTeam::follow_field(int id, Vec2 target_m, double approach_rad,
                                         double speed_mps, Avoid avoid) {
  const Pose pose = own_pose(id);
  std::vector<UnivectorObstacle> obstacles;
  if (avoid != Avoid::Nothing) {
    const Vec2 ball = own(ball_.position_m);
    const bool to_ball = avoid == Avoid::Robots;
    auto add = [&](const Track& t) {
      if (!t.known) return;
      const Vec2 p = own(t.position_m);
      if (to_ball && distance(p, ball) < s_.contest_radius_m) return;  // contest the ball
      obstacles.push_back({p, own(t.velocity_mps)});
    };
    for (const auto& [other, t] : ours_)
      if (other != id) add(t);
    for (const auto& [other, t] : theirs_) add(t);
    if (!to_ball) obstacles.push_back({ball, own(ball_.velocity_mps)});
    append_wall_obstacles(pose.position_m, target_m, field_, s_.wall_obstacle_m, obstacles);
  }
  // The field where the robot will be when the command takes effect (the camera's and the
  // radio's delays), so that it turns into a curve in time.
  const Vec2 velocity = own(ours_.at(id).velocity_mps);
  const Vec2 at = pose.position_m + velocity * s_.lookahead_s;
  const double direction = along_walls(
      pose.position_m, univector_rad(at, velocity, target_m, approach_rad, obstacles, s_.field));
  // How fast the field turns along itself, fed forward into the turn rate so that a low heading
  // gain still follows its curves: from the field a step further along it.
  const Vec2 further = at + Vec2::from_polar(s_.curvature_step_m, direction);
  const double turn = angle_difference_rad(
      univector_rad(further, velocity, target_m, approach_rad, obstacles, s_.field), direction);
  const double curvature =
      std::clamp(turn / s_.curvature_step_m, -s_.max_curvature_radpm, s_.max_curvature_radpm);
  return steer(id, direction, speed_mps, curvature);
}

double UnivectorTeam::along_walls(Vec2 position_m, double direction_rad) const {
  // The field knows no walls: near one, a direction into it becomes one along it (a robot
  // driven into a wall at an angle jams there, its corner against it).
  Vec2 d = Vec2::from_polar(1.0, direction_rad);
  const double near_m = field_.robot_size_m / 2.0 + s_.wall_guard_m;
  if (position_m.y > field_.half_width_m() - near_m && d.y > 0) d.y = 0;
  if (position_m.y < -field_.half_width_m() + near_m && d.y < 0) d.y = 0;
  const bool mouth = std::abs(position_m.y) < field_.goal_width_m / 2.0;
  if (!mouth && position_m.x > field_.half_length_m() - near_m && d.x > 0) d.x = 0;
  if (!mouth && position_m.x < -field_.half_length_m() + near_m && d.x < 0) d.x = 0;
  return d.squared_norm() > 1e-9 ? d.angle_rad() : direction_rad;
}

WheelCommand UnivectorTeam::goalkeeper(int id) {
  const Pose pose = own_pose(id);
  const Vec2 ball = own(ball_.position_m), v = own(ball_.velocity_mps);
  const Vec2 goal = field_.own_goal_centre();
  const double line_x = -field_.half_length_m() + s_.keeper_line_m;

  // A slow ball in the goal area (a goal kick, a ball that died there) is cleared before the hold
  // rule gives a penalty; but not one beyond the post at the end wall while an opponent is at
  // it: leaving the post would let it be pushed along the wall into the goal, and a penalty is
  // the smaller risk.
  bool contested = false;
  for (const auto& [other, t] : theirs_)
    contested = contested || (t.known && distance(own(t.position_m), ball) < s_.keeper_contest_m);
  const bool beyond_post =
      std::abs(ball.y) > s_.keeper_reach_m && ball.x < line_x + field_.robot_size_m / 2.0;
  const bool clearing = !(contested && beyond_post) &&
                        field_.in_own_goal_area(ball, s_.keeper_clear_margin_m) &&
                        v.norm() < s_.keeper_clear_speed_mps;

  // At the ball beside it (or anywhere, clearing): spin so that the side touching it moves away
  // from the goal (a robot turning counter-clockwise moves its +y side toward -x).
  const Vec2 rel = ball - pose.position_m;
  if (rel.norm() < s_.spin_radius_m && (clearing || std::abs(rel.y) > std::abs(rel.x)))
    return wheels_from_twist(0.0, -sign_of(rel.y) * s_.spin_radps, s_.drive);

  // Push it out, coming from the goal's side; from further out than the ball it would have to
  // go round it, leaving the goal open: it keeps its line instead.
  if (clearing && distance(pose.position_m, goal) < distance(ball, goal)) {
    double out = std::clamp((ball - goal).angle_rad(), -s_.keeper_clear_angle_rad,
                            s_.keeper_clear_angle_rad);
    // Coming from the goal's side needs room between the ball and the end wall for the robot;
    // with less, it comes more from beside the ball, and along the wall (pushing the ball away
    // from the goal's centre) when the ball is at the wall.
    const double contact_m = field_.robot_size_m / 2.0 + field_.ball_radius_m;
    const double room_m =
        ball.x - (-field_.half_length_m() + field_.robot_size_m / 2.0 + s_.wall_clearance_m);
    const double most_cos = std::clamp(room_m / contact_m, 0.0, 1.0);
    if (std::cos(out) > most_cos) out = sign_of(ball.y) * std::acos(most_cos);
    return follow_field(id, ball, out, s_.keeper_speed_mps, Avoid::Nothing);
  }

  // On the line, where the ball will cross it (off the side walls), within the goal mouth.
  double y = ball.y;
  if (v.x < -kStillMps && ball.x > line_x) {
    const double t = (line_x - ball.x) / v.x;
    y = ball.y + v.y * t;
    const double w = field_.half_width_m() - field_.ball_radius_m;
    // Fold the path at the side walls.
    const double period = 4.0 * w;
    double folded = std::fmod(y + w, period);
    if (folded < 0) folded += period;
    y = folded <= 2.0 * w ? folded - w : 3.0 * w - folded;
  }
  y = std::clamp(y, -s_.keeper_reach_m, s_.keeper_reach_m);
  // Far off the line (after clearing): back round the ball and the robots, since straight back
  // could push the ball into the goal.
  const double dx = line_x - pose.position_m.x, dy = y - pose.position_m.y;
  if (std::abs(dx) > s_.keeper_return_m) return go_to(id, {line_x, y}, s_.keeper_speed_mps);
  // Near its place and off the line: turn and step onto it (a ball passes between a keeper a
  // few centimetres out and the end wall).
  if (std::abs(dy) < s_.keeper_step_m && std::abs(dx) > s_.keeper_off_line_m) {
    MotionRequest m = MotionRequest::go_to({line_x, y}, s_.keeper_speed_mps);
    m.final_heading_rad = std::numbers::pi / 2;
    return follow(pose, m, s_.drive);
  }
  // Moving along it: across the field, driving forwards or backwards, leaning back onto it
  // rather than turning toward the place, which would take it off the goal.
  if (std::abs(dy) < s_.drive.arrive_radius_m) return steer(id, std::numbers::pi / 2, 0.0);
  const double lean = std::clamp(s_.keeper_lean_radpm * dx, -kMaxLeanRad, kMaxLeanRad);
  const double speed = std::min(s_.keeper_speed_mps, s_.keeper_gain_1ps * std::abs(dy));
  return steer(id, sign_of(dy) * (std::numbers::pi / 2 - lean), speed);
}

WheelCommand UnivectorTeam::defender(int id) {
  const Pose pose = own_pose(id);
  const Vec2 ball = own(ball_.position_m);
  const Vec2 goal = field_.own_goal_centre();

  if (auto out = keep_out_of_own_goal_area(id)) return *out;
  // The ball near and ahead of it (toward the enemy goal), in its own half: push it away.
  const Vec2 rel = ball - pose.position_m;
  if (ball.x < 0.0 && rel.norm() < s_.defender_clear_radius_m && rel.x > 0.0 &&
      !field_.in_own_goal_area(ball, s_.area_ball_margin_m))
    return follow_field(id, ball, (ball - goal).angle_rad(), s_.attack_speed_mps, Avoid::Nothing);

  const Vec2 to_ball = ball - goal;
  const double d =
      std::clamp(to_ball.norm() * s_.defender_share, s_.defender_min_m, s_.defender_max_m);
  Vec2 place = goal + to_ball.normalized() * d;
  // Outside the goal area (a second robot there with the ball is a penalty), in our half.
  if (std::abs(place.y) < field_.goal_area_width_m / 2.0 + s_.area_wait_m)
    place.x = std::max(place.x, area_front_x() + s_.area_wait_m);
  place.x = std::min(place.x, -field_.robot_size_m);
  place.y = std::clamp(place.y, -field_.half_width_m() + kPlaceWallMarginM,
                       field_.half_width_m() - kPlaceWallMarginM);
  return go_to(id, place, s_.defend_speed_mps);
}

WheelCommand UnivectorTeam::go_to(int id, Vec2 place_m, double speed_mps) {
  const Pose pose = own_pose(id);
  const double d = distance(pose.position_m, place_m);
  if (d > s_.place_radius_m) {
    // Straight there (the approach is the way to it), round the robots and the ball on the way,
    // slowing down to arrive.
    const double speed = speed_mps * std::clamp(d / s_.drive.slow_radius_m, kArriveMinShare, 1.0);
    return follow_field(id, place_m, (place_m - pose.position_m).angle_rad(), speed,
                        Avoid::RobotsAndBall);
  }
  MotionRequest m = MotionRequest::go_to(place_m, speed_mps);
  m.final_heading_rad =
      std::numbers::pi / 2;  // across the field, ready to drive either way along y
  return follow(pose, m, s_.drive);
}

double UnivectorTeam::area_front_x() const {
  return -field_.half_length_m() + field_.goal_area_depth_m;
}

std::optional<WheelCommand> UnivectorTeam::keep_out_of_own_goal_area(int id) const {
  const Pose pose = own_pose(id);
  const Vec2 ball = own(ball_.position_m);
  // Only where it matters: the robot at the area and the ball near it.
  if (!field_.in_own_goal_area(pose.position_m, s_.area_keep_out_m) ||
      !field_.in_own_goal_area(ball, s_.area_ball_near_m))
    return std::nullopt;
  const double y = std::clamp(pose.position_m.y, -field_.half_width_m() + kPlaceWallMarginM,
                              field_.half_width_m() - kPlaceWallMarginM);
  MotionRequest m = MotionRequest::go_to({area_front_x() + s_.area_wait_m, y}, s_.defend_speed_mps);
  return follow(pose, m, s_.drive);
}

WheelCommand UnivectorTeam::attacker(int id) {
  const Pose pose = own_pose(id);
  const Vec2 ball = own(ball_.position_m);

  if (auto out = keep_out_of_own_goal_area(id)) return *out;
  // Rules: a second robot in the own goal area with the ball in it is a penalty. Wait outside.
  if (field_.in_own_goal_area(ball, s_.area_ball_margin_m)) {
    const double x = area_front_x() + s_.attacker_wait_m;
    const double y = std::clamp(ball.y, -s_.attacker_wait_y_m, s_.attacker_wait_y_m);
    return go_to(id, {x, y}, s_.defend_speed_mps);
  }

  // Where the ball will be when the robot gets there, roughly.
  const double lead =
      std::min(s_.max_lead_s, distance(pose.position_m, ball) / s_.attack_speed_mps);
  Vec2 target = ball_ahead_m(lead);
  // Where the robot's centre can be: a ball against a wall is pushed along it from beside it.
  const double reach_y = field_.half_width_m() - field_.robot_size_m / 2.0 - s_.wall_clearance_m;
  const double reach_x = field_.half_length_m() - field_.robot_size_m / 2.0 - s_.wall_clearance_m;
  target.y = std::clamp(target.y, -reach_y, reach_y);
  if (std::abs(target.y) > field_.goal_width_m / 2.0)
    target.x = std::clamp(target.x, -reach_x, reach_x);
  // Arrive along the line to the enemy goal; along the wall when the ball is at a side wall
  // (short of the enemy end), where there is no room to come from the field side of it.
  double approach = (field_.enemy_goal_centre() - target).angle_rad();
  const double wall_band = field_.half_width_m() - target.y * sign_of(target.y);
  if (wall_band < field_.robot_size_m &&
      target.x < field_.half_length_m() - field_.goal_area_depth_m)
    approach = 0.0;
  // Where the robot would touch the ball from that side; in a corner there is no room there, and
  // it drives straight at the ball instead (to spin it out, below).
  const Vec2 contact =
      target - Vec2::from_polar(field_.robot_size_m / 2.0 + field_.ball_radius_m, approach);
  if (std::abs(contact.y) > reach_y ||
      (std::abs(contact.x) > reach_x && std::abs(contact.y) > field_.goal_width_m / 2.0))
    approach = (target - pose.position_m).angle_rad();
  // The ball at a wall or in a corner, touching the robot but not squarely in front of it (within
  // a quarter of its width) toward the goal: pushing only jams it there; a spin flicks it out,
  // the touching side moving toward the enemy goal (or, when the ball is ahead, toward the middle
  // of the field).
  const Vec2 rel = ball - pose.position_m;
  const double wall_gap_m =
      std::min(field_.half_width_m() - std::abs(ball.y), field_.half_length_m() - std::abs(ball.x));
  if (rel.norm() < s_.spin_radius_m && wall_gap_m < field_.ball_radius_m + s_.wall_spin_m &&
      !(rel.x > 0 && std::abs(rel.y) < field_.robot_size_m / 4)) {
    const double w =
        std::abs(rel.y) > std::abs(rel.x) ? -sign_of(rel.y) : -sign_of(ball.y) * sign_of(rel.x);
    return wheels_from_twist(0.0, w * s_.spin_radps, s_.drive);
  }

  // How well the robot is lined up behind the ball: 1 on the approach line, 0 beside the ball or
  // ahead of it.
  const Vec2 to_target = target - pose.position_m;
  const double lined_up =
      std::max(0.0, std::cos(angle_difference_rad(to_target.angle_rad(), approach)));
  // Near the ball, slower unless lined up: circling it at full speed the robot cannot turn
  // tightly enough and meets it from the side.
  double speed = s_.attack_speed_mps;
  if (to_target.norm() < s_.approach_slow_m)
    speed *= s_.approach_min_share + (1.0 - s_.approach_min_share) * lined_up;
  // The field leads the robot's centre to a point behind the ball, so that its last turn onto
  // the approach line ends before its body meets the ball (a limit circle through the ball itself
  // brings the robot's corner onto the ball while still turning, and the ball goes off to the
  // side); lined up, it charges at the ball itself.
  const Vec2 behind = target - Vec2::from_polar(s_.contact_offset_m * (1.0 - lined_up), approach);
  return follow_field(id, behind, approach, speed, Avoid::Robots);
}

WheelCommand UnivectorTeam::unstuck(int id, WheelCommand wanted, double time_s) {
  Progress& p = progress_[id];
  const Track& t = ours_.at(id);
  if (time_s < p.back_off_until_s) return p.back_off;
  // Progress: it moved, or it turned (a robot turning on the spot is not stuck).
  if (p.frames == 0 || distance(t.position_m, p.anchor_m) > s_.stuck_travel_m ||
      std::abs(angle_difference_rad(t.heading_rad, p.anchor_heading_rad)) > s_.stuck_turn_rad) {
    p.anchor_m = t.position_m;
    p.anchor_heading_rad = t.heading_rad;
    p.anchor_s = time_s;
    p.frames = p.driving_frames = 0;
  }
  // Driving or turning: a wheel commanded faster than a crawl.
  const double wheel_mps =
      std::max(std::abs(wanted.left_radps), std::abs(wanted.right_radps)) * s_.drive.wheel_radius_m;
  ++p.frames;
  if (wheel_mps > kDrivingMps) ++p.driving_frames;
  // Driving most of a window and still where it was, facing the same way: pushing a wall or a
  // robot, or jammed with a corner against a wall. Back away, turning a little so that the next
  // try comes at it from elsewhere.
  if (time_s - p.anchor_s > s_.stuck_window_s && p.driving_frames * 4 > p.frames * 3) {
    const double v_mps = (wanted.left_radps + wanted.right_radps) / 2.0 * s_.drive.wheel_radius_m;
    const double back = -sign_of(v_mps) * s_.back_off_speed_mps;
    p.back_off = wheels_from_twist(back, (id % 2 == 0 ? 1.0 : -1.0) * kBackOffTurnRadps, s_.drive);
    p.back_off_until_s = time_s + s_.back_off_s;
    p.frames = 0;
    return p.back_off;
  }
  return wanted;
}

}  // namespace vsss::sim

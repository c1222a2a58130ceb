#include "core/world/world_model.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/world/frame_ring.h"
#include "core/world/wheel_model.h"

namespace vsss {

TrackSettings WorldModelSettings::ball_track(const FieldGeometry& field) const {
  TrackSettings t;
  t.position_sigma_m = ball_position_sigma_m;
  t.velocity_sigma_mps = ball_velocity_sigma_mps;
  t.accel_sigma_mps2 = ball_accel_sigma_mps2;
  t.initial_speed_sigma_mps = ball_initial_speed_sigma_mps;
  t.gate_chi2 = ball_gate_chi2;
  t.confirm_frames = confirm_frames;
  t.memory_frames = filter_memory_frames;
  t.max_frames_unseen = max_frames_unseen;
  t.rolling_decel_mps2 = ball_decel_mps2;
  t.wall_restitution = ball_wall_restitution;
  t.field = field;
  return t;
}

TrackSettings WorldModelSettings::robot_track() const {
  TrackSettings t;
  t.position_sigma_m = robot_position_sigma_m;
  t.heading_sigma_rad = robot_heading_sigma_rad;
  t.velocity_sigma_mps = robot_velocity_sigma_mps;
  t.turn_rate_sigma_radps = robot_turn_rate_sigma_radps;
  t.accel_sigma_mps2 = robot_accel_sigma_mps2;
  t.angular_accel_sigma_radps2 = robot_angular_accel_sigma_radps2;
  t.initial_speed_sigma_mps = robot_initial_speed_sigma_mps;
  t.initial_turn_rate_sigma_radps = robot_initial_turn_rate_sigma_radps;
  t.gate_chi2 = robot_gate_chi2;
  t.confirm_frames = confirm_frames;
  t.memory_frames = filter_memory_frames;
  t.max_frames_unseen = max_frames_unseen;
  return t;
}

WorldModel::WorldModel(const FieldGeometry& field, TeamColor color, bool defends_positive_x,
                       WorldModelSettings settings)
    : field_(field),
      color_(color),
      frame_(TeamFrame::defending_positive_x(defends_positive_x)),
      settings_(settings),
      robot_track_(settings.robot_track()),
      ball_(settings.ball_track(field)),
      delay_(settings.delay, settings.drive(),
             std::max(0, settings.horizon_frames() - settings.delay.lead_frames)),
      horizon_(settings.horizon_frames()) {
  state_.field = field;
}

bool WorldModel::valid(Vec2 p) const {
  return p.is_finite() &&
         std::abs(p.x) <= field_.half_length_m() + field_.goal_depth_m + settings_.field_margin_m &&
         std::abs(p.y) <= field_.half_width_m() + settings_.field_margin_m;
}

void WorldModel::update_ball(const BallObservation& obs, std::int64_t frame, double time_s,
                             bool gate_open, bool restart) {
  const bool seen =
      obs.seen && valid(obs.position_m) && (!obs.has_velocity || obs.velocity_mps.is_finite());
  if (obs.seen && !seen) ++counters_.rejected_ball;
  TrackDetection d;
  d.position_m = obs.position_m;
  d.has_velocity = obs.has_velocity;
  d.velocity_mps = obs.velocity_mps;
  const TrackVerdict v = ball_.update(frame, time_s, seen ? &d : nullptr, gate_open, restart);
  counters_.outliers_ball += v == TrackVerdict::Outlier;
  counters_.jumps_ball += v == TrackVerdict::Jump;
  const TrackEstimate e = ball_.predicted(step_s_, horizon_);
  BallState& b = state_.ball;
  b.present = e.present;
  b.frames_unseen = e.frames_unseen;
  // Absent: nothing of the past stays in the state (a warm start could not know it).
  b.position_m = e.present ? to_team(e.position_m) : Vec2{};
  b.velocity_mps = e.present ? to_team(e.velocity_mps) : Vec2{};
}

TrackEstimate WorldModel::predicted_own(const Robot& r, std::int64_t frame) const {
  // The commands sent in the last horizon frames have not all acted yet when this frame's image
  // was taken: the one sent at frame - H + j drives the j-th step ahead.
  const int h = horizon_;
  TrackEstimate e = r.track.estimate();
  if (!e.present || h == 0) return e;
  const double b = settings_.half_track_m, radius = settings_.wheel_radius_m, dt = step_s_;
  Vec2 p = e.position_m;
  double heading = e.heading_rad, turn = e.turn_rate_radps;
  // A differential drive does not slide: only the speed along the heading carries on.
  double forward = e.velocity_mps.dot(Vec2::from_polar(1.0, heading));
  for (int j = 0; j < h; ++j) {
    const std::int64_t sent = frame - h + j;
    const std::size_t slot = frame_slot(sent, kMaxHorizonFrames);
    const WheelCommand c = r.command_frame[slot] == sent ? r.command[slot] : WheelCommand{};
    const double left = wheel_step(forward - turn * b, c.left_radps * radius, dt,
                                   settings_.robot_accel_mps2, settings_.robot_brake_mps2);
    const double right = wheel_step(forward + turn * b, c.right_radps * radius, dt,
                                    settings_.robot_accel_mps2, settings_.robot_brake_mps2);
    const double next_forward = (left + right) / 2.0, next_turn = (right - left) / (2.0 * b);
    // Midpoint rule: the mean speeds along the mean heading of the step.
    const double mid_heading = heading + (turn + next_turn) * dt / 4.0;
    p += Vec2::from_polar((forward + next_forward) * dt / 2.0, mid_heading);
    heading = wrap_angle_rad(heading + (turn + next_turn) * dt / 2.0);
    forward = next_forward;
    turn = next_turn;
  }
  e.position_m = p;
  e.heading_rad = heading;
  e.velocity_mps = Vec2::from_polar(forward, heading);
  e.turn_rate_radps = turn;
  return e;
}

bool WorldModel::usable(const RobotObservation& o) const {
  return o.seen && valid(o.pose.position_m) && std::isfinite(o.pose.heading_rad) &&
         (!o.has_velocity ||
          (o.velocity_mps.is_finite() && std::isfinite(o.angular_velocity_radps)));
}

void WorldModel::update_team(std::vector<Robot>& robots, std::vector<RobotState>& states,
                             const std::vector<RobotObservation>& obs, bool own, std::int64_t frame,
                             double time_s, bool gate_open, bool restart) {
  // Every id ever seen keeps a slot; slots stay sorted by id (deterministic order).
  for (const RobotObservation& o : obs) {
    if (!tracked_id(o.id)) continue;
    const auto it = std::lower_bound(robots.begin(), robots.end(), o.id,
                                     [](const Robot& r, int id) { return r.id < id; });
    if (it == robots.end() || it->id != o.id) {
      Robot fresh{o.id, RobotTrack(robot_track_), {}, {}};
      fresh.command_frame.fill(-1);
      const auto at = robots.insert(it, fresh);
      RobotState s;
      s.id = o.id;
      states.insert(states.begin() + (at - robots.begin()), s);
    }
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    Robot& r = robots[i];
    const RobotObservation* match = nullptr;
    for (const RobotObservation& o : obs)
      if (o.id == r.id) match = &o;
    const bool seen = match && usable(*match);
    if (match && match->seen && !seen) ++counters_.rejected_robots;
    TrackDetection d;
    if (seen) {
      d.position_m = match->pose.position_m;
      d.heading_rad = wrap_angle_rad(match->pose.heading_rad);
      d.has_velocity = match->has_velocity;
      d.velocity_mps = match->velocity_mps;
      d.turn_rate_radps = match->angular_velocity_radps;
    }
    const TrackVerdict v = r.track.update(frame, time_s, seen ? &d : nullptr, gate_open, restart);
    counters_.outliers_robots += v == TrackVerdict::Outlier;
    counters_.jumps_robots += v == TrackVerdict::Jump;
    const TrackEstimate e = own ? predicted_own(r, frame) : r.track.predicted(step_s_, horizon_);
    RobotState& s = states[i];
    s.present = e.present;
    s.frames_unseen = e.frames_unseen;
    // Absent: nothing of the past stays in the state (a warm start could not know it).
    s.pose = e.present ? to_team(Pose{e.position_m, e.heading_rad}) : Pose{};
    s.velocity_mps = e.present ? to_team(e.velocity_mps) : Vec2{};
    s.angular_velocity_radps = e.turn_rate_radps;  // a half turn keeps the sense of rotation
  }
}

void WorldModel::commands_sent(std::int64_t frame, std::span<const SentCommand> commands) {
  for (const SentCommand& c : commands) {
    const auto it = std::lower_bound(allies_.begin(), allies_.end(), c.robot_id,
                                     [](const Robot& r, int id) { return r.id < id; });
    if (it == allies_.end() || it->id != c.robot_id) continue;
    const std::size_t slot = frame_slot(frame, kMaxHorizonFrames);
    it->command_frame[slot] = frame;
    it->command[slot] = c.command;
    delay_.command_sent(c.robot_id, frame, c.command);
  }
}

void WorldModel::update_game(const RefereeCommand& referee, double time_s) {
  GameState& g = state_.game;
  // A new command is a new foul, team or quadrant: the referee may stamp every packet of the
  // same command anew, and the time since the command must not restart with each packet.
  const bool same = has_command_ && same_command(last_command_, referee);
  if (!same) {
    // A set piece waits for its GAME_ON (a STOP may sit between them); that GAME_ON restarts it
    // and uses it up, so a later STOP or HALT and GAME_ON restart nothing.
    if (is_set_piece(referee.foul)) {
      pending_set_piece_ = referee.foul;
      pending_set_piece_ours_ = referee.team == color_;
    } else if (referee.foul == Foul::GameOn) {
      g.last_set_piece = pending_set_piece_;
      g.last_set_piece_ours = pending_set_piece_ && pending_set_piece_ours_;
      pending_set_piece_.reset();
    }
    last_command_ = referee;
    command_time_s_ = time_s;
    has_command_ = true;
  }
  g.foul = referee.foul;
  g.ours = referee.team == color_;
  g.quadrant = to_team(referee.quadrant);
  g.half = referee.half;
  g.since_command_s = time_s - command_time_s_;
}

const WorldState& WorldModel::update(const Frame& frame, const RefereeCommand& referee) {
  const double dt_s = has_previous_ ? frame.time_s - state_.time_s : 0.0;
  // The prediction ahead steps by the camera's period (a missed frame aside).
  if (dt_s > 0.0 && dt_s <= 0.1) step_s_ = dt_s;
  // A new referee command is a boundary of the filters' memory: the referee may move everything,
  // and replay's warm start begins at such a command. While play is stopped, every detection is
  // taken at once (robots and ball are being placed; nobody plays on them).
  const bool restart = !has_command_ || !same_command(last_command_, referee);
  const bool gate_open = referee.foul != Foul::GameOn;
  state_.frame = frame.number;
  state_.time_s = frame.time_s;
  if (settings_.delay.estimate) {
    // The detections the tracks take (update_team): a garbled id never becomes a robot to score.
    for (const RobotObservation& o : frame.team(color_))
      if (tracked_id(o.id) && usable(o)) delay_.detected(o.id, frame.number, frame.time_s, o.pose);
    delay_.end_frame(frame.number);
    horizon_ = std::min(delay_.horizon_frames() + settings_.delay.lead_frames, kMaxHorizonFrames);
  }
  update_ball(frame.ball, frame.number, frame.time_s, gate_open, restart);
  update_team(allies_, state_.allies, frame.team(color_), true, frame.number, frame.time_s,
              gate_open, restart);
  update_team(opponents_, state_.opponents, frame.team(opponent_of(color_)), false, frame.number,
              frame.time_s, gate_open, restart);
  update_game(referee, frame.time_s);
  has_previous_ = true;
  return state_;
}

}  // namespace vsss

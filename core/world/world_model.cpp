#include "core/world/world_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"

namespace vsss {

WorldModel::WorldModel(const FieldGeometry& field, TeamColor color, bool defends_positive_x,
                       WorldModelSettings settings)
    : field_(field), color_(color), mirrored_(defends_positive_x), settings_(settings) {
  state_.field = field;
}

Pose WorldModel::to_team(const Pose& p) const {
  if (!mirrored_) return p;
  return {-p.position_m, wrap_angle_rad(p.heading_rad + std::numbers::pi)};
}

Quadrant WorldModel::to_team(Quadrant q) const {
  if (!mirrored_ || q == Quadrant::None) return q;
  // A half turn maps Q1 <-> Q3 and Q2 <-> Q4.
  return static_cast<Quadrant>((static_cast<int>(q) + 1) % 4 + 1);
}

bool WorldModel::valid(Vec2 p) const {
  return p.is_finite() &&
         std::abs(p.x) <= field_.half_length_m() + field_.goal_depth_m + settings_.field_margin_m &&
         std::abs(p.y) <= field_.half_width_m() + settings_.field_margin_m;
}

void WorldModel::update_ball(const BallObservation& obs, double dt_s) {
  BallState& b = state_.ball;
  const bool seen =
      obs.seen && valid(obs.position_m) && (!obs.has_velocity || obs.velocity_mps.is_finite());
  if (obs.seen && !seen) ++counters_.rejected_ball;
  if (seen) {
    const Vec2 p = to_team(obs.position_m);
    if (obs.has_velocity) {
      b.velocity_mps = to_team(obs.velocity_mps);
    } else if (b.present && b.frames_unseen == 0 && dt_s > 0) {
      const Vec2 measured = (p - b.position_m) / dt_s;
      b.velocity_mps = b.velocity_mps * (1.0 - settings_.velocity_smoothing) +
                       measured * settings_.velocity_smoothing;
    } else if (!b.present) {
      b.velocity_mps = {};
    }
    // Seen again after a short loss: keep the predicted velocity (a fast ball must not look
    // still for a frame); the next frames' differences correct it.
    b.position_m = p;
    b.present = true;
    b.frames_unseen = 0;
    return;
  }
  if (!b.present) return;
  if (++b.frames_unseen > settings_.max_frames_unseen) {
    b.present = false;
    b.velocity_mps = {};
    return;
  }
  // Predicted: rolling on with the usual deceleration.
  b.position_m += b.velocity_mps * dt_s;
  const double speed = b.velocity_mps.norm();
  const double slowed = std::max(0.0, speed - settings_.ball_decel_mps2 * dt_s);
  b.velocity_mps = speed > 0 ? b.velocity_mps * (slowed / speed) : Vec2{};
}

void WorldModel::update_robot(RobotState& s, const RobotObservation* obs, double dt_s, bool first) {
  const bool seen = obs && obs->seen && valid(obs->pose.position_m) &&
                    std::isfinite(obs->pose.heading_rad) &&
                    (!obs->has_velocity ||
                     (obs->velocity_mps.is_finite() && std::isfinite(obs->angular_velocity_radps)));
  if (obs && obs->seen && !seen) ++counters_.rejected_robots;
  if (seen) {
    const Pose p = to_team(obs->pose);
    if (obs->has_velocity) {
      s.velocity_mps = to_team(obs->velocity_mps);
      s.angular_velocity_radps = obs->angular_velocity_radps;
    } else if (!first && s.present && s.frames_unseen == 0 && dt_s > 0) {
      const double a = settings_.velocity_smoothing;
      s.velocity_mps = s.velocity_mps * (1 - a) + ((p.position_m - s.pose.position_m) / dt_s) * a;
      s.angular_velocity_radps = s.angular_velocity_radps * (1 - a) +
                                 angle_difference_rad(p.heading_rad, s.pose.heading_rad) / dt_s * a;
    } else if (first || !s.present) {
      s.velocity_mps = {};
      s.angular_velocity_radps = 0;
    }  // else seen again after a short loss: the predicted velocity stands
    s.pose = p;
    s.present = true;
    s.frames_unseen = 0;
    return;
  }
  if (!s.present) return;
  if (++s.frames_unseen > settings_.max_frames_unseen) {
    s.present = false;
    return;
  }
  s.pose.position_m += s.velocity_mps * dt_s;
  s.pose.heading_rad = wrap_angle_rad(s.pose.heading_rad + s.angular_velocity_radps * dt_s);
}

void WorldModel::update_game(const RefereeCommand& referee, double time_s) {
  GameState& g = state_.game;
  // A new command is a new foul, team or quadrant: the referee may stamp every packet of the
  // same command anew, and the time since the command must not restart with each packet.
  const bool same = has_command_ && same_command(last_command_, referee);
  if (!same) {
    if (has_command_ && referee.foul == Foul::GameOn && last_command_.foul != Foul::GameOn) {
      // Remember which set piece this GAME_ON restarts (STOP sits between a foul and GAME_ON).
      if (is_set_piece(last_command_.foul)) {
        g.last_set_piece = last_command_.foul;
        g.last_set_piece_ours = last_command_.team == color_;
      }
    } else if (is_set_piece(referee.foul)) {
      g.last_set_piece = referee.foul;
      g.last_set_piece_ours = referee.team == color_;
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
  const bool first = !has_previous_;
  state_.frame = frame.number;
  state_.time_s = frame.time_s;
  update_ball(frame.ball, dt_s);

  auto update_team = [&](std::vector<RobotState>& states,
                         const std::vector<RobotObservation>& obs) {
    // Every id ever seen keeps a slot; slots stay sorted by id (deterministic order).
    for (const RobotObservation& o : obs) {
      if (o.id < 0 || o.id > 255) continue;
      const auto it = std::lower_bound(states.begin(), states.end(), o.id,
                                       [](const RobotState& s, int id) { return s.id < id; });
      if (it == states.end() || it->id != o.id) {
        RobotState fresh;
        fresh.id = o.id;
        states.insert(it, fresh);
      }
    }
    for (RobotState& s : states) {
      const RobotObservation* match = nullptr;
      for (const RobotObservation& o : obs)
        if (o.id == s.id) match = &o;
      update_robot(s, match, dt_s, first);
    }
  };
  update_team(state_.allies, frame.team(color_));
  update_team(state_.opponents, frame.team(opponent_of(color_)));
  update_game(referee, frame.time_s);
  has_previous_ = true;
  return state_;
}

}  // namespace vsss

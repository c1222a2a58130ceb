#include "sim/referee.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace vsss::sim {
namespace {

// Match times are multiples of 1/60 s summed in doubles: compare durations with a tolerance so
// that "after 1.0 s" means exactly 60 frames, not 61.
constexpr double kTimeEps = 1e-9;
// place(): clearance kept between bodies, and from the walls (small enough that a goalkeeper
// 4 cm from its line, as Team::placement puts it, is left where it is).
constexpr double kClearance_m = 0.003;
constexpr double kWallClearance_m = 0.002;
// place(): the nearest-free-spot search, rings of 16 directions 1 cm apart.
constexpr double kNudgeStep_m = 0.01;
constexpr int kNudgeDirections = 16;

Half half_of(int index) {
  switch (index) {
    case 1: return Half::First;
    case 2: return Half::Second;
    case 3: return Half::OvertimeFirst;
    default: return Half::OvertimeSecond;
  }
}

// Rules: blue kicks off the first half, yellow the second; overtime alternates the same way.
TeamColor half_kicker(int index) {
  return index % 2 == 1 ? TeamColor::Blue : TeamColor::Yellow;
}

std::size_t team_index(TeamColor c) {
  return c == TeamColor::Yellow ? 1 : 0;
}

std::string score_text(const Score& s) {
  return std::to_string(s.yellow) + "-" + std::to_string(s.blue);
}

// Heading that faces along +x (side > 0) or -x.
double facing(double side) {
  return side > 0 ? 0.0 : std::numbers::pi;
}

// The robot that takes the ball in a default placement, and the goalkeeper: FIRASim's kick-off
// slots put robot 0 nearest the centre and robot 2 nearest its own goal.
constexpr int kKickerId = 0;
int keeper_id(int n) {
  return std::min(2, n - 1);
}

}  // namespace

Referee::Referee(const FieldGeometry& field, RefereeSettings settings)
    : field_(field), settings_(settings) {
  command_.half = half_of(1);
  begin_set_piece(Foul::Kickoff, half_kicker(1), Quadrant::None, 0.0);
}

double Referee::defended_side(TeamColor team) const {
  return settings_.sides(team).defends_positive_x(command_.half) ? 1.0 : -1.0;
}

bool Referee::in_goal_area_of(TeamColor team, Vec2 p) const {
  // FieldGeometry's own goal area is the one at x < 0: mirror for a team defending +x.
  const double s = defended_side(team);
  return field_.in_own_goal_area({-s * p.x, p.y});
}

void Referee::push_event(std::int64_t frame, double time_s, std::string kind, TeamColor team,
                         std::string detail, std::string reason) {
  events_.push_back(
      RefereeEvent{frame, time_s, std::move(kind), team, std::move(detail), std::move(reason)});
}

std::vector<RefereeEvent> Referee::take_events() {
  std::vector<RefereeEvent> out;
  out.swap(events_);
  return out;
}

void Referee::begin_set_piece(Foul foul, TeamColor team, Quadrant quadrant, double time_s) {
  command_ = RefereeCommand{foul, team, quadrant, time_s, command_.half};
  set_piece_ = command_;
  phase_ = Phase::SetPiece;
  phase_start_s_ = time_s;
  placement_due_ = true;
  stuck_since_s_ = -1.0;
  hold_since_s_[0] = hold_since_s_[1] = -1.0;
}

void Referee::call_foul(Foul foul, TeamColor team, Quadrant quadrant, std::string reason,
                        std::int64_t frame, double time_s) {
  push_event(frame, time_s, "foul", team, std::string(to_string(foul)), std::move(reason));
  begin_set_piece(foul, team, quadrant, time_s);
}

const RefereeCommand& Referee::update(const PhysicsWorld& world, std::int64_t frame,
                                      double time_s) {
  placement_due_ = false;
  if (finished_) return command_;

  // Halves run on match time; the clock does not stop for set pieces (kept simple, as briefed).
  if (time_s - half_start_s_ >= settings_.half_duration_s - kTimeEps) {
    push_event(frame, time_s, "half", TeamColor::None, std::string(to_string(command_.half)));
    if (half_index_ >= settings_.halves) {
      finished_ = true;
      phase_ = Phase::Finished;
      command_ = RefereeCommand{Foul::Halt, TeamColor::None, Quadrant::None, time_s, command_.half};
      push_event(frame, time_s, "end", TeamColor::None, score_text(score_));
      return command_;
    }
    ++half_index_;
    half_start_s_ = time_s;
    command_.half = half_of(half_index_);
    begin_set_piece(Foul::Kickoff, half_kicker(half_index_), Quadrant::None, time_s);
    return command_;
  }

  switch (phase_) {
    case Phase::SetPiece:
      // docs/protocols.md: after a foul the referee sends STOP some time later, then GAME_ON.
      if (time_s - phase_start_s_ >= settings_.placement_s - kTimeEps) {
        command_ =
            RefereeCommand{Foul::Stop, TeamColor::None, Quadrant::None, time_s, command_.half};
        phase_ = Phase::Stop;
        phase_start_s_ = time_s;
      }
      break;
    case Phase::Stop:
      if (time_s - phase_start_s_ >= settings_.stop_s - kTimeEps) {
        command_ =
            RefereeCommand{Foul::GameOn, TeamColor::None, Quadrant::None, time_s, command_.half};
        phase_ = Phase::GameOn;
        phase_start_s_ = time_s;
        stuck_since_s_ = -1.0;
        hold_since_s_[0] = hold_since_s_[1] = -1.0;
      }
      break;
    case Phase::GameOn: check_fouls(world, frame, time_s); break;
    case Phase::Finished: break;
  }
  return command_;
}

bool Referee::check_fouls(const PhysicsWorld& world, std::int64_t frame, double time_s) {
  // A goal first: a hard shot stays in the pocket only a few frames, so every frame counts.
  if (const int goal = world.ball_in_goal(); goal != 0) {
    const TeamColor conceding = defended_side(TeamColor::Blue) == static_cast<double>(goal)
                                    ? TeamColor::Blue
                                    : TeamColor::Yellow;
    const TeamColor scorer = opponent_of(conceding);
    (scorer == TeamColor::Yellow ? score_.yellow : score_.blue)++;
    push_event(frame, time_s, "goal", scorer, score_text(score_));
    // Rules: kick-off after each goal, by the team that conceded.
    begin_set_piece(Foul::Kickoff, conceding, Quadrant::None, time_s);
    return true;
  }

  const BodyState ball = world.ball();
  const Vec2 b = ball.pose.position_m;
  const int n = world.settings().robots_per_team;
  auto count_in_area = [&](TeamColor robots, TeamColor area_owner) {
    int count = 0;
    for (int id = 0; id < n; ++id)
      if (in_goal_area_of(area_owner, world.robot(robots, id).pose.position_m)) ++count;
    return count;
  };

  for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
    double& hold_since = hold_since_s_[team_index(team)];
    if (!in_goal_area_of(team, b)) {
      hold_since = -1.0;
      continue;
    }
    const TeamColor opponent = opponent_of(team);
    const int defenders = count_in_area(team, team);
    const int attackers = count_in_area(opponent, team);
    // Rules, PENALTY_KICK: two or more defenders in their own goal area with the ball in it.
    if (defenders >= 2) {
      call_foul(Foul::PenaltyKick, opponent, Quadrant::None,
                std::to_string(defenders) + " defenders in own goal area with the ball", frame,
                time_s);
      return true;
    }
    // Rules, GOAL_KICK: two or more attackers in the opponent's goal area with the ball in it.
    if (attackers >= 2) {
      call_foul(Foul::GoalKick, team, Quadrant::None,
                std::to_string(attackers) + " attackers in the opponent's goal area with the ball",
                frame, time_s);
      return true;
    }
    // Rules, PENALTY_KICK: the goalkeeper keeps the ball in its area more than 3 s.
    if (defenders == 0) {
      hold_since = -1.0;
    } else if (hold_since < 0.0) {
      hold_since = time_s;
    } else if (time_s - hold_since > settings_.goalkeeper_hold_s + kTimeEps) {
      call_foul(Foul::PenaltyKick, opponent, Quadrant::None,
                "goalkeeper kept the ball in its area too long", frame, time_s);
      return true;
    }
  }

  // Rules, FREE_BALL: the ball slower than 0.1 m/s for 5 s. Neutral restart: no team.
  if (ball.velocity_mps.norm() >= settings_.stuck_speed_mps) {
    stuck_since_s_ = -1.0;
  } else if (stuck_since_s_ < 0.0) {
    stuck_since_s_ = time_s;
  } else if (time_s - stuck_since_s_ >= settings_.stuck_time_s - kTimeEps) {
    call_foul(Foul::FreeBall, TeamColor::None, FieldGeometry::quadrant_of(b), "ball stuck", frame,
              time_s);
    return true;
  }
  return false;
}

Vec2 Referee::ball_placement() const {
  switch (set_piece_.foul) {
    case Foul::FreeBall: return field_.free_ball_mark(set_piece_.quadrant);
    case Foul::PenaltyKick:
      return {defended_side(opponent_of(set_piece_.team)) * field_.penalty_mark_x_m, 0.0};
    case Foul::GoalKick:
      // Inside the goal area, a robot's length from the goal line: room for the goalkeeper
      // between the ball and its goal.
      return {defended_side(set_piece_.team) *
                  (field_.half_length_m() - std::min(0.125, field_.goal_area_depth_m - 0.01)),
              0.0};
    default: return {0.0, 0.0};
  }
}

std::vector<std::pair<int, Pose>> Referee::default_placement(TeamColor team,
                                                             int robots_per_team) const {
  const double s = defended_side(team);  // own side
  const double hl = field_.half_length_m();
  const int n = robots_per_team;
  const int keeper = keeper_id(n);
  const Vec2 ball = ball_placement();
  std::vector<std::pair<int, Pose>> out;
  // `others` are field positions for the robots that are neither the kicker nor the goalkeeper
  // (or, where the goalkeeper has no special place, for every robot but the kicker), used in id
  // order; n > 5 reuses the last one and place() nudges the rest apart.
  auto fill = [&](std::optional<Pose> kicker_pose, std::optional<Pose> keeper_pose,
                  const std::vector<Vec2>& others) {
    std::size_t k = 0;
    for (int id = 0; id < n; ++id) {
      if (id == kKickerId && kicker_pose) {
        out.emplace_back(id, *kicker_pose);
      } else if (id == keeper && keeper_pose) {
        out.emplace_back(id, *keeper_pose);
      } else {
        const Vec2 p = others[std::min(k++, others.size() - 1)];
        out.emplace_back(id, Pose{p, facing(-s)});
      }
    }
  };
  const Pose own_keeper{{s * (hl - 0.05), 0.0}, std::numbers::pi / 2};

  switch (set_piece_.foul) {
    case Foul::FreeBall: {
      // Rules: one robot per team 0.20 from the ball on each side (each on the side of its own
      // goal, along x), the others outside that quadrant: here the other half along y.
      const double qy = ball.y >= 0.0 ? 1.0 : -1.0;
      const Pose at_ball{{ball.x + s * field_.free_ball_robot_distance_m, ball.y}, facing(-s)};
      const Pose keeper_pose{{s * (hl - 0.05), -qy * 0.10}, std::numbers::pi / 2};
      fill(at_ball, keeper_pose,
           {{s * (hl - 0.45), -qy * 0.30},
            {s * (hl - 0.25), -qy * 0.45},
            {s * (hl - 0.65), -qy * 0.15},
            {s * (hl - 0.65), -qy * 0.45}});
      break;
    }
    case Foul::PenaltyKick: {
      // Rules: the kicker behind the ball facing the goal, the defending goalkeeper touching its
      // goal line, all other robots in the other half.
      if (team == set_piece_.team) {
        const double d = -s;  // the goal attacked
        fill(Pose{{ball.x - d * 0.09, 0.0}, facing(d)}, own_keeper,
             {{s * 0.15, 0.30}, {s * 0.15, -0.30}, {s * 0.15, 0.0}, {s * 0.30, 0.45}});
      } else {
        const double line_x = s * (hl - field_.robot_size_m / 2.0 - 0.005);
        fill(std::nullopt, Pose{{line_x, 0.0}, std::numbers::pi / 2},
             {{-s * 0.40, 0.30}, {-s * 0.40, -0.30}, {-s * 0.55, 0.0}, {-s * 0.30, 0.50}});
      }
      break;
    }
    case Foul::GoalKick: {
      // Rules: the defending goalkeeper restarts from its goal area, the ball in front of it;
      // everyone else out of that area (the attackers in their own half).
      if (team == set_piece_.team) {
        const double keeper_x = ball.x + s * 0.08;
        fill(std::nullopt, Pose{{keeper_x, 0.0}, facing(-s)},
             {{s * 0.30, 0.30}, {s * 0.30, -0.30}, {s * 0.15, 0.0}, {s * 0.45, 0.45}});
      } else {
        fill(std::nullopt, own_keeper,
             {{s * 0.20, 0.30}, {s * 0.20, -0.30}, {s * 0.35, 0.0}, {s * 0.45, 0.45}});
      }
      break;
    }
    default: {
      // KICKOFF. Rules: each team in its own half, ball at the centre. FIRASim's slots (|x| =
      // 0.25, 0.50, 0.70 on y = 0, outside the centre circle); the kicking team's robot 0 steps
      // up to 0.10 behind the ball.
      const bool kicking = team == set_piece_.team;
      for (int id = 0; id < n; ++id) {
        Vec2 p{0.50, 0.0};
        if (id < 3) {
          p.x = std::array<double, 3>{kicking ? 0.10 : 0.25, 0.50,
                                      0.70}[static_cast<std::size_t>(id)];
        } else {
          const int k = id - 2;
          p.y = (k % 2 == 1 ? 1.0 : -1.0) * 0.25 * ((k + 1) / 2);
        }
        out.emplace_back(id, Pose{{s * p.x, p.y}, facing(-s)});
      }
      break;
    }
  }
  return out;
}

void Referee::place(PhysicsWorld& world, const std::vector<std::pair<int, Pose>>& yellow,
                    const std::vector<std::pair<int, Pose>>& blue) const {
  const int n = world.settings().robots_per_team;
  const double half_side = world.settings().robot.size_m / 2.0;
  // A robot as the disc around its square (any heading), the ball as itself.
  const double robot_r = half_side * std::numbers::sqrt2;
  const double ball_r = world.settings().ball_radius_m;
  const Vec2 ball = ball_placement();

  struct Target {
    TeamColor team;
    int id;
    Pose pose;
  };
  std::vector<Target> targets;
  // The team the restart is for places its robots first, so its kicker or goalkeeper keeps the
  // spot it chose; the other is nudged around it (FREE_BALL: yellow first, arbitrarily).
  const TeamColor first = set_piece_.team == TeamColor::Blue ? TeamColor::Blue : TeamColor::Yellow;
  for (TeamColor team : {first, opponent_of(first)}) {
    const auto& given = team == TeamColor::Yellow ? yellow : blue;
    for (int id = 0; id < n; ++id) {
      Pose pose = world.robot(team, id).pose;  // unlisted robots stay, but still get checked
      for (const auto& [gid, gpose] : given)
        if (gid == id && gpose.position_m.is_finite() && std::isfinite(gpose.heading_rad))
          pose = gpose;
      targets.push_back({team, id, pose});
    }
  }

  // Inside the walls and off the corner triangles, for a square at this heading.
  auto clamp = [&](Vec2 p, double heading) {
    const double ext = half_side * (std::abs(std::cos(heading)) + std::abs(std::sin(heading)));
    const double mx = field_.half_length_m() - ext - kWallClearance_m;
    const double my = field_.half_width_m() - ext - kWallClearance_m;
    p.x = std::clamp(p.x, -mx, mx);
    p.y = std::clamp(p.y, -my, my);
    const double limit = field_.half_length_m() + field_.half_width_m() - field_.corner_triangle_m -
                         robot_r * std::numbers::sqrt2 - kWallClearance_m;
    const double excess = std::abs(p.x) + std::abs(p.y) - limit;
    if (excess > 0.0) {  // back along the hypotenuse's normal
      p.x -= std::copysign(excess / 2.0, p.x);
      p.y -= std::copysign(excess / 2.0, p.y);
    }
    return p;
  };
  std::vector<Vec2> placed;
  auto free = [&](Vec2 p) {
    if (distance(p, ball) < robot_r + ball_r + kClearance_m) return false;
    for (Vec2 q : placed)
      if (distance(p, q) < 2.0 * robot_r + kClearance_m) return false;
    return true;
  };

  const double max_radius = field_.length_m + field_.width_m;
  for (Target& t : targets) {
    Vec2 p = clamp(t.pose.position_m, t.pose.heading_rad);
    if (!free(p)) {
      // The nearest free spot, searched outwards ring by ring in a fixed order: deterministic.
      bool found = false;
      for (double r = kNudgeStep_m; r < max_radius && !found; r += kNudgeStep_m) {
        for (int k = 0; k < kNudgeDirections && !found; ++k) {
          const Vec2 c =
              clamp(p + Vec2::from_polar(r, 2.0 * std::numbers::pi * k / kNudgeDirections),
                    t.pose.heading_rad);
          if (free(c)) {
            p = c;
            found = true;
          }
        }
      }
    }
    placed.push_back(p);
    t.pose.position_m = p;
  }

  world.place_ball(ball);
  for (const Target& t : targets) world.place_robot(t.team, t.id, t.pose);
}

}  // namespace vsss::sim

#include "sim/team_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/control/differential_drive.h"
#include "sim/univector_team.h"

namespace vsss::sim {

namespace {

// The strategy.
class StrategyTeam final : public TeamController {
 public:
  StrategyTeam(std::shared_ptr<const TeamConfig> config, TeamSetup setup, const Clock& clock)
      : team_(std::move(config), setup, clock) {}
  std::vector<std::pair<int, WheelCommand>> tick(const Frame& f, const RefereeCommand& r) override {
    trace_ = &team_.tick(f, r);
    std::vector<std::pair<int, WheelCommand>> out;
    for (const RobotTrace& rt : trace_->robots) out.emplace_back(rt.robot_id, rt.command);
    return out;
  }
  std::vector<PlacedRobot> placement(const RefereeCommand& c, const Frame& f) override {
    return team_.placement(c, f);
  }
  const TickTrace* last_trace() const override { return trace_; }
  const Team* team() const override { return &team_; }
  TeamKind kind() const override { return TeamKind::strategy(); }

 private:
  Team team_;
  const TickTrace* trace_ = nullptr;
};

// Baselines: simple on purpose, but they play by the rules (stop unless GAME_ON) and drive
// with the same differential-drive control as the strategy.
class Baseline : public TeamController {
 public:
  Baseline(TeamColor color, TeamSides sides) : color_(color), sides_(sides) {}
  std::vector<std::pair<int, WheelCommand>> tick(const Frame& f, const RefereeCommand& r) override {
    sign_ = sides_.defends_positive_x(r.half) ? -1.0 : 1.0;  // the ends change at half time
    std::vector<std::pair<int, WheelCommand>> out;
    for (const RobotObservation& robot : f.team(color_)) {
      WheelCommand cmd;
      if (r.foul == Foul::GameOn && robot.seen && f.ball.seen) cmd = drive(robot, f);
      out.emplace_back(robot.id, cmd);
    }
    return out;
  }
  std::vector<PlacedRobot> placement(const RefereeCommand&, const Frame&) override { return {}; }

 protected:
  virtual WheelCommand drive(const RobotObservation& robot, const Frame& f) = 0;
  WheelCommand go_to(const RobotObservation& robot, Vec2 target, double speed_mps) const {
    MotionRequest m = MotionRequest::go_to(target, speed_mps);
    return follow(robot.pose, m, drive_, nullptr);
  }
  TeamColor color_;
  TeamSides sides_;
  double sign_ = 1.0;  // +1 when the team attacks +x, in the half of the tick
  DriveSettings drive_;
};

class IdleTeam final : public Baseline {
 public:
  using Baseline::Baseline;
  TeamKind kind() const override { return TeamKind::of(TeamKind::Id::Idle); }

 protected:
  WheelCommand drive(const RobotObservation&, const Frame&) override { return {}; }
};

// Every robot drives straight at the ball.
class ChaserTeam final : public Baseline {
 public:
  using Baseline::Baseline;
  TeamKind kind() const override { return TeamKind::of(TeamKind::Id::Chaser); }

 protected:
  WheelCommand drive(const RobotObservation& robot, const Frame& f) override {
    return go_to(robot, f.ball.position_m, 0.6);
  }
};

// Three robots guard their goal: one on the goal line, two in a line in front of the goal area
// (a second robot inside the area would be a penalty), all following the ball's y.
class WallTeam final : public Baseline {
 public:
  using Baseline::Baseline;
  TeamKind kind() const override { return TeamKind::of(TeamKind::Id::Wall); }

 protected:
  WheelCommand drive(const RobotObservation& robot, const Frame& f) override {
    const int k = robot.id % 3;
    const double x = -sign_ * (k == 0 ? 0.69 : 0.52);
    const double lane = k == 0 ? 0.0 : (k == 1 ? 0.10 : -0.10);
    const double y = std::clamp(f.ball.position_m.y + lane, -0.3, 0.3);
    return go_to(robot, {x, y}, 0.5);
  }
};

}  // namespace

std::unique_ptr<TeamController> make_team_controller(const TeamKind& kind, TeamColor color,
                                                     TeamSides sides,
                                                     std::shared_ptr<const TeamConfig> config,
                                                     std::uint64_t match_seed, const Clock& clock) {
  switch (kind.id()) {
    case TeamKind::Id::Strategy: {
      if (!config) throw std::invalid_argument("the strategy team needs a configuration");
      TeamSetup setup{color, sides.first_half_defends_positive_x, match_seed, false};
      setup.swap_sides_at_half = sides.swap_at_half;
      return std::make_unique<StrategyTeam>(std::move(config), setup, clock);
    }
    case TeamKind::Id::Idle: return std::make_unique<IdleTeam>(color, sides);
    case TeamKind::Id::Chaser: return std::make_unique<ChaserTeam>(color, sides);
    case TeamKind::Id::Wall: return std::make_unique<WallTeam>(color, sides);
    case TeamKind::Id::Univector: return std::make_unique<UnivectorTeam>(color, sides);
    case TeamKind::Id::External:
    case TeamKind::Id::Unknown: break;
  }
  throw std::invalid_argument("unknown team '" + kind.name() + "' (" + TeamKind::names() + ")");
}

}  // namespace vsss::sim

// The team: one tick of the whole strategy per camera frame. World model, Coach, each robot's
// tree for its role, planning, control; returns the wheel commands inside the tick's trace.
// Deterministic: the decisions depend only on the frames, the referee commands, the
// configuration and the match seed (the clock only measures).
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/bt/bt.h"
#include "core/clock/clock.h"
#include "core/coach/coach.h"
#include "core/referee/team_sides.h"
#include "core/team/team_config.h"
#include "core/world/world_model.h"

namespace vsss {

struct TeamSetup {
  TeamColor color = TeamColor::Yellow;
  // The first half's side (FIRASim's default: blue defends -x, yellow +x).
  bool defends_positive_x = false;
  std::uint64_t match_seed = 0;
  bool keep_rrt_trees = false;  // replay: keep every vertex of every RRT tree in the trace
  // The rules' change of ends at half time (core/referee/team_sides.h); off: one side all match.
  bool swap_sides_at_half = false;

  TeamSides sides() const { return {defends_positive_x, swap_sides_at_half}; }
  // The side in `half`, from the referee command's half.
  bool defends_positive_x_in(Half half) const { return sides().defends_positive_x(half); }
};

struct PlacedRobot {
  int id = 0;
  Pose pose;  // field coordinates
};

class Team {
 public:
  Team(std::shared_ptr<const TeamConfig> config, TeamSetup setup, const Clock& clock);
  ~Team();
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;

  // One tick. The trace's RRT paths and targets are in field coordinates; each robot's command
  // is in trace.robots[i].command. The side defended is that of the referee command's half: a
  // new half on the other side turns the team frame round at this tick.
  const TickTrace& tick(const Frame& frame, const RefereeCommand& referee);

  // Where this team wants its robots for the set piece `command` (the placement a team sends to
  // the referee), for the robots of `frame`, in field coordinates, on the side of command.half
  // (the half-time kick-off is placed before the team has ticked in the new half).
  std::vector<PlacedRobot> placement(const RefereeCommand& command, const Frame& frame) const;

  // Replay's warm start (replay/reexecution.h): a fresh team that joins a recorded match at
  // some frame rather than at its first, with the roles the record shows and when each robot
  // took its own. Call before the first tick. The world model needs no such help: its filters
  // forget every frame older than world.memory_frames() and restart at each new referee command
  // (core/world/kalman_track.h), and the warm start begins before the referee command in force.
  void resume_roles(const std::vector<RoleSince>& roles) { coach_.resume(roles); }
  // Replay's warm start, before its first tick: the world model sees a recorded frame and the
  // commands recorded after it, and nothing decides. What the model remembers of the frames
  // before the start (the delay estimate's commands above all, core/world/delay_estimator.h)
  // is then what the recording team had.
  void observe(const Frame& frame, const RefereeCommand& referee,
               std::span<const SentCommand> sent);
  // After the tick of frame `frame`: what the robots were really sent, where it was not what
  // the tick decided. Replay re-executing a record gives the recorded commands: those moved the
  // robots of the frames that follow, and the world model predicts (and measures its delay) by
  // them. A robot not in `sent` keeps the tick's own command.
  void sent_instead(std::int64_t frame, std::span<const SentCommand> sent) {
    world_.commands_sent(frame, sent);
  }

  const TeamSetup& setup() const { return setup_; }
  const TeamConfig& config() const { return *config_; }
  const WorldModel& world_model() const { return world_; }
  // The definition of the tree `role` runs (node ids of the trace refer to it).
  const bt::TreeDefinition& tree(Role role) const {
    return *config_->trees[static_cast<int>(role)];
  }

 private:
  struct Robot;
  Robot& robot_slot(int id);
  bool follow_half(Half half);
  void to_field_frame(RobotTrace& t) const;

  std::shared_ptr<const TeamConfig> config_;
  TeamSetup setup_;
  const Clock& clock_;
  bt::Factory<RobotContext> factory_;
  WorldModel world_;
  Coach coach_;
  RrtPlanner planner_;
  BehaviourSettings behaviour_;  // the config's, with the setup's choice of keeping RRT trees
  std::vector<std::unique_ptr<Robot>> robots_;  // by id order
  std::vector<SentCommand> sent_;               // reused each tick
  TickTrace trace_;
};

}  // namespace vsss

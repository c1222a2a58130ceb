// Scenario tests of the whole strategy: a frame builder in the team's own frame (its goal at
// x = -L/2, whatever side it really defends), the referee command, N ticks of a real Team, and
// queries of the trace (which leaf ran with which status, where control drove each robot).
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/team/team.h"

namespace vsss::testing {

inline constexpr double kFrameDt = 1.0 / 60.0;

struct ScenarioOptions {
  TeamColor color = TeamColor::Yellow;
  bool defends_positive_x = false;  // true: every team-frame coordinate is rotated by pi
  // The team changes ends at half time: in a second half (Scenario::half) the team frame is the
  // other one, and so is the map from the scenario's team-frame coordinates to the field.
  bool swap_sides_at_half = false;
  std::uint64_t match_seed = 7;
  std::vector<std::string> overrides;          // apply_override assignments
  std::map<std::string, std::string> replace;  // config file name -> text (e.g. a one-leaf tree)
  bool drive_allies = false;  // move the allies by their own wheel commands (unicycle kinematics)
};

// How a wheel command moves a robot: forward speed (l + r) / 2 * wheel radius along its heading,
// turn rate (r - l) * wheel radius / (2 * half track).
struct Motion {
  double forward_mps = 0.0;
  double turn_radps = 0.0;
  Vec2 velocity_mps;  // forward_mps along the heading, in the frame the heading was given in
};
Motion motion_of(const WheelCommand& c, double heading_rad, const DriveSettings& s);

class Scenario {
 public:
  explicit Scenario(ScenarioOptions options = {});

  // The world, in the team frame. The ball rolls on at `velocity` (no friction) every frame.
  Scenario& ball(Vec2 position, Vec2 velocity = {}, bool send_velocity = true);
  Scenario& hide_ball(bool hidden = true);
  Scenario& ally(int id, Vec2 position, double heading_rad = 0.0);
  Scenario& hide_ally(int id, bool hidden = true);
  Scenario& opponent(int id, Vec2 position, double heading_rad = 0.0);
  // The referee, `ours`: the command is for this team; the quadrant is in the team frame (of
  // the half in force: set the half first).
  Scenario& referee(Foul foul, bool ours = true, Quadrant quadrant_team = Quadrant::None);
  // The half the referee's commands name (FIRST_HALF at the start).
  Scenario& half(Half h);

  // One camera frame through the team; the trace of that tick.
  const TickTrace& tick();
  // `frames` ticks; the trace of the last one.
  const TickTrace& run(int frames);

  const TickTrace& last() const { return *last_; }
  const RobotTrace& robot(int id) const;  // in the last trace
  Role role(int id) const { return robot(id).role; }
  // Where the last tick's command moves robot `id`, in the team frame.
  Motion motion(int id) const;
  // The last trace's control target of `id` and the end of its last RRT path, in the team frame.
  Vec2 target(int id) const;
  std::optional<Vec2> path_end(int id) const;
  std::vector<Vec2> path(int id) const;  // the last RRT path, team frame (empty without one)

  Pose ally_pose(int id) const;  // team frame
  Vec2 ball_position() const { return ball_position_; }
  Vec2 ball_velocity() const { return ball_velocity_; }
  double time_s() const { return static_cast<double>(frame_number_) * kFrameDt; }

  Team& team() { return *team_; }
  const Team& team() const { return *team_; }
  const TeamConfig& config() const { return *config_; }
  const FieldGeometry& field() const { return config_->field; }
  // The team frame of the current half.
  TeamFrame side() const;
  Vec2 to_field(Vec2 team_frame) const { return side().mirrored ? -team_frame : team_frame; }
  Vec2 to_team(Vec2 field_frame) const { return to_field(field_frame); }
  double heading_to_field(double h) const;
  Quadrant quadrant_to_field(Quadrant q) const;

 private:
  struct Body {
    Pose pose;
    bool hidden = false;
  };
  Frame frame() const;

  ScenarioOptions options_;
  SteppingClock clock_;
  std::shared_ptr<const TeamConfig> config_;
  std::unique_ptr<Team> team_;
  std::map<int, Body> allies_, opponents_;
  Vec2 ball_position_, ball_velocity_;
  bool ball_hidden_ = false, send_velocity_ = true;
  RefereeCommand referee_;
  std::int64_t frame_number_ = 0;
  const TickTrace* last_ = nullptr;
};

// The configuration in config/ with `overrides` applied, and no latency compensation
// (scenario.cpp).
TeamConfig load_config(const std::vector<std::string>& overrides = {},
                       const std::map<std::string, std::string>& replace = {});

// Every status a leaf of type `leaf` (e.g. "GoalPredict") had in `robot`'s last tick, in order.
std::vector<bt::Status> leaf_statuses(const Team& team, const RobotTrace& robot,
                                      std::string_view leaf);
bool ticked_with(const Team& team, const RobotTrace& robot, std::string_view leaf,
                 bt::Status status);
// The action leaf that returned RUNNING (the one driving the robot), or "" when none did.
std::string running_action(const Team& team, const RobotTrace& robot);

// The parameter `name` of the first leaf of type `leaf` in `role`'s tree (file or strategy.json).
double leaf_param(const Team& team, Role role, std::string_view leaf, const std::string& name);

// A one-node tree file (BehaviorTree.CPP v4) holding `leaf_xml`, e.g. "<BallFar/>".
std::string one_leaf_tree(const std::string& id, const std::string& leaf_xml);

// Every colour and side a team can play: the same scenario must hold for each.
struct Side {
  TeamColor color;
  bool defends_positive_x;
};
inline constexpr Side kSides[] = {{TeamColor::Yellow, false},
                                  {TeamColor::Yellow, true},
                                  {TeamColor::Blue, false},
                                  {TeamColor::Blue, true}};

inline std::string name(const Side& s) {
  return std::string(to_string(s.color)) +
         (s.defends_positive_x ? " defending +x" : " defending -x");
}

}  // namespace vsss::testing

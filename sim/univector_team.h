// The `univector` baseline: a team that plays as most VSSS teams do, to measure the strategy
// against something stronger than `chaser` and `wall` (docs/baselines.md). Three roles by simple
// rules each tick: the robot nearest its own goal keeps (on its line, at the ball's predicted y,
// within the goal mouth; it spins the ball away when it reaches it, and pushes a ball resting in
// its area out before the 3 s hold rule); the robot nearest the ball of the other two attacks
// (it follows the univector field of Lim et al. 2008, sim/univector_field.h, to the ball,
// arriving along the line to the enemy goal, with the other robots and the walls as obstacles);
// the third defends, between the ball and its goal in its own half, outside the goal area. A
// robot that makes no progress for a second while driving backs off briefly. The field's
// direction becomes wheel speeds by heading-following, forwards or backwards, whichever is
// nearer, through the core's differential-drive model (core/control/differential_drive.h, which
// also drives it to fixed places); it plays only on GAME_ON, as every baseline does, and takes
// the referee's placement for set pieces. It plays on the 3 vs 3 field.
//
// Deterministic: its decisions come from the frames, the referee commands and its own memory of
// the previous frames (ball and robot velocities, roles, progress), nothing else.
#pragma once
#include <map>
#include <optional>
#include <vector>

#include "core/control/differential_drive.h"
#include "sim/team_controller.h"
#include "sim/univector_field.h"

namespace vsss::sim {

struct UnivectorTeamSettings {
  // Lim et al.'s field, with the spirals a little wider and gentler than their evolved 0.0537 and
  // 0.0415 m, for robots that accelerate at only 1.26 m/s^2 (docs/physics.md).
  UnivectorParams field{
      .de_m = 0.07, .kr_m = 0.05, .k0_s = 0.12, .dmin_m = 0.0348, .delta_m = 0.0457};
  // Wheel saturation as the strategy's shipped control (config/strategy.json), so that neither
  // team has the faster robots. A heading gain of half the core's: with the camera's and the
  // drive's delays (3 frames and more) a stiffer heading loop weaves along the field (against
  // `vsss`, 40 matches: 39-26 at 12 1/s, 89-6 at 4; docs/baselines.md).
  DriveSettings drive{.max_wheel_radps = 50.0, .heading_gain = 4.0};
  // The field is read where the robot will be this long ahead: the command delay and more.
  double lookahead_s = 0.05;
  // The field's curvature, fed forward into the turn rate: measured over this step along it,
  // and at most a turn of this radius (at the target and at obstacles it is unbounded).
  double curvature_step_m = 0.01;
  double max_curvature_radpm = 1.0 / 0.04;
  // The walls are obstacles to the field, but not a wall the target is this near.
  double wall_obstacle_m = 0.12;
  // A robot nearer a wall than its half width and this drives along it, not into it.
  double wall_guard_m = 0.02;
  // The attacker's target is kept this far from the walls beyond the robot's half width, so that
  // it can still turn there (its half diagonal is 0.053 m) and still reaches a ball at the wall
  // with its front.
  double wall_clearance_m = 0.0175;

  double attack_speed_mps = 0.9;  // the attacker's cruise along the field
  double defend_speed_mps = 0.7;  // the defender's to its place
  double keeper_speed_mps = 0.8;
  // Within approach_slow_m of the ball the attacker slows down to this share of its speed, unless
  // it is lined up behind the ball (in full when on the approach line).
  double approach_slow_m = 0.15;
  double approach_min_share = 0.4;
  // The attacker's field leads to this far behind the ball, times how far it is from lined up
  // behind it (its centre is 0.059 m behind the ball when they touch).
  double contact_offset_m = 0.06;
  // A ball this near a wall (beyond its radius) and touching the attacker: it spins it out.
  double wall_spin_m = 0.03;
  // Obstacles nearer the ball than this are left out of the attacker's field: it contests the
  // ball instead of shying away from an opponent at it.
  double contest_radius_m = 0.12;
  // The attacker aims at the ball where it will be after the time to reach it, at most this.
  double max_lead_s = 0.5;

  // The goalkeeper's line, from its goal line (a robot's half width and a little), and how far
  // along it the goalkeeper goes: the goal mouth less a robot's half width.
  double keeper_line_m = 0.04;
  double keeper_reach_m = 0.16;
  // A spin (the keeper's at the ball, the attacker's at a wall) turns this fast: the most
  // 50 rad/s wheels give; the ball's centre within this of the robot's, which the corners reach
  // (0.053 + the ball's radius).
  double spin_radps = 25.0;
  double spin_radius_m = 0.075;
  // A ball in the goal area (grown by the margin) slower than this is pushed out, in a direction
  // within the angle of straight away from the goal centre.
  double keeper_clear_speed_mps = 0.3;
  double keeper_clear_margin_m = 0.02;
  double keeper_clear_angle_rad = 1.0;
  double keeper_contest_m = 0.15;  // an opponent this near the ball: the keeper holds its line
  // Along its line the keeper's speed is this gain times its distance to its place (at most
  // keeper_speed_mps), leaning back onto the line by this angle per metre off it. Off the line by
  // more than keeper_off_line_m (a ball passes between it and the end wall) and nearer its place
  // than keeper_step_m, it turns and steps back onto the line; further off than keeper_return_m
  // it goes back round the ball.
  double keeper_gain_1ps = 8.0;
  double keeper_lean_radpm = 20.0;
  double keeper_off_line_m = 0.025;
  double keeper_step_m = 0.03;
  double keeper_return_m = 0.08;

  // The defender's place on the line from its goal centre to the ball: this share of the way,
  // within the distances below, outside its goal area and in its own half.
  double defender_share = 0.5;
  double defender_min_m = 0.22;
  double defender_max_m = 0.50;
  double defender_clear_radius_m = 0.18;  // the ball this near and ahead of it: push it away
  double place_radius_m = 0.05;  // nearer its place than this, a robot stops following the field

  // Rules: two robots of a team in its goal area with the ball there is a penalty. The field
  // players leave the area (grown by the keep-out) when the ball is near it (the area grown by
  // ball-near), wait this far in front of it while the ball is in it (grown by the ball margin),
  // and the defender's place is no nearer.
  double area_keep_out_m = 0.05;
  double area_ball_near_m = 0.30;
  double area_ball_margin_m = 0.03;
  double area_wait_m = 0.10;
  // Where the attacker waits while the ball is in the own goal area: further out than the
  // defender, so that the two do not fight for one place, and within this of the middle.
  double attacker_wait_m = 0.25;
  double attacker_wait_y_m = 0.25;

  // Role switches need a margin, so that two robots at much the same distance do not swap
  // every frame.
  double keeper_switch_margin_m = 0.15;
  double attacker_switch_margin_m = 0.08;
  double behind_ball_penalty_m = 0.15;  // a robot ahead of the ball must first go round it

  // No progress: less than this travel and this turn over this long while driving, then back
  // off this long.
  double stuck_travel_m = 0.03;
  double stuck_turn_rad = 0.5;
  double stuck_window_s = 1.0;
  double back_off_s = 0.35;
  double back_off_speed_mps = 0.5;

  // Velocities from positions when the camera gives none: over this many frames.
  int velocity_frames = 6;
};

enum class UnivectorRole { Goalkeeper, Defender, Attacker };

class UnivectorTeam final : public TeamController {
 public:
  UnivectorTeam(TeamColor color, TeamSides sides, UnivectorTeamSettings settings = {});

  std::vector<std::pair<int, WheelCommand>> tick(const Frame& frame,
                                                 const RefereeCommand& referee) override;
  // The rules' default placement (the referee's): robot 0 takes the ball, robot 2 keeps.
  std::vector<PlacedRobot> placement(const RefereeCommand&, const Frame&) override { return {}; }
  TeamKind kind() const override { return TeamKind::of(TeamKind::Id::Univector); }

  // The role of each robot id in the last tick played (GAME_ON); empty before the first.
  const std::map<int, UnivectorRole>& roles() const { return roles_; }

 private:
  // What the team remembers of a body, in field coordinates: recent positions for a velocity.
  struct Track {
    bool known = false;
    Vec2 position_m;
    double heading_rad = 0.0;
    Vec2 velocity_mps;
    std::vector<std::pair<double, Vec2>> history;  // (time, position), oldest first
  };
  struct Progress {
    Vec2 anchor_m;  // where the robot was when the window began, and its heading
    double anchor_heading_rad = 0.0;
    double anchor_s = 0.0;
    int frames = 0, driving_frames = 0;  // in the window, and those commanded to drive
    double back_off_until_s = -1.0;
    WheelCommand back_off;
    double drive_sign = 1.0;  // +1 forwards, -1 backwards: kept until the other is clearly nearer
  };

  void observe(const Frame& f);
  void update_track(Track& t, bool seen, Vec2 position_m, double heading_rad, bool has_velocity,
                    Vec2 velocity_mps, double time_s) const;
  void choose_roles(const std::vector<int>& ids);

  // Each robot in the team's own frame (it attacks +x).
  WheelCommand goalkeeper(int id);
  WheelCommand defender(int id);
  WheelCommand attacker(int id);
  // What the field steers round: nothing, the robots (but those at the ball, which the robot
  // contests), or the robots and the ball (a robot going to its place).
  enum class Avoid { Nothing, Robots, RobotsAndBall };
  WheelCommand follow_field(int id, Vec2 target_m, double approach_rad, double speed_mps,
                            Avoid avoid);
  // To a place, round the robots and the ball; there, turned across the field.
  WheelCommand go_to(int id, Vec2 place_m, double speed_mps);
  // `direction_rad` at `position_m`, turned along a wall the robot is at instead of into it.
  double along_walls(Vec2 position_m, double direction_rad) const;
  // Heading-following: toward `direction_rad`, forwards or backwards, turning with the path's
  // curvature (rad/m, fed forward) and the heading error.
  WheelCommand steer(int id, double direction_rad, double speed_mps, double curvature_radpm = 0.0);
  WheelCommand unstuck(int id, WheelCommand wanted, double time_s);

  // A field player's way out of its goal area, when it is there with the ball near.
  std::optional<WheelCommand> keep_out_of_own_goal_area(int id) const;
  double area_front_x() const;  // own frame
  Pose own_pose(int id) const;
  Vec2 own(Vec2 field_m) const { return field_m * sign_; }
  Vec2 ball_ahead_m(double t_s) const;  // the ball's position t_s ahead, own frame

  TeamColor color_;
  TeamSides sides_;
  UnivectorTeamSettings s_;
  FieldGeometry field_;
  double sign_ = 1.0;  // +1 when the team attacks +x, in the half of the tick
  Track ball_;
  std::map<int, Track> ours_, theirs_;
  std::map<int, Progress> progress_;
  std::map<int, UnivectorRole> roles_;
  int keeper_ = -1, attacker_ = -1;
};

}  // namespace vsss::sim

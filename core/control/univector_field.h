// The univector field of Lim, Choi, Kim and Kim, "Evolutionary univector field-based navigation
// with collision avoidance for mobile robot" (IFAC World Congress 2008), which most VSSS teams
// steer by: at every point of the field one direction (a unit vector, hence the name) to drive
// in, so that a robot that follows it arrives at a target moving in a chosen direction (at the
// ball, toward the goal) and keeps clear of obstacles on the way. Pure functions of positions in
// metres and velocities in m/s; directions are angles in radians, counter-clockwise from +x.
//
// The move-to-goal field is made of two hyperbolic spirals, centred de either side of the target
// on the line through it perpendicular to the approach direction: with rho the distance to a
// spiral's centre and theta the angle from it,
//   phi_h = theta +- pi/2 (2 - (de + Kr) / (rho + Kr))   for rho > de (from far away: inwards)
//   phi_h = theta +- pi/2 sqrt(rho / de)                 for rho <= de (from the centre: outwards)
// so every spiral converges on its circle of radius de, which passes through the target along
// the approach direction (+ counter-clockwise, - clockwise). Beside the band of width 2 de along
// the approach line the field is the spiral of that side; within the band behind the target it
// is the two spirals' unit vectors weighted by the distance to the band's far edge, so that it
// turns smoothly into the approach direction at the target. One change to Lim et al.: they blend
// across the band in front of the target too, where on the approach line the two spirals cancel
// (one points up, the other down) and a robot that follows the field stops dead in front of the
// ball; here the band in front of the target takes the spiral of its side (the one above on the
// line itself), so that the robot goes round the target.
//
// The avoid-obstacle field points straight away from an obstacle, moved by K0 (v_obstacle -
// v_robot) to where the encounter will be. The composition: within dmin of the nearest obstacle
// only avoidance; beyond, the move-to-goal direction turned toward the avoidance direction by
// the Gaussian weight exp(-(d - dmin)^2 / (2 delta^2)).
#pragma once
#include <span>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/vec2.h"

namespace vsss {

struct UnivectorParams {
  // Lim et al.'s evolved values (in centimetres there: 5.37, 4.15, 0.12, 3.48, 4.57) are the
  // defaults; the univector team overrides some for its robots and field (sim/univector_team.h).
  double de_m = 0.0537;     // radius of the spirals' limit circles
  double kr_m = 0.0415;     // how gently a spiral turns in from far away
  double k0_s = 0.12;       // how far ahead an obstacle's relative motion is taken into account
  double dmin_m = 0.0348;   // within this of an obstacle, only avoid it
  double delta_m = 0.0457;  // width of the Gaussian that blends avoidance in beyond dmin
};

struct UnivectorObstacle {
  Vec2 position_m;
  Vec2 velocity_mps;
  // Distances are measured from this far out of the centre (0: Lim et al.'s point obstacles):
  // an obstacle the robot's body must not touch has the contact distance here.
  double radius_m = 0.0;
};

// The direction of the hyperbolic spiral centred at the origin, at `offset_m` from it.
double hyperbolic_spiral_rad(Vec2 offset_m, bool counter_clockwise, const UnivectorParams& p);

// The move-to-goal field at `position_m`: toward `target_m`, arriving there along `approach_rad`.
double move_to_goal_rad(Vec2 position_m, Vec2 target_m, double approach_rad,
                        const UnivectorParams& p);

// Where Lim et al. place an obstacle for a robot moving at `robot_velocity_mps`: shifted by
// K0 (v_obstacle - v_robot), but never past the obstacle's distance to the robot.
Vec2 virtual_obstacle_m(const UnivectorObstacle& obstacle, Vec2 robot_position_m,
                        Vec2 robot_velocity_mps, const UnivectorParams& p);

// The avoid-obstacle field at `position_m`: straight away from `obstacle_m`.
double avoid_obstacle_rad(Vec2 position_m, Vec2 obstacle_m);

// The weight of avoidance at distance `distance_m` from the nearest obstacle: 1 within dmin,
// the Gaussian beyond.
double avoidance_weight(double distance_m, const UnivectorParams& p);

// The composed field: move-to-goal, turned away from the nearest (virtual) obstacle, nearest by
// the distance to its radius.
double univector_rad(Vec2 position_m, Vec2 velocity_mps, Vec2 target_m, double approach_rad,
                     std::span<const UnivectorObstacle> obstacles, const UnivectorParams& p);

// The walls as obstacles for a robot at `position_m` steering to `target_m` (the field knows no
// walls, and a robot that meets one at an angle jams there, its corner against it): the point of
// each wall nearest the robot, the end walls only beside the goal mouth, and no wall that the
// target is within `keep_m` of (a ball at a wall is played along it). Appended to `out`.
void append_wall_obstacles(Vec2 position_m, Vec2 target_m, const FieldGeometry& field,
                           double keep_m, std::vector<UnivectorObstacle>& out);

}  // namespace vsss

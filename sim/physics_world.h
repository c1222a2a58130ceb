// The physics of a simulated VSSS match: the walled field with its goal pockets, the robots of
// both teams (differential drive, wheel speeds as FIRASim takes them) and the ball, stepped one
// camera frame at a time. Box2D does the work behind this interface (physics_world.cpp is the
// only file that sees it); SI units here, decimetres inside. Deterministic: the same inputs give
// the same state bit for bit, which state_hash() exposes for tests.
#pragma once
#include <cstdint>
#include <memory>

#include "core/control/wheel_command.h"
#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/world/frame.h"
#include "sim/physics_settings.h"

namespace vsss::sim {

struct BodyState {
  Pose pose;                            // metres, radians
  Vec2 velocity_mps;                    // of the centre
  double angular_velocity_radps = 0.0;  // counter-clockwise positive
};

class PhysicsWorld {
 public:
  // Robots start on their kick-off poses (blue on the left), the ball at rest at the centre, and
  // every command is zero.
  PhysicsWorld(const FieldGeometry& field, const PhysicsSettings& settings);
  ~PhysicsWorld();
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Teleports with zero velocity. `id` in [0, robots_per_team); std::out_of_range otherwise.
  void place_robot(TeamColor team, int id, Pose pose);
  void place_ball(Vec2 position_m, Vec2 velocity_mps = {});
  // Persists until changed, as in FIRASim (no timeout). Non-finite speeds count as zero. The
  // wheels first respond command_delay_frames step() calls later (PhysicsSettings).
  void set_command(TeamColor team, int id, WheelCommand cmd);
  WheelCommand command(TeamColor team, int id) const;  // the one last set

  // One camera frame: `substeps` Box2D steps, each preceded by the wheel and rolling forces.
  void step();

  BodyState robot(TeamColor team, int id) const;
  BodyState ball() const;
  // Perfect vision: everything seen, velocities included.
  Frame observe(std::int64_t frame_number, double time_s) const;
  // FNV-1a over the exact bits of every body's position, angle and velocities.
  std::uint64_t state_hash() const;

  // -1 when the ball has fully crossed the left goal line (x < 0) inside the goal mouth, +1 the
  // right one, 0 otherwise.
  int ball_in_goal() const;

  // FIRASim's kick-off poses: the team on the left at x = -0.25, -0.50, -0.70 facing +x (robots
  // 0, 1, 2), the other mirrored facing -x, all on y = 0; ball at rest at the centre.
  // Velocities are zeroed; commands are left as they are.
  void set_kickoff_positions(bool blue_on_left);

  const FieldGeometry& field() const;
  const PhysicsSettings& settings() const;
  std::int64_t frames_stepped() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::sim

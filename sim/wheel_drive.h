// How a differential-drive robot's wheels and casters move its body over one physics substep,
// in the robot's own frame: forward speed and turn rate in, forward speed and turn rate out
// (the caller drops the sideways velocity, which the wheels never allow). Pure arithmetic, no
// Box2D, so that it can be read, tested and reasoned about on its own. docs/physics.md derives
// the wheel-servo model and its numbers.
#pragma once

#include "core/control/wheel_command.h"
#include "sim/physics_settings.h"

namespace vsss::sim {

struct DriveState {
  double forward_mps = 0.0;
  double turn_radps = 0.0;  // counter-clockwise positive
  // kWheelServo: time left (s) with the body tipped forward onto its casters after braking.
  double tipped_s = 0.0;
};

class WheelDrive {
 public:
  explicit WheelDrive(const RobotModel& model);

  // The state after `dt_s` with the wheels commanded to `cmd`.
  DriveState step(DriveState state, WheelCommand cmd, double dt_s) const;

  // About the vertical axis through the centre; for the Box2D body too.
  double inertia_kgm2() const { return inertia_kgm2_; }
  // kWheelServo: the most each wheel can push the floor (N) and the casters' sliding drag (N),
  // driving and braking.
  struct Forces {
    double wheel_traction_n = 0.0;
    double caster_drag_n = 0.0;
  };
  Forces driving() const { return driving_; }
  Forces braking() const { return braking_; }

 private:
  DriveState servo_step(DriveState state, WheelCommand cmd, double dt_s) const;
  DriveState stiffness_step(DriveState state, WheelCommand cmd, double dt_s) const;

  RobotModel m_;
  double inertia_kgm2_ = 0.0;
  Forces driving_, braking_;
  double legacy_force_limit_n_ = 0.0;
};

}  // namespace vsss::sim

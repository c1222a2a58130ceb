// The own robots' drive as the world model predicts it: each wheel's ground speed approaches
// the commanded one at a constant acceleration, or a constant deceleration while slowing
// (FIRASim, measured: docs/world-model.md). Shared by the prediction ahead (world_model.cpp)
// and the delay estimate (delay_estimator.cpp), which must model the drive alike.
#pragma once

namespace vsss {

// One wheel's ground speed after `dt_s` of driving toward `target_mps`: it slows at `brake_mps2`
// while its speed shrinks or reverses, and speeds up at `accel_mps2` away from zero.
double wheel_step(double v_mps, double target_mps, double dt_s, double accel_mps2,
                  double brake_mps2);

}  // namespace vsss

#include "core/world/wheel_model.h"

#include <algorithm>
#include <cmath>

namespace vsss {

double wheel_step(double v_mps, double target_mps, double dt_s, double accel_mps2,
                  double brake_mps2) {
  double v = v_mps, left_s = dt_s;
  if (v != 0.0 && (target_mps * v <= 0.0 || std::abs(target_mps) < std::abs(v))) {
    // Slowing: toward the target if it lies on the same side, else toward zero first.
    const double goal = target_mps * v > 0.0 ? target_mps : 0.0;
    const double need_s = std::abs(v - goal) / brake_mps2;
    if (need_s >= left_s) return v + (goal > v ? 1.0 : -1.0) * brake_mps2 * left_s;
    v = goal;
    left_s -= need_s;
  }
  return v + std::clamp(target_mps - v, -accel_mps2 * left_s, accel_mps2 * left_s);
}

}  // namespace vsss

// Angle helpers: the core works in radians, wrapped to (-pi, pi].
#pragma once
#include <cmath>
#include <numbers>

namespace vsss {

inline double wrap_angle_rad(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

inline double angle_difference_rad(double to, double from) {
  return wrap_angle_rad(to - from);
}

constexpr double deg_to_rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

}  // namespace vsss

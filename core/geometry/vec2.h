// A 2D vector in metres (or metres per second): the one geometric value type of the core.
#pragma once
#include <cmath>

namespace vsss {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;

  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  // z of the 3D cross product: positive when `o` is counter-clockwise from this.
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  constexpr double squared_norm() const { return x * x + y * y; }
  double norm() const { return std::hypot(x, y); }
  double angle_rad() const { return std::atan2(y, x); }
  Vec2 normalized() const {
    const double n = norm();
    return n > 0.0 ? Vec2{x / n, y / n} : Vec2{};
  }
  Vec2 rotated(double angle_rad) const {
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    return {c * x - s * y, s * x + c * y};
  }
  constexpr Vec2 perpendicular() const { return {-y, x}; }
  bool is_finite() const { return std::isfinite(x) && std::isfinite(y); }

  static Vec2 from_polar(double length, double angle_rad) {
    return {length * std::cos(angle_rad), length * std::sin(angle_rad)};
  }
};

constexpr Vec2 operator*(double s, Vec2 v) {
  return v * s;
}

inline double distance(Vec2 a, Vec2 b) {
  return (a - b).norm();
}

}  // namespace vsss

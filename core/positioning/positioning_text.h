// Private to the module: numbers and points as the error messages print them.
#pragma once
#include <cstdio>
#include <string>

#include "core/geometry/vec2.h"

namespace vsss::positioning_detail {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict, a false positive) on
// "(" + std::string.
inline std::string point_text(Vec2 p) {
  std::string s = "(";
  s += number_text(p.x);
  s += ", ";
  s += number_text(p.y);
  s += ')';
  return s;
}

}  // namespace vsss::positioning_detail

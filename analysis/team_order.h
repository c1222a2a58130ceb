// The analysis keeps per-team figures in arrays in a fixed order: yellow first, then blue.
#pragma once
#include "core/referee/team_color.h"

namespace vsss::analysis {

inline TeamColor team_of_order(int order) {
  return order == 0 ? TeamColor::Yellow : TeamColor::Blue;
}

}  // namespace vsss::analysis

// Shared checks of the positioning tests.
#pragma once
#include <gtest/gtest.h>

#include "core/positioning/positioning.h"

namespace vsss::positioning_test {

// `q` lies inside the hull and its weights are barycentric: each >= 0, summing to 1.
inline void expect_barycentric(const DelaunayPositioning& p, Vec2 q) {
  const auto loc = p.locate(q);
  ASSERT_TRUE(loc.inside_hull) << q.x << ", " << q.y;
  double sum = 0.0;
  for (double w : loc.weight) {
    EXPECT_GE(w, 0.0);
    sum += w;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

}  // namespace vsss::positioning_test

// The blend itself on staged sample sets whose answers are worked out by hand.
#include <gtest/gtest.h>

#include "tests/core/positioning/positioning_test_support.h"

#include <cmath>
#include <numbers>
#include <thread>

#include "core/config_error.h"
#include "core/geometry/angle.h"
#include "core/positioning/positioning.h"

namespace vsss {
namespace {

PositioningSample sample(Vec2 ball, Vec2 robot, double heading_deg, int line) {
  return {ball, {robot, deg_to_rad(heading_deg)}, line, false};
}

// A right triangle of ball positions: a = (0, 0), b = (0.4, 0), c = (0, 0.3).
std::vector<PositioningSample> staged_triangle() {
  return {sample({0.0, 0.0}, {-0.2, 0.1}, 0.0, 1), sample({0.4, 0.0}, {0.1, -0.2}, 90.0, 2),
          sample({0.0, 0.3}, {0.3, 0.3}, 45.0, 3)};
}

double weight_of(const DelaunayPositioning::Location& loc, int sample_index) {
  double w = 0.0;
  for (int k = 0; k < 3; ++k)
    if (loc.sample[k] == sample_index) w += loc.weight[k];
  return w;
}

TEST(DelaunayPositioning, QueryAtASampleReturnsItsPoseExactly) {
  const DelaunayPositioning p(staged_triangle());
  for (const auto& s : p.samples()) {
    const Pose got = p.query(s.ball_m);
    EXPECT_NEAR(got.position_m.x, s.robot.position_m.x, 1e-12);
    EXPECT_NEAR(got.position_m.y, s.robot.position_m.y, 1e-12);
    EXPECT_NEAR(got.heading_rad, s.robot.heading_rad, 1e-12);
    EXPECT_EQ(got, s.robot);  // and in fact bit for bit
  }
}

TEST(DelaunayPositioning, InsideATriangleIsTheBarycentricBlend) {
  const DelaunayPositioning p(staged_triangle());
  // q = (0.1, 0.1): w_b = x / 0.4 = 3/12, w_c = y / 0.3 = 4/12, w_a = 1 - w_b - w_c = 5/12.
  const auto loc = p.locate({0.1, 0.1});
  EXPECT_TRUE(loc.inside_hull);
  EXPECT_NEAR(weight_of(loc, 0), 5.0 / 12.0, 1e-12);
  EXPECT_NEAR(weight_of(loc, 1), 3.0 / 12.0, 1e-12);
  EXPECT_NEAR(weight_of(loc, 2), 4.0 / 12.0, 1e-12);

  const Pose got = p.query({0.1, 0.1});
  // 5/12 (-0.2, 0.1) + 3/12 (0.1, -0.2) + 4/12 (0.3, 0.3) = (0.5/12, 1.1/12).
  EXPECT_NEAR(got.position_m.x, 0.5 / 12.0, 1e-12);
  EXPECT_NEAR(got.position_m.y, 1.1 / 12.0, 1e-12);
  // sin: 3/12 + 4/12 sqrt(2)/2; cos: 5/12 + 4/12 sqrt(2)/2 (the 1/12 cancels).
  const double r2 = std::numbers::sqrt2;
  EXPECT_NEAR(got.heading_rad, std::atan2(3.0 + 2.0 * r2, 5.0 + 2.0 * r2), 1e-12);
}

TEST(DelaunayPositioning, OnAHullEdgeOnlyTheEdgesEndsCount) {
  const DelaunayPositioning p(staged_triangle());
  const auto loc = p.locate({0.1, 0.0});  // a quarter of the way from a to b
  EXPECT_TRUE(loc.inside_hull);
  EXPECT_NEAR(weight_of(loc, 0), 0.75, 1e-12);
  EXPECT_NEAR(weight_of(loc, 1), 0.25, 1e-12);
  EXPECT_NEAR(weight_of(loc, 2), 0.0, 1e-12);
  const Pose got = p.query({0.1, 0.0});
  EXPECT_NEAR(got.position_m.x, 0.75 * -0.2 + 0.25 * 0.1, 1e-12);
  EXPECT_NEAR(got.position_m.y, 0.75 * 0.1 + 0.25 * -0.2, 1e-12);
  EXPECT_NEAR(got.heading_rad, std::atan2(0.25, 0.75), 1e-12);
}

// A sample a hair's breadth (2e-24 m) inside the hull edge from b to c makes a sliver, whose area
// is below the rounding of its products: the blend there was NaN (found by
// fuzz/positioning_file_fuzzer). The midpoint of the edge is the blend of the edge's two ends.
TEST(DelaunayPositioning, ASliverTriangleBlendsAlongItsLongestEdge) {
  const DelaunayPositioning p(
      {sample({0.2, -0.4}, {0.01, 0.1}, 0.0, 1), sample({-0.2, 0.4}, {-0.39, 0.26}, 90.0, 2),
       sample({2e-24, 0.0}, {0.0, 0.09}, 45.0, 3), sample({0.4, 0.66}, {0.1, 0.0}, 0.0, 4)});
  const Pose got = p.query({0.0, 0.0});
  ASSERT_TRUE(std::isfinite(got.position_m.x) && std::isfinite(got.position_m.y) &&
              std::isfinite(got.heading_rad));
  EXPECT_NEAR(got.position_m.x, (0.01 - 0.39) / 2, 1e-9);
  EXPECT_NEAR(got.position_m.y, (0.1 + 0.26) / 2, 1e-9);
  EXPECT_NEAR(got.heading_rad, std::numbers::pi / 4, 1e-9);
  // Inside the sliver, off the edge by less than the sample: still along the edge, finite.
  const Pose inside = p.query({1e-24, 0.0});
  EXPECT_NEAR(inside.position_m.x, (0.01 - 0.39) / 2, 1e-9);
}

// A unit square split by the Delaunay rule; its centre is on the shared diagonal either way.
TEST(DelaunayPositioning, FourSamplesSquareCentreBlendsTheDiagonal) {
  const DelaunayPositioning p({sample({0, 0}, {0, 0}, 0, 1), sample({1, 0}, {1, 0}, 0, 2),
                               sample({1, 1}, {1, 1}, 0, 3), sample({0, 1}, {0, 1}, 0, 4)});
  EXPECT_EQ(p.triangles().size(), 2u);
  const Pose got = p.query({0.5, 0.5});
  // The robot positions equal the ball positions, so any correct blend is the identity.
  EXPECT_NEAR(got.position_m.x, 0.5, 1e-12);
  EXPECT_NEAR(got.position_m.y, 0.5, 1e-12);
  const Pose q = p.query({0.3, 0.8});
  EXPECT_NEAR(q.position_m.x, 0.3, 1e-12);
  EXPECT_NEAR(q.position_m.y, 0.8, 1e-12);
}

TEST(DelaunayPositioning, WeightsAreNonNegativeAndSumToOneInside) {
  const DelaunayPositioning p(staged_triangle());
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 30; ++j) {
      const Vec2 q{0.01 * i, 0.01 * j};
      if (q.x / 0.4 + q.y / 0.3 > 1.0 - 1e-9) continue;  // outside, or on the hypotenuse
      positioning_test::expect_barycentric(p, q);
    }
  }
}

TEST(DelaunayPositioning, OutsideTheHullTheNearestSampleWithWeightOne) {
  const DelaunayPositioning p(staged_triangle());
  // (1, 1): distances to a, b, c are 1.414, 1.166, 1.221: b is nearest.
  const auto loc = p.locate({1.0, 1.0});
  EXPECT_FALSE(loc.inside_hull);
  EXPECT_EQ(loc.sample[0], 1);
  EXPECT_EQ(loc.weight[0], 1.0);
  EXPECT_EQ(loc.weight[1] + loc.weight[2], 0.0);
  EXPECT_EQ(p.query({1.0, 1.0}), p.samples()[1].robot);
  EXPECT_EQ(p.query({-0.5, -0.1}), p.samples()[0].robot);
}

TEST(DelaunayPositioning, TrianglesAreCanonicalAndCounterClockwise) {
  const DelaunayPositioning p(staged_triangle());
  ASSERT_EQ(p.triangles().size(), 1u);
  EXPECT_EQ(p.triangles()[0], (std::array<int, 3>{0, 1, 2}));
}

TEST(DelaunayPositioning, HeadingsWrapAcrossPi) {
  // 170 and -170 degrees blend to 180, not to 0.
  const DelaunayPositioning p({sample({0, 0}, {0, 0}, 170, 1), sample({1, 0}, {0, 0}, -170, 2),
                               sample({0, 1}, {0, 0}, 180, 3)});
  const Pose got = p.query({0.5, 0.0});
  EXPECT_NEAR(std::abs(got.heading_rad), std::numbers::pi, 1e-12);
}

TEST(DelaunayPositioning, RejectsDegenerateSampleSets) {
  try {
    DelaunayPositioning({sample({0, 0}, {}, 0, 1), sample({1, 0}, {}, 0, 2)}, "two.txt");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "two.txt: 2 samples; at least 3 with ball positions not all on one line are "
                 "needed");
  }
  try {
    DelaunayPositioning(
        {sample({0, 0}, {}, 0, 1), sample({0.5, 0.5}, {}, 0, 2), sample({1, 1}, {}, 0, 3)},
        "line.txt");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("line.txt: the ball positions of all 3 samples are on one"),
        std::string::npos)
        << e.what();
  }
  try {
    DelaunayPositioning({sample({0, 0}, {}, 0, 4), sample({1, 0}, {}, 0, 7),
                         sample({1.0005, 0}, {}, 0, 9), sample({0, 1}, {}, 0, 12)},
                        "dup.txt");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.txt:9: duplicate ball position"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("first at line 7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DelaunayPositioning({sample({0, 0}, {}, 0, 1), sample({1, 0}, {}, 0, 2),
                                    sample({0, NAN}, {}, 0, 3)}),
               ConfigError);
}

TEST(DelaunayPositioning, CopiesShareAndQueriesAreThreadSafe) {
  const DelaunayPositioning original(staged_triangle());
  const DelaunayPositioning copy = original;
  std::vector<Pose> a(2000), b(2000);
  auto run = [&](std::vector<Pose>& out) {
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = copy.query({0.0002 * static_cast<double>(i), 0.1});
  };
  std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
  t1.join();
  t2.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(original.query({0.1, 0.1}), copy.query({0.1, 0.1}));
}

}  // namespace
}  // namespace vsss

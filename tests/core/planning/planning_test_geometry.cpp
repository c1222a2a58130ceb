#include "planning_test_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vsss::testing_planning {
namespace {

constexpr double kSampleStepM = 0.0002;

std::string text(Vec2 p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len_sq = d.dot(d);
  const double t = len_sq > 0.0 ? std::clamp((p - a).dot(d) / len_sq, 0.0, 1.0) : 0.0;
  return (p - (a + d * t)).norm();
}

}  // namespace

::testing::AssertionResult point_is_free(const FieldGeometry& field, const PlanningProblem& problem,
                                         Vec2 p) {
  if (!field.contains(p, problem.clearance_m - kToleranceM)) {
    return ::testing::AssertionFailure() << text(p) << " is outside the field's free region";
  }
  for (const CircleObstacle& c : problem.circles) {
    if ((p - c.centre_m).norm() < c.radius_m + problem.clearance_m - kToleranceM) {
      return ::testing::AssertionFailure()
             << text(p) << " is inside the disc at " << text(c.centre_m);
    }
  }
  for (const BoxObstacle& b : problem.boxes) {
    const double g = problem.clearance_m - kToleranceM;
    if (p.x > b.min_m.x - g && p.x < b.max_m.x + g && p.y > b.min_m.y - g && p.y < b.max_m.y + g) {
      return ::testing::AssertionFailure() << text(p) << " is inside the box at " << text(b.min_m);
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult segment_is_free(const FieldGeometry& field,
                                           const PlanningProblem& problem, Vec2 a, Vec2 b) {
  // Discs exactly; walls, corners and boxes by dense samples (every 0.2 mm).
  for (const CircleObstacle& c : problem.circles) {
    const double d = point_segment_distance(c.centre_m, a, b);
    if (d < c.radius_m + problem.clearance_m - kToleranceM) {
      return ::testing::AssertionFailure()
             << "segment " << text(a) << " -> " << text(b) << " passes " << d
             << " m from the disc at " << text(c.centre_m);
    }
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(distance(a, b) / kSampleStepM)));
  for (int k = 0; k <= steps; ++k) {
    const Vec2 p = a + (b - a) * (static_cast<double>(k) / steps);
    const auto free = point_is_free(field, problem, p);
    if (!free) {
      return ::testing::AssertionFailure()
             << "segment " << text(a) << " -> " << text(b) << ": " << free.message();
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult path_is_free(const FieldGeometry& field, const PlanningProblem& problem,
                                        const std::vector<Vec2>& path) {
  if (path.empty()) return ::testing::AssertionFailure() << "empty path";
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto free = segment_is_free(field, problem, path[i], path[i + 1]);
    if (!free) return ::testing::AssertionFailure() << "segment " << i << ": " << free.message();
  }
  return point_is_free(field, problem, path.front());
}

}  // namespace vsss::testing_planning

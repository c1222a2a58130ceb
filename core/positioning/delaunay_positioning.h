// Delaunay-triangulation positioning (Akiyama & Noda 2007, "Multi-agent positioning mechanism in
// the dynamic environment", RoboCup 2007, pp. 377-384): user-calibrated samples map ball
// positions to robot poses; the ball positions are Delaunay-triangulated and a query blends the
// poses at the corners of the triangle holding the ball, with barycentric weights. The source
// design uses it for the assistant's "optimal place" and for the main's "Wait for Ball to leave
// Ally Goalie Area". CGAL stays inside delaunay_positioning.cpp.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/geometry/pose.h"
#include "core/positioning/positioning_sample.h"

namespace vsss {

// Immutable after construction: every const member is safe to call from several threads, and
// copies share the triangulation. A moved-from object may only be assigned to or destroyed.
class DelaunayPositioning {
 public:
  // Reads a sample file (docs/positioning-format.md). Throws ConfigError "path:line: what".
  static DelaunayPositioning load(const std::string& path,
                                  const FieldGeometry& field = FieldGeometry::division_b());
  // The same from text; `origin` names it in messages (and stands for the path).
  static DelaunayPositioning parse(const std::string& text, const std::string& origin,
                                   const FieldGeometry& field = FieldGeometry::division_b());

  // Triangulates the ball positions, inserted in vector order (deterministic). Throws
  // ConfigError "origin:line: what" on a non-finite value or a ball position within 1 mm of an
  // earlier one, and "origin: what" when fewer than 3 samples are not all on one line.
  // Samples marked `mirrored` (the `mirror y` directive) switch on the mirror: then the others
  // must be a top half (y >= 0) with samples on y = 0 at its smallest and largest x, only they
  // are triangulated, and a ball below the axis gets the mirror image of the answer above it,
  // so the two halves agree exactly whatever diagonals the Delaunay ties pick.
  explicit DelaunayPositioning(std::vector<PositioningSample> samples,
                               const std::string& origin = "positioning samples");

  // Where a ball position falls: up to three samples and their weights (>= 0, sum 1). Unused
  // slots repeat sample[0] with weight 0, so sum(weight[i] * pose[sample[i]]) always holds.
  struct Location {
    std::array<int, 3> sample{};     // indices into samples()
    std::array<double, 3> weight{};  // barycentric, from signed areas
    bool inside_hull = true;         // false: the nearest sample, weight 1
  };

  Location locate(Vec2 ball_m) const;
  // The blend: position = sum w_i p_i; heading = atan2(sum w_i sin h_i, sum w_i cos h_i). At a
  // sample's ball position (and outside the hull) the sample's pose, bit for bit.
  Pose query(Vec2 ball_m) const;

  // Samples in insertion order (the file's, then the mirrored copies).
  const std::vector<PositioningSample>& samples() const;
  // Finite Delaunay faces as sample indices (with the mirror: the top half's and their mirror
  // images), counter-clockwise, each starting at its smallest index, sorted: the same for the
  // same samples, for drawing and for tests.
  std::vector<std::array<int, 3>> triangles() const;
  // The text parsed (empty when built from a vector): the match log stores the configuration a
  // team ran with.
  const std::string& source_text() const;

 private:
  struct Impl;
  DelaunayPositioning(std::vector<PositioningSample> samples, const std::string& origin,
                      std::string source_text);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace vsss

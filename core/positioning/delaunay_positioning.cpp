// The one translation unit that sees CGAL (it costs 5 to 7 s and 650 MB to compile, and its
// target alone gets -frounding-math).
#include "core/positioning/delaunay_positioning.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "core/config_error.h"
#include "core/geometry/angle.h"
#include "core/positioning/positioning_file.h"
#include "core/positioning/positioning_text.h"

namespace vsss {

namespace {

// Exact predicates: the walk and the on-edge / on-vertex answers never err, whatever the
// rounding; the weights themselves are plain double arithmetic on the sample values.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;  // sample index
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using CgalPoint = Kernel::Point_2;

// Closer ball positions make slivers whose blend swings on millimetres: a typing mistake.
constexpr double kDuplicateDistance_m = 0.001;
// A triangle whose doubled area is below this share of its longest edge squared is a sliver:
// far above the rounding of the cross products (about 1e-16 of it), far below any triangle of
// samples placed by hand.
constexpr double kSliverRatio = 1e-12;

using positioning_detail::number_text;
using positioning_detail::point_text;

std::string where(const std::string& origin, const PositioningSample& s) {
  return origin + ":" + std::to_string(s.line) + ": ";
}

}  // namespace

struct DelaunayPositioning::Impl {
  std::vector<PositioningSample> samples;
  std::vector<Vec2> heading_unit;  // (cos, sin) of each sample's heading, for the blend
  // `mirror y`: only the top half (y >= 0) is triangulated and a query below the axis is the
  // mirror image of the one above it. Adding the mirrored samples to one triangulation would
  // not do: a calibration grid is full of cocircular cells whose diagonal CGAL breaks by point
  // order, which no mirror preserves (measured: 5 cm apart between the halves).
  bool mirror_y = false;
  std::vector<int> mirror_of;  // with mirror_y: each sample's mirror image (itself on the axis)
  std::string source_text;
  Delaunay triangulation;
  std::vector<std::array<int, 3>> triangles;
};

namespace {

// With `mirror y`: pairs every sample with its mirror image, checking that the samples are a
// top half (y >= 0) plus its exact mirror. Returns the pairing.
std::vector<int> pair_mirrored_samples(const std::vector<PositioningSample>& samples,
                                       const std::string& origin) {
  std::vector<int> mirror_of(samples.size(), -1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    if (!s.mirrored) {
      if (s.ball_m.y < 0.0)
        throw ConfigError(where(origin, s) + "ball y " + number_text(s.ball_m.y) +
                          " < 0 with 'mirror y': calibrate the top half (y >= 0), the bottom "
                          "half is its mirror image");
      if (s.ball_m.y == 0.0) {
        // Its own mirror image: a pose off the axis would jump across it.
        if (s.robot.position_m.y != 0.0 ||
            (s.robot.heading_rad != 0.0 && s.robot.heading_rad != std::numbers::pi))
          throw ConfigError(where(origin, s) +
                            "with 'mirror y' a ball on y = 0 needs its robot on y = 0, heading 0 "
                            "or 180 degrees: the pose must be its own mirror image");
        mirror_of[i] = static_cast<int>(i);
      }
      continue;
    }
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const auto& o = samples[j];
      if (o.mirrored || o.ball_m.y == 0.0 || mirror_of[j] >= 0) continue;
      const Pose m{{o.robot.position_m.x, -o.robot.position_m.y},
                   wrap_angle_rad(-o.robot.heading_rad)};
      if (s.ball_m == Vec2{o.ball_m.x, -o.ball_m.y} && s.robot == m) {
        mirror_of[i] = static_cast<int>(j);
        mirror_of[j] = static_cast<int>(i);
        break;
      }
    }
    if (mirror_of[i] < 0)
      throw ConfigError(where(origin, s) + "a sample marked mirrored mirrors no other sample");
  }
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (mirror_of[i] < 0)
      throw ConfigError(where(origin, samples[i]) + "the sample's mirror image is missing");
  return mirror_of;
}

}  // namespace

DelaunayPositioning::DelaunayPositioning(std::vector<PositioningSample> samples,
                                         const std::string& origin)
    : DelaunayPositioning(std::move(samples), origin, std::string()) {}

DelaunayPositioning::DelaunayPositioning(std::vector<PositioningSample> samples,
                                         const std::string& origin, std::string source_text) {
  auto impl = std::make_shared<Impl>();
  for (auto& s : samples) {
    if (!s.ball_m.is_finite() || !s.robot.position_m.is_finite() ||
        !std::isfinite(s.robot.heading_rad))
      throw ConfigError(where(origin, s) + "a sample value is not finite");
    s.robot.heading_rad = wrap_angle_rad(s.robot.heading_rad);
  }
  // Duplicates through a grid of cells as wide as the duplicate distance: a sample meets only
  // the samples of its own and the 8 neighbouring cells: 100k samples check in n log n, not n^2.
  // The first duplicate in file order is reported, with the earliest sample it repeats.
  const auto cell_of = [](double v) {
    return static_cast<std::int64_t>(std::floor(std::clamp(v / kDuplicateDistance_m, -1e15, 1e15)));
  };
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> cells;
  const auto key = [](std::int64_t cx, std::int64_t cy) { return std::make_pair(cx, cy); };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::int64_t cx = cell_of(samples[i].ball_m.x), cy = cell_of(samples[i].ball_m.y);
    std::size_t first = samples.size();
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto c = cells.find(key(cx + dx, cy + dy));
        if (c == cells.end()) continue;
        for (const std::size_t j : c->second)
          if (j < first && distance(samples[i].ball_m, samples[j].ball_m) < kDuplicateDistance_m)
            first = j;
      }
    if (first < samples.size()) {
      const auto& s = samples[i];
      throw ConfigError(where(origin, s) + "duplicate ball position " + point_text(s.ball_m) +
                        (s.mirrored ? " (the copy made by 'mirror y')" : "") + ", first at line " +
                        std::to_string(samples[first].line) +
                        (samples[first].mirrored ? " (mirrored)" : "") + " " +
                        point_text(samples[first].ball_m));
    }
    cells[key(cx, cy)].push_back(i);
  }
  if (samples.size() < 3)
    throw ConfigError(origin + ": " + std::to_string(samples.size()) +
                      " samples; at least 3 with ball positions not all on one line are needed");

  impl->mirror_y = std::any_of(samples.begin(), samples.end(),
                               [](const PositioningSample& s) { return s.mirrored; });
  if (impl->mirror_y) {
    impl->mirror_of = pair_mirrored_samples(samples, origin);
    // The top half's hull must reach the axis along the whole length, or a ball just below or
    // above it would fall outside: true when its leftmost and rightmost samples are on it.
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
    for (const auto& s : samples) {
      if (s.mirrored) continue;
      min_x = std::min(min_x, s.ball_m.x);
      max_x = std::max(max_x, s.ball_m.x);
    }
    bool min_on_axis = false, max_on_axis = false;
    for (const auto& s : samples) {
      if (s.mirrored || s.ball_m.y != 0.0) continue;
      min_on_axis = min_on_axis || s.ball_m.x == min_x;
      max_on_axis = max_on_axis || s.ball_m.x == max_x;
    }
    if (!min_on_axis || !max_on_axis)
      throw ConfigError(origin +
                        ": with 'mirror y' the leftmost and the rightmost samples (ball x " +
                        number_text(min_x) + " and " + number_text(max_x) +
                        ") must include one on y = 0, so that the top half reaches the axis");
  }

  // One by one in the given order: the range insert would spatially sort, and with cocircular
  // samples (any grid) the order picks the diagonals.
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].mirrored) continue;
    const auto v = impl->triangulation.insert(CgalPoint(samples[i].ball_m.x, samples[i].ball_m.y));
    v->info() = static_cast<int>(i);
  }
  if (impl->triangulation.dimension() < 2)
    throw ConfigError(origin + ": the ball positions of all " +
                      std::to_string(impl->triangulation.number_of_vertices()) +
                      (impl->mirror_y ? " samples of the top half" : " samples") +
                      " are on one line; at least 3 not on one line are needed");

  auto add_triangle = [&](std::array<int, 3> t) {
    // A rotation keeps the counter-clockwise order.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    impl->triangles.push_back(t);
  };
  for (auto f = impl->triangulation.finite_faces_begin();
       f != impl->triangulation.finite_faces_end(); ++f) {
    const std::array<int, 3> t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    add_triangle(t);
    // A mirror image turns clockwise: swapping two corners turns it back.
    if (impl->mirror_y)
      add_triangle({impl->mirror_of[t[0]], impl->mirror_of[t[2]], impl->mirror_of[t[1]]});
  }
  std::sort(impl->triangles.begin(), impl->triangles.end());

  impl->heading_unit.reserve(samples.size());
  for (const auto& s : samples)
    impl->heading_unit.push_back(Vec2::from_polar(1.0, s.robot.heading_rad));
  impl->samples = std::move(samples);
  impl->source_text = std::move(source_text);
  impl_ = std::move(impl);
}

DelaunayPositioning DelaunayPositioning::parse(const std::string& text, const std::string& origin,
                                               const FieldGeometry& field) {
  return DelaunayPositioning(parse_positioning_samples(text, origin, field), origin, text);
}

DelaunayPositioning DelaunayPositioning::load(const std::string& path, const FieldGeometry& field) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the positioning file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path, field);
}

DelaunayPositioning::Location DelaunayPositioning::locate(Vec2 ball_m) const {
  const Impl& impl = *impl_;
  const Delaunay& dt = impl.triangulation;
  const bool fold = impl.mirror_y && ball_m.y < 0.0;
  if (fold) ball_m.y = -ball_m.y;
  // Below the axis with `mirror y`: the top half's answer, on the mirror images of its samples.
  auto mirrored = [&](int i) { return fold ? impl.mirror_of[i] : i; };
  const CgalPoint q(ball_m.x, ball_m.y);
  Delaunay::Locate_type lt;
  int li = 0;
  // No hint: a stored "last face" would be mutable state shared between threads and would
  // make the answer on an edge depend on the previous query.
  Delaunay::Face_handle f = dt.locate(q, lt, li);

  Location loc;
  switch (lt) {
    case Delaunay::VERTEX: {
      const int i = mirrored(f->vertex(li)->info());
      loc.sample = {i, i, i};
      loc.weight = {1.0, 0.0, 0.0};
      return loc;
    }
    case Delaunay::EDGE:
      // On a hull edge the walk may stop in the infinite face; the finite one is across.
      if (dt.is_infinite(f)) f = f->neighbor(li);
      break;
    case Delaunay::FACE: break;
    case Delaunay::OUTSIDE_CONVEX_HULL:
    case Delaunay::OUTSIDE_AFFINE_HULL: {
      const int i = mirrored(dt.nearest_vertex(q, f)->info());
      loc.sample = {i, i, i};
      loc.weight = {1.0, 0.0, 0.0};
      loc.inside_hull = false;
      return loc;
    }
  }

  std::array<Vec2, 3> p;
  for (int k = 0; k < 3; ++k) {
    loc.sample[k] = f->vertex(k)->info();
    p[k] = impl.samples[loc.sample[k]].ball_m;
  }
  // Each weight is the signed area of the sub-triangle opposite its corner over the whole.
  const double area2 = (p[1] - p[0]).cross(p[2] - p[0]);
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Vec2 a = p[(k + 1) % 3] - ball_m, b = p[(k + 2) % 3] - ball_m;
    // Exact predicates said "inside"; a rounding-negative area means a zero weight.
    loc.weight[k] = std::max(0.0, a.cross(b) / area2);
    sum += loc.weight[k];
  }
  // A sliver: a sample a hair's breadth off the line through two others (2e-24 m off it, found
  // by fuzz/positioning_file_fuzzer) makes a triangle whose area is below the rounding of the
  // products it is computed from, so the weights' signs and sum mean nothing (all three zero,
  // or infinite: a NaN pose). The ball is then on the triangle's longest edge, to within that
  // rounding: interpolate along that edge instead.
  double longest2 = 0.0;
  int from = 0;
  for (int k = 0; k < 3; ++k) {
    const double l2 = (p[(k + 1) % 3] - p[k]).squared_norm();
    if (l2 > longest2) longest2 = l2, from = k;
  }
  if (!(sum > 0.0) || !std::isfinite(sum) || !(std::abs(area2) > kSliverRatio * longest2)) {
    const int to = (from + 1) % 3;
    const Vec2 edge = p[to] - p[from];
    const double t = std::clamp((ball_m - p[from]).dot(edge) / longest2, 0.0, 1.0);
    loc.weight = {0.0, 0.0, 0.0};
    loc.weight[from] = 1.0 - t;
    loc.weight[to] = t;
    sum = 1.0;
  }
  for (double& w : loc.weight) w /= sum;
  for (int& i : loc.sample) i = mirrored(i);
  return loc;
}

Pose DelaunayPositioning::query(Vec2 ball_m) const {
  const Location loc = locate(ball_m);
  const auto& samples = impl_->samples;
  if (loc.weight[0] == 1.0) return samples[loc.sample[0]].robot;
  Vec2 position_m, heading;
  for (int k = 0; k < 3; ++k) {
    position_m += samples[loc.sample[k]].robot.position_m * loc.weight[k];
    heading += impl_->heading_unit[loc.sample[k]] * loc.weight[k];
  }
  // Headings that cancel out (a calibration mistake: neighbours facing opposite ways) leave no
  // direction; the heaviest corner's heading is the least surprising answer.
  if (heading.squared_norm() < 1e-18) {
    const auto k = std::max_element(loc.weight.begin(), loc.weight.end()) - loc.weight.begin();
    return {position_m, samples[loc.sample[k]].robot.heading_rad};
  }
  return {position_m, heading.angle_rad()};
}

const std::vector<PositioningSample>& DelaunayPositioning::samples() const {
  return impl_->samples;
}

std::vector<std::array<int, 3>> DelaunayPositioning::triangles() const {
  return impl_->triangles;
}

const std::string& DelaunayPositioning::source_text() const {
  return impl_->source_text;
}

}  // namespace vsss

#include "core/planning/free_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace vsss::planning_detail {
namespace {

// Candidates for the nearest free point are placed this far beyond each boundary, so that
// rounding never leaves one a hair inside the obstacle it was pushed out of.
constexpr double kProjectionMarginM = 1e-6;

// A line n . p = c with |n| = 1.
struct Line {
  Vec2 n;
  double c = 0.0;
};
struct Circle {
  Vec2 centre_m;
  double radius_m = 0.0;
};

template <typename F>
void line_line(const Line& a, const Line& b, F&& emit) {
  const double det = a.n.cross(b.n);
  if (std::abs(det) < 1e-12) return;
  emit(Vec2{(a.c * b.n.y - b.c * a.n.y) / det, (a.n.x * b.c - b.n.x * a.c) / det});
}

template <typename F>
void line_circle(const Line& l, const Circle& c, F&& emit) {
  const double offset = l.n.dot(c.centre_m) - l.c;  // signed distance of the centre
  const double h2 = c.radius_m * c.radius_m - offset * offset;
  if (h2 < 0.0) return;
  const Vec2 foot = c.centre_m - l.n * offset;
  const Vec2 along = l.n.perpendicular() * std::sqrt(h2);
  emit(foot + along);
  emit(foot - along);
}

template <typename F>
void circle_circle(const Circle& a, const Circle& b, F&& emit) {
  const Vec2 d = b.centre_m - a.centre_m;
  const double dist = d.norm();
  if (dist < 1e-12 || dist > a.radius_m + b.radius_m || dist < std::abs(a.radius_m - b.radius_m)) {
    return;
  }
  const double along =
      (dist * dist + a.radius_m * a.radius_m - b.radius_m * b.radius_m) / (2.0 * dist);
  const double h = std::sqrt(std::max(0.0, a.radius_m * a.radius_m - along * along));
  const Vec2 u = d / dist;
  const Vec2 mid = a.centre_m + u * along;
  emit(mid + u.perpendicular() * h);
  emit(mid - u.perpendicular() * h);
}

// Slab test of the segment a + t d, t in [0, 1], against the open box (lo, hi): true when the
// parameter intervals inside both slabs overlap over a positive length, which is when the
// segment passes through the interior. `t_enter` receives where it does.
bool enters_open_box(Vec2 a, Vec2 d, Vec2 lo, Vec2 hi, double* t_enter = nullptr) {
  double t0 = 0.0, t1 = 1.0;
  const double origin[2] = {a.x, a.y}, dir[2] = {d.x, d.y};
  const double low[2] = {lo.x, lo.y}, high[2] = {hi.x, hi.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (dir[axis] == 0.0) {
      if (!(low[axis] < origin[axis] && origin[axis] < high[axis])) return false;
    } else {
      double ta = (low[axis] - origin[axis]) / dir[axis];
      double tb = (high[axis] - origin[axis]) / dir[axis];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (!(t0 < t1)) return false;
    }
  }
  if (t_enter != nullptr) *t_enter = t0;
  return true;
}

}  // namespace

void FreeSpace::reset(const FieldGeometry& field, const PlanningProblem& problem) {
  field_ = field;
  clearance_m_ = problem.clearance_m;
  discs_.clear();
  for (const CircleObstacle& c : problem.circles) {
    const double r = c.radius_m + clearance_m_;
    if (r > 0.0) discs_.push_back({c.centre_m, r, r * r});
  }
  rects_.clear();
  for (const BoxObstacle& b : problem.boxes) {
    const Vec2 grow{clearance_m_, clearance_m_};
    rects_.push_back({Vec2{std::min(b.min_m.x, b.max_m.x), std::min(b.min_m.y, b.max_m.y)} - grow,
                      Vec2{std::max(b.min_m.x, b.max_m.x), std::max(b.min_m.y, b.max_m.y)} + grow});
  }
}

bool FreeSpace::is_free(Vec2 p) const {
  if (!field_.contains(p, clearance_m_)) return false;
  for (const Disc& d : discs_) {
    if ((p - d.centre_m).squared_norm() < d.radius_sq_m2) return false;
  }
  for (const Rect& r : rects_) {
    if (r.lo_m.x < p.x && p.x < r.hi_m.x && r.lo_m.y < p.y && p.y < r.hi_m.y) return false;
  }
  return true;
}

bool FreeSpace::segment_is_free(Vec2 a, Vec2 b) const {
  // One canonical direction, so that a tree edge checked from either end gets the same answer
  // to the last bit.
  if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
  if (!field_.contains(a, clearance_m_) || !field_.contains(b, clearance_m_)) return false;
  const Vec2 d = b - a;
  const double len_sq = d.squared_norm();
  for (const Disc& disc : discs_) {
    // The segment's point closest to the centre; an endpoint is taken as it is, so that it is
    // judged exactly as is_free() judges it.
    const double t = len_sq > 0.0 ? (disc.centre_m - a).dot(d) / len_sq : 0.0;
    const Vec2 closest = t <= 0.0 ? a : (t >= 1.0 ? b : a + d * t);
    if ((disc.centre_m - closest).squared_norm() < disc.radius_sq_m2) return false;
  }
  for (const Rect& r : rects_) {
    if (enters_open_box(a, d, r.lo_m, r.hi_m)) return false;
  }
  return true;
}

double FreeSpace::first_blocked_fraction(Vec2 a, Vec2 b) const {
  if (!is_free(a)) return 0.0;
  const Vec2 d = b - a;
  double t_hit = 1.0;
  // Field: the half-planes +-x <= hx, +-y <= hy, +-x +-y <= limit of FieldGeometry::contains.
  const double hx = field_.half_length_m() - clearance_m_;
  const double hy = field_.half_width_m() - clearance_m_;
  const double limit = field_.half_length_m() + field_.half_width_m() - field_.corner_triangle_m -
                       clearance_m_ * std::numbers::sqrt2;
  const auto half_plane = [&](Vec2 n, double c) {
    const double along = n.dot(d);
    if (along > 0.0) t_hit = std::min(t_hit, std::max(0.0, (c - n.dot(a)) / along));
  };
  half_plane({1, 0}, hx);
  half_plane({-1, 0}, hx);
  half_plane({0, 1}, hy);
  half_plane({0, -1}, hy);
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) half_plane({sx, sy}, limit);
  }
  for (const Disc& disc : discs_) {
    const Vec2 f = a - disc.centre_m;
    const double qa = d.squared_norm(), qb = 2.0 * f.dot(d),
                 qc = f.squared_norm() - disc.radius_sq_m2;
    const double disc_sq = qb * qb - 4.0 * qa * qc;
    if (qa <= 0.0 || disc_sq <= 0.0) continue;
    const double t = (-qb - std::sqrt(disc_sq)) / (2.0 * qa);
    if (t >= 0.0) t_hit = std::min(t_hit, t);
  }
  for (const Rect& r : rects_) {
    double t_enter = 1.0;
    if (enters_open_box(a, d, r.lo_m, r.hi_m, &t_enter)) t_hit = std::min(t_hit, t_enter);
  }
  return t_hit;
}

std::optional<Vec2> FreeSpace::nearest_free(Vec2 p) const {
  if (is_free(p)) return p;
  // Every boundary of free space, pushed kProjectionMarginM into it.
  std::vector<Line> lines;
  std::vector<Circle> circles;
  const double hx = field_.half_length_m() - clearance_m_ - kProjectionMarginM;
  const double hy = field_.half_width_m() - clearance_m_ - kProjectionMarginM;
  const double diagonal = (field_.half_length_m() + field_.half_width_m() -
                           field_.corner_triangle_m - clearance_m_ * std::numbers::sqrt2) /
                              std::numbers::sqrt2 -
                          kProjectionMarginM;
  lines.push_back({{1, 0}, hx});
  lines.push_back({{-1, 0}, hx});
  lines.push_back({{0, 1}, hy});
  lines.push_back({{0, -1}, hy});
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      lines.push_back({Vec2{sx, sy} / std::numbers::sqrt2, diagonal});
    }
  }
  for (const Rect& r : rects_) {
    lines.push_back({{1, 0}, r.lo_m.x - kProjectionMarginM});
    lines.push_back({{1, 0}, r.hi_m.x + kProjectionMarginM});
    lines.push_back({{0, 1}, r.lo_m.y - kProjectionMarginM});
    lines.push_back({{0, 1}, r.hi_m.y + kProjectionMarginM});
  }
  for (const Disc& d : discs_) circles.push_back({d.centre_m, d.radius_m + kProjectionMarginM});

  double best_sq = std::numeric_limits<double>::infinity();
  std::optional<Vec2> best;
  const auto consider = [&](Vec2 q) {
    const double dist_sq = (q - p).squared_norm();
    if (dist_sq < best_sq && is_free(q)) {
      best_sq = dist_sq;
      best = q;
    }
  };

  // Projections onto one boundary each. On a circle both the near and the far radial point are
  // critical points of the distance, so both are tried.
  for (const Line& l : lines) consider(p - l.n * (l.n.dot(p) - l.c));
  for (const Circle& c : circles) {
    const Vec2 away = p - c.centre_m;
    if (away.squared_norm() > 1e-24) {
      const Vec2 u = away.normalized();
      consider(c.centre_m + u * c.radius_m);
      consider(c.centre_m - u * c.radius_m);
    } else {
      for (int k = 0; k < 8; ++k) {
        consider(c.centre_m + Vec2::from_polar(c.radius_m, k * (std::numbers::pi / 4.0)));
      }
    }
  }

  // Crossings of two boundaries: only pairs that both pass within the best distance so far can
  // hold a nearer candidate, which keeps this cheap when a projection already succeeded.
  const double best_dist = std::sqrt(best_sq);
  std::vector<double> line_dist(lines.size()), circle_dist(circles.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    line_dist[i] = std::abs(lines[i].n.dot(p) - lines[i].c);
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    circle_dist[i] = std::abs((p - circles[i].centre_m).norm() - circles[i].radius_m);
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (line_dist[i] > best_dist) continue;
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      if (line_dist[j] <= best_dist) line_line(lines[i], lines[j], consider);
    }
    for (std::size_t j = 0; j < circles.size(); ++j) {
      if (circle_dist[j] <= best_dist) line_circle(lines[i], circles[j], consider);
    }
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    if (circle_dist[i] > best_dist) continue;
    for (std::size_t j = i + 1; j < circles.size(); ++j) {
      if (circle_dist[j] <= best_dist) circle_circle(circles[i], circles[j], consider);
    }
  }
  return best;
}

Vec2 FreeSpace::reach_min_m() const {
  return {-field_.half_length_m() + clearance_m_, -field_.half_width_m() + clearance_m_};
}

Vec2 FreeSpace::reach_max_m() const {
  return {field_.half_length_m() - clearance_m_, field_.half_width_m() - clearance_m_};
}

}  // namespace vsss::planning_detail

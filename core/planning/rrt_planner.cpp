// The one translation unit of the project that includes OMPL (it takes 2 s and 310 MB to
// compile). Everything OMPL would otherwise decide by chance or by history is replaced here:
//  - samples come from SeededSampler, reseeded for every call (OMPL's own RNGs, seeded from a
//    global generator, decide nothing: RRT's goal bias is done by the sampler too);
//  - nearest neighbours come from GridNearestNeighbors, exact with ties to the oldest vertex and
//    listed in insertion order, so that paths and exported trees do not depend on GNAT's
//    randomly chosen pivots;
//  - validity is FreeSpace's exact geometry, the same for states, motions and projections.
#include "core/planning/rrt_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "core/config_error.h"
#include "core/planning/free_space.h"
#include "core/planning/splitmix64.h"

namespace vsss {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using planning_detail::FreeSpace;
using planning_detail::SplitMix64;
using R2State = ob::RealVectorStateSpace::StateType;

// Grid cells of the nearest-neighbour index: about one vertex per cell once a tree is big enough
// for the grid to pay (a 1.5 x 1.3 m field is 30 x 26 cells).
constexpr double kGridCellM = 0.05;
// Below this many vertices a plain scan over packed coordinates beats walking grid rings.
constexpr std::size_t kLinearScanMaxVertices = 48;
// RRT's goal region must be open: OMPL tests distance < threshold.
constexpr double kMinGoalToleranceM = 1e-9;

Vec2 position_of(const ob::State* s) {
  const double* v = s->as<R2State>()->values;
  return {v[0], v[1]};
}

void set_position(ob::State* s, Vec2 p) {
  double* v = s->as<R2State>()->values;
  v[0] = p.x;
  v[1] = p.y;
}

// Exact Euclidean nearest neighbour over a tree's vertices. Deterministic by construction: ties
// go to the vertex added first, and list() gives insertion order, whereas OMPL's default (GNAT)
// picks its pivots with an RNG seeded from the global generator. `MotionPtr` is a planner's
// Motion*, whose `state` is an R^2 state.
template <typename MotionPtr>
class GridNearestNeighbors final : public ompl::NearestNeighbors<MotionPtr> {
 public:
  GridNearestNeighbors(Vec2 min_m, Vec2 max_m, double cell_m)
      : min_m_(min_m), cell_m_(cell_m), inv_cell_(1.0 / cell_m) {
    nx_ = std::max(1, static_cast<int>(std::ceil((max_m.x - min_m.x) * inv_cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((max_m.y - min_m.y) * inv_cell_)));
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  }

  using ompl::NearestNeighbors<MotionPtr>::add;

  bool reportsSortedResults() const override { return true; }

  void clear() override {
    clear_cells();
    data_.clear();
    points_.clear();
  }

  void add(const MotionPtr& motion) override {
    const auto index = static_cast<std::uint32_t>(data_.size());
    const Vec2 p = position_of(motion->state);
    data_.push_back(motion);
    points_.push_back(p);
    // The cells are filled only once the tree outgrows the linear scan: most calls never do.
    if (grid_filled_) {
      insert_in_cell(index, p);
    } else if (data_.size() > kLinearScanMaxVertices) {
      fill_cells();
    }
  }

  bool remove(const MotionPtr& motion) override {
    const auto it = std::find(data_.begin(), data_.end(), motion);
    if (it == data_.end()) return false;
    const auto index = static_cast<std::size_t>(it - data_.begin());
    data_.erase(it);
    points_.erase(points_.begin() + static_cast<std::ptrdiff_t>(index));
    // Indices after the removed one shift: rebuild the cells (no planner used here removes).
    clear_cells();
    if (data_.size() > kLinearScanMaxVertices) fill_cells();
    return true;
  }

  MotionPtr nearest(const MotionPtr& query) const override {
    if (data_.empty()) return nullptr;
    const Vec2 q = position_of(query->state);
    std::uint32_t best = 0;
    double best_sq = std::numeric_limits<double>::infinity();
    const auto visit = [&](std::uint32_t i) {
      const double d_sq = (points_[i] - q).squared_norm();
      if (d_sq < best_sq || (d_sq == best_sq && i < best)) {
        best_sq = d_sq;
        best = i;
      }
    };
    if (!grid_filled_) {
      for (std::uint32_t i = 0; i < points_.size(); ++i) visit(i);
      return data_[best];
    }
    const int cx = cell_x(q.x), cy = cell_y(q.y);
    const auto visit_cell = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return;
      for (const std::uint32_t i : cells_[static_cast<std::size_t>(y) * nx_ + x]) visit(i);
    };
    for (int r = 0;; ++r) {
      if (r == 0) {
        visit_cell(cx, cy);
      } else {
        for (int x = cx - r; x <= cx + r; ++x) {
          visit_cell(x, cy - r);
          visit_cell(x, cy + r);
        }
        for (int y = cy - r + 1; y <= cy + r - 1; ++y) {
          visit_cell(cx - r, y);
          visit_cell(cx + r, y);
        }
      }
      // Every vertex not seen yet lies outside the block of rings 0..r: stop once the best is
      // strictly nearer than the block's nearest open side (1 nm slack for the rounding of the
      // cell edges), so that a tie with an unseen older vertex cannot be missed.
      double bound = std::numeric_limits<double>::infinity();
      if (cx - r > 0) bound = std::min(bound, q.x - (min_m_.x + (cx - r) * cell_m_));
      if (cx + r < nx_ - 1) bound = std::min(bound, min_m_.x + (cx + r + 1) * cell_m_ - q.x);
      if (cy - r > 0) bound = std::min(bound, q.y - (min_m_.y + (cy - r) * cell_m_));
      if (cy + r < ny_ - 1) bound = std::min(bound, min_m_.y + (cy + r + 1) * cell_m_ - q.y);
      if (bound == std::numeric_limits<double>::infinity()) break;  // the block is the grid
      bound -= 1e-9;
      if (bound > 0.0 && best_sq < bound * bound) break;
    }
    return data_[best];
  }

  void nearestK(const MotionPtr& query, std::size_t k, std::vector<MotionPtr>& out) const override {
    auto ranked = ranked_by_distance(query);
    if (ranked.size() > k) ranked.resize(k);
    out.clear();
    for (const auto& [d_sq, i] : ranked) out.push_back(data_[i]);
  }

  void nearestR(const MotionPtr& query, double radius, std::vector<MotionPtr>& out) const override {
    out.clear();
    for (const auto& [d_sq, i] : ranked_by_distance(query)) {
      if (d_sq > radius * radius) break;
      out.push_back(data_[i]);
    }
  }

  std::size_t size() const override { return data_.size(); }
  void list(std::vector<MotionPtr>& out) const override { out = data_; }
  const std::vector<MotionPtr>& items() const { return data_; }

 private:
  int cell_x(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - min_m_.x) * inv_cell_)), 0, nx_ - 1);
  }
  int cell_y(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - min_m_.y) * inv_cell_)), 0, ny_ - 1);
  }
  void clear_cells() {
    for (const std::uint32_t c : used_cells_) cells_[c].clear();
    used_cells_.clear();
    grid_filled_ = false;
  }
  void fill_cells() {
    for (std::size_t i = 0; i < points_.size(); ++i) {
      insert_in_cell(static_cast<std::uint32_t>(i), points_[i]);
    }
    grid_filled_ = true;
  }
  void insert_in_cell(std::uint32_t index, Vec2 p) {
    const auto c = static_cast<std::uint32_t>(cell_y(p.y) * nx_ + cell_x(p.x));
    if (cells_[c].empty()) used_cells_.push_back(c);
    cells_[c].push_back(index);
  }
  std::vector<std::pair<double, std::uint32_t>> ranked_by_distance(const MotionPtr& query) const {
    const Vec2 q = position_of(query->state);
    std::vector<std::pair<double, std::uint32_t>> ranked;
    ranked.reserve(points_.size());
    for (std::uint32_t i = 0; i < points_.size(); ++i) {
      ranked.emplace_back((points_[i] - q).squared_norm(), i);
    }
    std::sort(ranked.begin(), ranked.end());
    return ranked;
  }

  Vec2 min_m_;
  double cell_m_;
  double inv_cell_;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<MotionPtr> data_;  // insertion order
  std::vector<Vec2> points_;     // data_[i]'s position, packed for the scans
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> used_cells_;  // so that clear() touches only what it filled
  bool grid_filled_ = false;
};

// The path from a tree's root to its vertex nearest `goal` (the oldest one on a tie), for a call
// that ran out of iterations.
template <typename Motion>
std::vector<Vec2> path_to_vertex_nearest(const std::vector<Motion*>& motions, Vec2 goal) {
  const Motion* best = nullptr;
  double best_sq = std::numeric_limits<double>::infinity();
  for (const Motion* m : motions) {
    const double d_sq = (position_of(m->state) - goal).squared_norm();
    if (d_sq < best_sq) {
      best_sq = d_sq;
      best = m;
    }
  }
  std::vector<Vec2> path;
  for (const Motion* m = best; m != nullptr; m = m->parent) path.push_back(position_of(m->state));
  std::reverse(path.begin(), path.end());
  return path;
}

// Uniform samples over the reachable rectangle from the call's own generator; with probability
// `goal_bias` the goal itself (RRT's goal bias, moved here so that RRT's unseeded rng_ decides
// nothing). Counts its draws: the planners draw exactly one sample per iteration, so the count
// is the number of iterations actually run.
class SeededSampler final : public ob::StateSampler {
 public:
  explicit SeededSampler(const ob::StateSpace* space) : ob::StateSampler(space) {}

  void reseed(std::uint64_t seed, Vec2 min_m, Vec2 max_m, Vec2 goal_m, double goal_bias) {
    random_.seed(seed);
    min_m_ = min_m;
    max_m_ = max_m;
    goal_m_ = goal_m;
    goal_bias_ = goal_bias;
    draws_ = 0;
  }
  int draws() const { return draws_; }

  void sampleUniform(ob::State* state) override {
    ++draws_;
    if (goal_bias_ > 0.0 && random_.uniform01() < goal_bias_) {
      set_position(state, goal_m_);
      return;
    }
    const double x = min_m_.x + (max_m_.x - min_m_.x) * random_.uniform01();
    const double y = min_m_.y + (max_m_.y - min_m_.y) * random_.uniform01();
    set_position(state, {x, y});
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const Vec2 c = position_of(near);
    const double x0 = std::max(min_m_.x, c.x - distance), x1 = std::min(max_m_.x, c.x + distance);
    const double y0 = std::max(min_m_.y, c.y - distance), y1 = std::min(max_m_.y, c.y + distance);
    const double x = x0 + (x1 - x0) * random_.uniform01();
    const double y = y0 + (y1 - y0) * random_.uniform01();
    set_position(state, {x, y});
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    // Box-Muller from the same generator; 1 - u keeps the logarithm finite.
    const double u1 = 1.0 - random_.uniform01(), u2 = random_.uniform01();
    const double r = std_dev * std::sqrt(-2.0 * std::log(u1));
    const Vec2 c = position_of(mean);
    const double angle = 2.0 * std::numbers::pi * u2;
    set_position(state, {std::clamp(c.x + r * std::cos(angle), min_m_.x, max_m_.x),
                         std::clamp(c.y + r * std::sin(angle), min_m_.y, max_m_.y)});
  }

 private:
  SplitMix64 random_;
  Vec2 min_m_;
  Vec2 max_m_;
  Vec2 goal_m_;
  double goal_bias_ = 0.0;
  int draws_ = 0;
};

class FreeSpaceValidityChecker final : public ob::StateValidityChecker {
 public:
  FreeSpaceValidityChecker(const ob::SpaceInformationPtr& si, const FreeSpace* free_space)
      : ob::StateValidityChecker(si), free_space_(free_space) {}
  bool isValid(const ob::State* state) const override {
    return free_space_->is_free(position_of(state));
  }

 private:
  const FreeSpace* free_space_;
};

// Exact segment tests instead of OMPL's discrete checking at a resolution: cheaper for a handful
// of discs, and a thin obstacle can never slip between two checked states.
class SegmentMotionValidator final : public ob::MotionValidator {
 public:
  SegmentMotionValidator(const ob::SpaceInformationPtr& si, const FreeSpace* free_space)
      : ob::MotionValidator(si), free_space_(free_space) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (free_space_->segment_is_free(position_of(s1), position_of(s2))) {
      ++valid_;
      return true;
    }
    ++invalid_;
    return false;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const Vec2 a = position_of(s1), b = position_of(s2);
    if (free_space_->segment_is_free(a, b)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    // Back off a micrometre from where the segment enters an obstacle.
    const double length_m = distance(a, b);
    double t = free_space_->first_blocked_fraction(a, b);
    if (length_m > 0.0) t = std::max(0.0, t - 1e-6 / length_m);
    if (last_valid.first != nullptr) set_position(last_valid.first, a + (b - a) * t);
    last_valid.second = t;
    return false;
  }

 private:
  const FreeSpace* free_space_;
};

// The planners with their trees replaced by GridNearestNeighbors, which also gives this module
// the tree sizes and the vertices without building a PlannerData.
class DeterministicRrt final : public og::RRT {
 public:
  DeterministicRrt(const ob::SpaceInformationPtr& si, Vec2 min_m, Vec2 max_m) : og::RRT(si) {
    tree_ = std::make_shared<GridNearestNeighbors<Motion*>>(min_m, max_m, kGridCellM);
    nn_ = tree_;
    setGoalBias(0.0);  // done by SeededSampler
  }
  int vertex_count() const { return static_cast<int>(tree_->size()); }
  int edge_count() const { return std::max(0, vertex_count() - 1); }
  std::vector<Vec2> path_to_vertex_nearest_goal(Vec2 goal) const {
    return path_to_vertex_nearest(tree_->items(), goal);
  }

 private:
  std::shared_ptr<GridNearestNeighbors<Motion*>> tree_;
};

class DeterministicRrtConnect final : public og::RRTConnect {
 public:
  DeterministicRrtConnect(const ob::SpaceInformationPtr& si, Vec2 min_m, Vec2 max_m)
      : og::RRTConnect(si) {
    start_tree_ = std::make_shared<GridNearestNeighbors<Motion*>>(min_m, max_m, kGridCellM);
    goal_tree_ = std::make_shared<GridNearestNeighbors<Motion*>>(min_m, max_m, kGridCellM);
    tStart_ = start_tree_;
    tGoal_ = goal_tree_;
  }
  int vertex_count() const { return static_cast<int>(start_tree_->size() + goal_tree_->size()); }
  // One edge per non-root vertex, plus the edge joining the trees once they met (as
  // RRTConnect::getPlannerData exports them).
  int edge_count(bool solved) const {
    const int roots = (start_tree_->size() > 0 ? 1 : 0) + (goal_tree_->size() > 0 ? 1 : 0);
    return vertex_count() - roots + (solved ? 1 : 0);
  }
  // Only the start tree: the robot cannot drive along the goal tree's branches from where it is.
  std::vector<Vec2> path_to_vertex_nearest_goal(Vec2 goal) const {
    return path_to_vertex_nearest(start_tree_->items(), goal);
  }

 private:
  std::shared_ptr<GridNearestNeighbors<Motion*>> start_tree_;
  std::shared_ptr<GridNearestNeighbors<Motion*>> goal_tree_;
};

// Greedy line-of-sight shortcut: from each kept vertex jump to the farthest later vertex it sees.
// Consecutive vertices always see each other (tree edges), so the walk ends at the goal.
std::vector<Vec2> shortcut(const FreeSpace& free_space, const std::vector<Vec2>& path) {
  if (path.size() <= 2) return path;
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !free_space.segment_is_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

void check_settings(const PlannerSettings& s) {
  if (s.max_iterations < 0) throw ConfigError("planner settings: max_iterations must be >= 0");
  if (!(s.range_m > 0.0) || !std::isfinite(s.range_m)) {
    throw ConfigError("planner settings: range_m must be a positive number of metres");
  }
  if (!(s.goal_bias >= 0.0 && s.goal_bias <= 1.0)) {
    throw ConfigError("planner settings: goal_bias must be in [0, 1]");
  }
  if (!(s.goal_tolerance_m >= 0.0) || !std::isfinite(s.goal_tolerance_m)) {
    throw ConfigError("planner settings: goal_tolerance_m must be >= 0 metres");
  }
}

}  // namespace

struct RrtPlanner::Impl {
  Impl(const FieldGeometry& field_geometry, PlannerSettings planner_settings)
      : field(field_geometry), settings(planner_settings) {
    // Several lines per solve otherwise, costing about 0.025 ms even to /dev/null.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Vec2 min_m{-field.half_length_m(), -field.half_width_m()};
    const Vec2 max_m{field.half_length_m(), field.half_width_m()};
    space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, min_m.x);
    bounds.setHigh(0, max_m.x);
    bounds.setLow(1, min_m.y);
    bounds.setHigh(1, max_m.y);
    space->setBounds(bounds);
    // The planners allocate a sampler in every solve after clear(): hand them always this one,
    // reseeded per call.
    sampler = std::make_shared<SeededSampler>(space.get());
    space->setStateSamplerAllocator([s = sampler](const ob::StateSpace*) { return s; });

    simple_setup = std::make_unique<og::SimpleSetup>(space);
    const ob::SpaceInformationPtr& si = simple_setup->getSpaceInformation();
    si->setStateValidityChecker(std::make_shared<FreeSpaceValidityChecker>(si, &free_space));
    si->setMotionValidator(std::make_shared<SegmentMotionValidator>(si, &free_space));
    if (settings.algorithm == PlannerSettings::Algorithm::Rrt) {
      rrt = std::make_shared<DeterministicRrt>(si, min_m, max_m);
      rrt->setRange(settings.range_m);
      simple_setup->setPlanner(rrt);
    } else {
      rrt_connect = std::make_shared<DeterministicRrtConnect>(si, min_m, max_m);
      rrt_connect->setRange(settings.range_m);
      simple_setup->setPlanner(rrt_connect);
    }
    goal = std::make_shared<ob::GoalState>(si);
    goal->setThreshold(std::max(settings.goal_tolerance_m, kMinGoalToleranceM));
    start_state = si->allocState();
    goal_state = si->allocState();
    set_position(start_state, {});
    set_position(goal_state, {});
    goal->setState(goal_state);
    simple_setup->getProblemDefinition()->addStartState(start_state);
    simple_setup->getProblemDefinition()->setGoal(goal);
    simple_setup->setup();
  }

  ~Impl() {
    const ob::SpaceInformationPtr& si = simple_setup->getSpaceInformation();
    si->freeState(start_state);
    si->freeState(goal_state);
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Grows the tree(s) from out.start_used_m to out.goal_used_m; fills iterations, solved, path_m
  // (before the shortcut) and the tree.
  void grow(bool want_tree, RrtCall& out) {
    const bool use_rrt = rrt != nullptr;
    simple_setup->clear();  // frees the last call's trees; the sampler is handed out again
    set_position(start_state, out.start_used_m);
    set_position(goal_state, out.goal_used_m);
    const ob::ProblemDefinitionPtr& pdef = simple_setup->getProblemDefinition();
    pdef->clearStartStates();
    pdef->addStartState(start_state);
    goal->setState(goal_state);
    sampler->reseed(out.seed, free_space.reach_min_m(), free_space.reach_max_m(), out.goal_used_m,
                    use_rrt ? settings.goal_bias : 0.0);

    ob::IterationTerminationCondition cap(static_cast<unsigned int>(settings.max_iterations));
    const ob::PlannerStatus status = simple_setup->solve(cap);
    out.iterations = sampler->draws();
    out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;

    if (out.solved) {
      const auto& states = pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
      out.path_m.reserve(states.size() + 1);
      for (const ob::State* s : states) out.path_m.push_back(position_of(s));
      // RRT stops within the goal tolerance; finish the path at the goal itself.
      if (out.path_m.back() != out.goal_used_m) {
        if (free_space.segment_is_free(out.path_m.back(), out.goal_used_m)) {
          out.path_m.push_back(out.goal_used_m);
        } else {
          out.solved = false;
        }
      }
    }
    if (!out.solved) {
      out.path_m = use_rrt ? rrt->path_to_vertex_nearest_goal(out.goal_used_m)
                           : rrt_connect->path_to_vertex_nearest_goal(out.goal_used_m);
    }

    if (want_tree) {
      ob::PlannerData data(simple_setup->getSpaceInformation());
      simple_setup->getPlanner()->getPlannerData(data);
      const unsigned int n = data.numVertices();
      out.tree_vertex_m.reserve(n);
      std::vector<unsigned int> targets;
      for (unsigned int i = 0; i < n; ++i) {
        out.tree_vertex_m.push_back(position_of(data.getVertex(i).getState()));
      }
      for (unsigned int i = 0; i < n; ++i) {
        data.getEdges(i, targets);
        for (const unsigned int t : targets) {
          out.tree_edge.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(t)});
        }
      }
      out.tree_vertices = static_cast<std::int32_t>(out.tree_vertex_m.size());
      out.tree_edges = static_cast<std::int32_t>(out.tree_edge.size());
    } else {
      out.tree_vertices = use_rrt ? rrt->vertex_count() : rrt_connect->vertex_count();
      out.tree_edges = use_rrt ? rrt->edge_count() : rrt_connect->edge_count(out.solved);
    }
  }

  FieldGeometry field;
  PlannerSettings settings;
  FreeSpace free_space;  // the current call's; the checkers below point at it
  std::shared_ptr<ob::RealVectorStateSpace> space;
  std::shared_ptr<SeededSampler> sampler;
  std::unique_ptr<og::SimpleSetup> simple_setup;
  std::shared_ptr<DeterministicRrt> rrt;  // exactly one of rrt, rrt_connect is set
  std::shared_ptr<DeterministicRrtConnect> rrt_connect;
  std::shared_ptr<ob::GoalState> goal;
  ob::State* start_state = nullptr;
  ob::State* goal_state = nullptr;
};

RrtPlanner::RrtPlanner(const FieldGeometry& field, PlannerSettings settings) {
  check_settings(settings);
  impl_ = std::make_unique<Impl>(field, settings);
}

RrtPlanner::~RrtPlanner() = default;
RrtPlanner::RrtPlanner(RrtPlanner&&) noexcept = default;
RrtPlanner& RrtPlanner::operator=(RrtPlanner&&) noexcept = default;

const PlannerSettings& RrtPlanner::settings() const {
  return impl_->settings;
}

void RrtPlanner::plan(const PlanningProblem& problem, std::uint64_t seed, bool want_tree,
                      RrtCall& out) {
  Impl& m = *impl_;
  out.start_m = problem.start_m;
  out.goal_m = problem.goal_m;
  out.start_used_m = problem.start_m;
  out.goal_used_m = problem.goal_m;
  out.seed = seed;
  out.max_iterations = m.settings.max_iterations;
  out.iterations = 0;
  out.solved = false;
  out.path_m.clear();
  out.tree_vertices = 0;
  out.tree_edges = 0;
  out.tree_vertex_m.clear();
  out.tree_edge.clear();
  if (!problem.start_m.is_finite() || !problem.goal_m.is_finite() ||
      !(problem.clearance_m >= 0.0) || !std::isfinite(problem.clearance_m)) {
    return;  // nothing sensible to plan: the caller holds the robot
  }

  // Validate and project before solving: an invalid goal would burn the whole budget.
  m.free_space.reset(m.field, problem);
  const std::optional<Vec2> start = m.free_space.nearest_free(problem.start_m);
  const std::optional<Vec2> goal = m.free_space.nearest_free(problem.goal_m);
  if (start) out.start_used_m = *start;
  if (goal) out.goal_used_m = *goal;
  if (!start || !goal) {
    out.path_m = {out.start_used_m};
    return;
  }
  // The common case: nothing in the way, no sampling, the budget kept for the others.
  if (m.free_space.segment_is_free(out.start_used_m, out.goal_used_m)) {
    out.path_m = {out.start_used_m, out.goal_used_m};
    out.solved = true;
    return;
  }
  if (m.settings.max_iterations == 0) {
    out.path_m = {out.start_used_m};
    return;
  }
  m.grow(want_tree, out);
  if (m.settings.shortcut) out.path_m = shortcut(m.free_space, out.path_m);
}

}  // namespace vsss

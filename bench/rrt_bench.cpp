// RRT planning calls as the behaviours make them: the common direct call, a detour around five
// robots, the same with the tree exported for drawing, an unreachable goal that runs to the
// cap, and the six calls a team may make in one frame. Besides Google Benchmark's mean, each
// benchmark reports the per-call median, p99 and max over every call it ran (each with its own
// seed, as in a match), which is what the 0.5 ms team-tick p99 budget is about.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/planning/planning.h"
#include "tests/support/planning_problems.h"

namespace vsss {
namespace {

using Algorithm = PlannerSettings::Algorithm;
using testing_planning::enclosed_goal;
using testing_planning::five_robot_detour;

PlannerSettings settings_for(Algorithm a) {
  PlannerSettings s;
  s.algorithm = a;
  return s;
}

// Robots are 0.075 m squares: a 0.05 m disc each, and the planning robot's 0.04 m clearance.
PlanningProblem detour_five_robots() {
  PlanningProblem p;
  p.start_m = {-0.55, -0.05};
  p.goal_m = {0.50, 0.08};
  // Two robots on the straight line, three elsewhere on the field.
  p.circles = {{{-0.25, 0.0}, 0.05},
               {{0.20, 0.06}, 0.05},
               {{0.0, -0.30}, 0.05},
               {{0.10, 0.35}, 0.05},
               {{-0.40, 0.30}, 0.05}};
  return p;
}

PlanningProblem direct_five_robots() {
  PlanningProblem p = detour_five_robots();
  p.start_m = {-0.55, -0.15};
  p.goal_m = {0.50, -0.10};
  return p;
}

struct CallStats {
  std::vector<double> us;
  double iterations = 0.0;
  double solved = 0.0;
  double vertices = 0.0;
};

void report(benchmark::State& state, CallStats& stats) {
  if (stats.us.empty()) return;
  std::sort(stats.us.begin(), stats.us.end());
  const auto n = stats.us.size();
  state.counters["median_us"] = stats.us[n / 2];
  state.counters["p99_us"] = stats.us[std::min(n - 1, n * 99 / 100)];
  state.counters["max_us"] = stats.us.back();
  state.counters["iterations"] = stats.iterations / static_cast<double>(n);
  state.counters["solved"] = stats.solved / static_cast<double>(n);
  state.counters["vertices"] = stats.vertices / static_cast<double>(n);
}

void plan_one_problem(benchmark::State& state, Algorithm algorithm, PlanningProblem problem,
                      bool want_tree) {
  RrtPlanner planner(FieldGeometry{}, settings_for(algorithm));
  CallStats stats;
  std::int64_t frame = 0;
  for (auto _ : state) {
    RrtCall call;  // a fresh record per call, as the trace keeps them
    const std::uint64_t seed = rrt_seed(1, frame++, 0, 0);
    const auto t0 = std::chrono::steady_clock::now();
    planner.plan(problem, seed, want_tree, call);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(call.path_m.data());
    stats.us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    stats.iterations += call.iterations;
    stats.solved += call.solved ? 1.0 : 0.0;
    stats.vertices += call.tree_vertices;
  }
  report(state, stats);
}

// One frame of a team: three robots, two calls each, most of them direct, two detours.
void plan_team_frame(benchmark::State& state) {
  RrtPlanner planner(FieldGeometry{}, PlannerSettings{});
  const PlanningProblem problems[] = {detour_five_robots(), direct_five_robots(),
                                      five_robot_detour(),  direct_five_robots(),
                                      direct_five_robots(), direct_five_robots()};
  CallStats stats;
  std::int64_t frame = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 6; ++k) {
      RrtCall call;
      planner.plan(problems[k], rrt_seed(1, frame, k / 2, k % 2), false, call);
      benchmark::DoNotOptimize(call.path_m.data());
      stats.iterations += call.iterations;
      stats.solved += call.solved ? 1.0 / 6.0 : 0.0;
    }
    const auto t1 = std::chrono::steady_clock::now();
    ++frame;
    stats.us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  report(state, stats);
}

BENCHMARK_CAPTURE(plan_one_problem, rrt_connect_direct, Algorithm::RrtConnect, direct_five_robots(),
                  false);
BENCHMARK_CAPTURE(plan_one_problem, rrt_connect_detour_5_robots, Algorithm::RrtConnect,
                  detour_five_robots(), false);
BENCHMARK_CAPTURE(plan_one_problem, rrt_detour_5_robots, Algorithm::Rrt, detour_five_robots(),
                  false);
BENCHMARK_CAPTURE(plan_one_problem, rrt_connect_wall_of_3_robots, Algorithm::RrtConnect,
                  five_robot_detour(), false);
BENCHMARK_CAPTURE(plan_one_problem, rrt_wall_of_3_robots, Algorithm::Rrt, five_robot_detour(),
                  false);
BENCHMARK_CAPTURE(plan_one_problem, rrt_connect_detour_5_robots_with_tree, Algorithm::RrtConnect,
                  detour_five_robots(), true);
BENCHMARK_CAPTURE(plan_one_problem, rrt_connect_unreachable_1500_iterations, Algorithm::RrtConnect,
                  enclosed_goal(), false);
BENCHMARK_CAPTURE(plan_one_problem, rrt_unreachable_1500_iterations, Algorithm::Rrt,
                  enclosed_goal(), false);
BENCHMARK(plan_team_frame);

}  // namespace
}  // namespace vsss

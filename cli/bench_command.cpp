// `vsss bench`: ticks the whole team over varied game situations and prints the timing of the
// team tick and of each part against the 10 ms budget.
#include <fmt/core.h>

#include <map>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/clock/match_timing.h"
#include "core/team/team.h"
#include "core/trace/timing_summary.h"
#include "core/world/synthetic_frames.h"
#include "platform/tsc_clock.h"

namespace vsss::cli {

namespace {
struct BenchOptions {
  int frames = 5000;
  std::uint64_t seed = 1;
  std::string config = "config";
  bool json = false;
};
}  // namespace

void add_bench_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the team's tick over varied game situations");
  cmd->add_option("--frames", o->frames, "Situations to tick (at least 2000)")
      ->check(CLI::Range(2000, 10000000));
  cmd->add_option("--seed", o->seed, "Seed of the situations and of the planner")
      ->check(seed_value());
  cmd->add_option("--config", o->config, "Team configuration directory");
  cmd->add_flag("--json", o->json, "One JSON object instead of a table");
  cmd->callback([o, &run] {
    run = [o] {
      auto config = std::make_shared<const TeamConfig>(load_team_config(o->config));
      TscClock clock;
      Team team(config, {TeamColor::Yellow, false, o->seed, false}, clock);
      SyntheticFrames frames(o->seed, config->field);
      RefereeCommand game_on;
      game_on.foul = Foul::GameOn;
      std::map<std::string, std::vector<double>> us;  // part -> durations
      int worst_iterations = 0, cap = config->planning.max_iterations;
      std::int64_t rrt_calls = 0;
      for (int i = 0; i < o->frames; ++i) {
        const TickTrace& t = team.tick(frames.next(), game_on);
        us["team_tick"].push_back(t.total_ns / 1e3);
        us["world"].push_back(t.world_ns / 1e3);
        us["coach"].push_back(t.coach_ns / 1e3);
        for (const RobotTrace& r : t.robots) {
          if (!r.present) continue;
          us[std::string("tree_") + to_string(r.role)].push_back(r.tree_ns / 1e3);
          us["control"].push_back(r.control_ns / 1e3);
          for (const RrtCall& c : r.rrt_calls) {
            us["rrt_call"].push_back(c.duration_ns / 1e3);
            worst_iterations = std::max(worst_iterations, c.iterations);
            ++rrt_calls;
          }
        }
      }
      nlohmann::ordered_json j;
      j["frames"] = o->frames;
      j["budget_us"] = kTickBudgetUs;
      for (const char* part : {"team_tick", "world", "coach", "tree_goalkeeper", "tree_main",
                               "tree_assistant", "control", "rrt_call"}) {
        const TimingSummary s = summarise(us[part]);
        j[part] = {
            {"count", s.count}, {"median_us", s.median}, {"p99_us", s.p99}, {"max_us", s.max}};
      }
      j["rrt_calls"] = rrt_calls;
      j["rrt_worst_iterations"] = worst_iterations;
      j["rrt_iteration_cap"] = cap;
      if (o->json) {
        fmt::print("{}\n", j.dump());
        return 0;
      }
      fmt::print("{} situations, budget {:g} us per team tick\n", o->frames, kTickBudgetUs);
      fmt::print("{:<16} {:>8} {:>10} {:>10} {:>10}\n", "part", "count", "median_us", "p99_us",
                 "max_us");
      for (const auto& [part, v] : j.items()) {
        if (!v.is_object()) continue;
        fmt::print("{:<16} {:>8} {:>10.2f} {:>10.2f} {:>10.2f}\n", part,
                   v["count"].get<std::size_t>(), v["median_us"].get<double>(),
                   v["p99_us"].get<double>(), v["max_us"].get<double>());
      }
      fmt::print("RRT calls {}: worst {} iterations (cap {})\n", rrt_calls, worst_iterations, cap);
      return 0;
    };
  });
}

}  // namespace vsss::cli

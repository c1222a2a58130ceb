// `vsss batch plan|run|status|slurm` (docs/batch.md); `batch merge` draws, so it runs in
// vsss-report (cli/batch_merge_command.cpp). Each match is played by cli/simulation.h, the code
// `vsss simulate` plays with.
#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "batch/batch.h"
#include "cli/commands.h"
#include "cli/option_values.h"
#include "cli/simulation.h"
#include "core/clock/match_timing.h"
#include "platform/staged_output_file.h"
#include "sim/physics_jitter.h"

namespace vsss::cli {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------- plan

struct PlanOptions {
  std::string out;
  bool force = false;
  std::string seeds = "1-10";
  double duration_s = 600.0;
  std::string yellow = TeamKind::strategy().name();
  // The opponent the league plays like (docs/baselines.md), unless told otherwise.
  std::vector<std::string> blue{TeamKind::of(TeamKind::Id::Univector).name()};
  std::string yellow_config = "config", blue_config = "config";
  std::vector<std::string> sets;
  bool swap_sides = false;
  std::string noise, physics;
  std::optional<double> physics_jitter;
  bool no_side_swap = false;
};

// The options every match of the plan takes, as `vsss simulate` reads them.
std::vector<std::string> match_options(const PlanOptions& o) {
  std::vector<std::string> a{"--duration", fmt::format("{}", o.duration_s)};
  if (!o.noise.empty()) a.insert(a.end(), {"--noise", o.noise});
  if (!o.physics.empty()) a.insert(a.end(), {"--physics", o.physics});
  if (o.physics_jitter)
    a.insert(a.end(), {"--physics-jitter", fmt::format("{}", *o.physics_jitter)});
  if (o.no_side_swap) a.push_back("--no-side-swap");
  return a;
}

// A match's options checked as `vsss simulate` checks its command line, configurations loaded.
void check_match(const std::vector<std::string>& args) {
  std::vector<std::string> a = args;
  a.insert(a.end(), {"--out", "checked-only.vsslog"});
  match_settings(parse_simulate_options(a));
}

int run_plan(const PlanOptions& o) {
  batch::PlanRequest r;
  std::tie(r.first_seed, r.last_seed) = batch::parse_seed_range(o.seeds);
  r.subject = o.yellow;
  r.opponents = o.blue;
  r.subject_config = o.yellow_config;
  r.opponent_config = o.blue_config;
  r.sets = o.sets;
  r.swap_sides = o.swap_sides;
  r.match_options = match_options(o);
  const batch::PlanContents contents = batch::make_plan(r);
  const batch::BatchPlan& p = contents.plan;
  const auto written = batch::write_plan(contents, o.out, o.force, check_match);
  const std::size_t configurations =
      std::count_if(p.configurations.begin(), p.configurations.end(),
                    [](const batch::PlanConfiguration& c) { return c.id != "opponent"; });
  fmt::print(
      "{}: {} matches: {} seeds x {} opponent(s) x {} configuration(s){}{}\n", o.out,
      p.matches.size(), p.last_seed - p.first_seed + 1, p.opponents.size(), configurations,
      p.swap_sides ? " x 2 colours" : "",
      written == batch::PlanWritten::Unchanged ? " (the plan there already; unchanged)" : "");
  fmt::print(
      "play them: vsss batch run {0} --tasks 0-{1}   (or with GNU parallel, Slurm: "
      "docs/batch.md)\n",
      batch::shell_words({o.out}), p.matches.size() - 1);
  return 0;
}

void add_plan(CLI::App& batch, Runner& run) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* c = batch.add_subcommand(
      "plan", "Write a plan: every match of seeds x opponents x swept values (x colours)");
  c->add_option("--out", o->out, "Batch directory to create (plan.json, plan.tsv, configs/)")
      ->required();
  add_force_flag(*c, o->force, "another plan in --out (when it holds no match results)");
  c->add_option("--seeds", o->seeds, "Match seeds A-B (inclusive) or one seed (default 1-10)");
  c->add_option("--duration", o->duration_s, "Match length in seconds (default 600)")
      ->check(finite_in(kCameraPeriodS, kMaxMatchS, "s"));
  c->add_option("--yellow", o->yellow, "The team under test: " + TeamKind::names());
  c->add_option("--blue", o->blue,
                "Its opponents, comma-separated (default univector): " + TeamKind::names())
      ->delimiter(',');
  c->add_option("--yellow-config", o->yellow_config,
                "Configuration directory of the team under test (copied into the plan)");
  c->add_option("--blue-config", o->blue_config,
                "Configuration directory of a vsss opponent (copied into the plan)");
  c->add_option("--set", o->sets,
                "key=v1,v2,...: sweep a strategy.json key of the team under test (repeatable; "
                "every combination is a configuration)");
  c->add_flag("--swap-sides", o->swap_sides,
              "Play every pairing twice, the team under test once yellow and once blue");
  c->add_option("--noise", o->noise, "Vision noise of every match (as vsss simulate --noise)");
  c->add_option("--physics", o->physics, "Physics profile of every match (as vsss simulate)");
  c->add_option("--physics-jitter", o->physics_jitter,
                "Per-match physics variation (as vsss simulate)")
      ->check(finite_in(0.0, sim::PhysicsJitter::kMaxScale, ""));
  c->add_flag("--no-side-swap", o->no_side_swap,
              "Every half on the first half's ends (as vsss simulate)");
  c->callback([o, &run] { run = [o] { return run_plan(*o); }; });
}

// ----------------------------------------------------------------------------------------- run

struct RunOptions {
  std::string dir;
  std::string task, tasks;
  bool from_env = false;
  std::int64_t per_task = 1;
};

std::string play_match(const std::vector<std::string>& args, const std::string& log_path,
                       const std::string& log_name) {
  std::vector<std::string> a = args;
  a.insert(a.end(), {"--out", log_path, "--json"});
  return result_json(simulate(parse_simulate_options(a)), log_name).dump() + "\n";
}

// "2-1" from a summary, or "" when it cannot be read.
std::string score_of(const std::string& dir, std::int64_t id) {
  std::ifstream in(batch::match_files(dir, id).summary);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return fmt::format("{}-{}", j.at("score").at("yellow").get<int>(),
                       j.at("score").at("blue").get<int>());
  } catch (const std::exception&) {
    return "";
  }
}

// Throws unless every configuration file is the one planned.
void check_configurations(const batch::BatchPlan& plan, const std::string& dir) {
  const std::vector<std::string> changed = batch::changed_configuration_files(plan, dir);
  if (changed.empty()) return;
  std::string text;
  for (const std::string& c : changed) text += "\n  " + c;
  throw std::runtime_error(fmt::format(
      "{}: the configurations are not the ones planned, so its matches would not be the plan's; "
      "plan again into a new directory:{}",
      dir, text));
}

int run_run(const RunOptions& o) {
  const batch::BatchPlan plan = batch::read_plan(o.dir);
  check_configurations(plan, o.dir);
  const auto matches = static_cast<std::int64_t>(plan.matches.size());
  batch::TaskRange range;
  if (o.from_env) {
    const std::int64_t index = batch::array_task_index(std::getenv(batch::kArrayTaskVariable));
    const auto r = batch::array_task_range(index, o.per_task, matches);
    if (!r) {
      fmt::print("array task {}: no match (the plan has {} matches, {} a task)\n", index, matches,
                 o.per_task);
      return 0;
    }
    range = *r;
  } else {
    const std::string option = o.task.empty() ? "--tasks" : "--task";
    range = batch::parse_task_range(o.task.empty() ? o.tasks : o.task, option);
    if (!o.task.empty() && range.first != range.last)
      throw std::runtime_error("--task " + o.task + ": one match id (--tasks A-B for a range)");
    batch::check_in_plan(range, matches, option);
  }
  int failed = 0;
  for (std::int64_t k = range.first; k <= range.last; ++k) {
    const batch::PlannedMatch& m = plan.matches[static_cast<std::size_t>(k)];
    const batch::TaskResult r = batch::run_task(o.dir, m, play_match);
    switch (r.outcome) {
      case batch::TaskResult::Outcome::Skipped:
        fmt::print("match {}: complete already, skipped\n", k);
        break;
      case batch::TaskResult::Outcome::Played:
        fmt::print("match {}: played in {:.1f} s, {} (yellow-blue){}\n", k, r.wall_s,
                   score_of(o.dir, k), r.detail.empty() ? "" : "; it " + r.detail);
        break;
      case batch::TaskResult::Outcome::Failed:
        ++failed;
        fmt::print("match {}: FAILED ({}); its stderr is in {}\n", k, r.detail,
                   batch::match_files(o.dir, k).failed);
        break;
    }
    std::fflush(stdout);
  }
  // 1, not 2: the command line was good; a scheduler marks the task failed, `status` says why.
  return failed ? 1 : 0;
}

void add_run(CLI::App& batch, Runner& run) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* c = batch.add_subcommand(
      "run", "Play matches of a plan (skipping complete ones) into DIR/matches");
  c->add_option("dir", o->dir, "Batch directory (vsss batch plan --out)")->required();
  auto* one = c->add_option("--task", o->task, "The match id K to play");
  auto* many = c->add_option("--tasks", o->tasks, "The match ids A-B to play, one after another");
  auto* env = c->add_flag("--task-from-env", o->from_env,
                          std::string("The matches of Slurm array task ") +
                              batch::kArrayTaskVariable + " (with --matches-per-task)");
  one->excludes(many)->excludes(env);
  many->excludes(env);
  c->add_option("--matches-per-task", o->per_task,
                "With --task-from-env: array task T plays matches T*M to T*M+M-1 (default 1)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}));
  c->callback([o, c, &run] {
    if (o->task.empty() && o->tasks.empty() && !o->from_env)
      throw CLI::RequiredError("batch run: one of --task, --tasks, --task-from-env");
    if (!o->from_env && c->count("--matches-per-task"))
      throw CLI::ValidationError("--matches-per-task", "only with --task-from-env");
    run = [o] { return run_run(*o); };
  });
}

// -------------------------------------------------------------------------------------- status

struct StatusOptions {
  std::string dir;
  bool json = false;
  unsigned threads = 0;
};

// "3, 5-9, 12": ids as ranges.
std::string id_ranges(const std::vector<std::int64_t>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") +
           (j == i ? fmt::format("{}", ids[i]) : fmt::format("{}-{}", ids[i], ids[j]));
    i = j + 1;
  }
  return out;
}

int run_status(const StatusOptions& o) {
  const batch::BatchPlan plan = batch::read_plan(o.dir);
  const batch::BatchStatus s = batch::batch_status(o.dir, plan, o.threads);
  using batch::MatchStatus;
  const bool complete = s.count(MatchStatus::Done) == static_cast<std::int64_t>(s.matches.size());
  if (o.json) {
    nlohmann::ordered_json j;
    j["matches"] = s.matches.size();
    for (MatchStatus st :
         {MatchStatus::Done, MatchStatus::Missing, MatchStatus::Failed, MatchStatus::Damaged})
      j[batch::to_string(st)] = s.count(st);
    j["problems"] = nlohmann::ordered_json::array();
    for (const batch::MatchState& m : s.matches) {
      if (m.status == MatchStatus::Done && m.attempts.empty()) continue;
      nlohmann::ordered_json e{
          {"id", m.id}, {"status", batch::to_string(m.status)}, {"detail", m.detail}};
      if (m.status == MatchStatus::Failed) e["stderr"] = m.failure;
      if (!m.attempts.empty()) e["attempt_files"] = m.attempts;
      j["problems"].push_back(e);
    }
    fmt::print("{}\n", j.dump());
    return complete ? 0 : 1;
  }
  fmt::print("{}: {} matches: {} done, {} missing, {} failed, {} damaged\n", o.dir,
             s.matches.size(), s.count(MatchStatus::Done), s.count(MatchStatus::Missing),
             s.count(MatchStatus::Failed), s.count(MatchStatus::Damaged));
  std::vector<std::int64_t> missing;
  for (const batch::MatchState& m : s.matches)
    if (m.status == MatchStatus::Missing) missing.push_back(m.id);
  if (!missing.empty()) fmt::print("missing: {}\n", id_ranges(missing));
  for (const batch::MatchState& m : s.matches) {
    if (m.status == MatchStatus::Missing && !m.detail.empty())
      fmt::print("  {}: {}\n", m.id, m.detail);
    if (m.status == MatchStatus::Damaged)
      fmt::print("damaged: {}: {} (batch run plays it again)\n", m.id, m.detail);
    if (m.status == MatchStatus::Failed) {
      fmt::print("failed: {}: {}\n", m.id, m.detail);
      const std::string rest = m.failure.substr(std::min(m.failure.size(), m.detail.size() + 1));
      std::istringstream lines(rest);
      for (std::string line; std::getline(lines, line);) fmt::print("  | {}\n", line);
    }
  }
  if (!complete)
    fmt::print("play what is not complete: vsss batch run {} --tasks 0-{}\n",
               batch::shell_words({o.dir}), s.matches.size() - 1);
  return complete ? 0 : 1;
}

void add_status(CLI::App& batch, Runner& run) {
  auto o = std::make_shared<StatusOptions>();
  CLI::App* c = batch.add_subcommand(
      "status", "Which matches are done, missing, failed (with their stderr) or damaged");
  c->add_option("dir", o->dir, "Batch directory")->required();
  c->add_flag("--json", o->json, "Print one JSON object");
  c->add_option("--threads", o->threads, "Threads checking matches (default: one per core)")
      ->check(CLI::Range(0u, 256u));
  c->callback([o, &run] { run = [o] { return run_status(*o); }; });
}

// --------------------------------------------------------------------------------------- slurm

struct SlurmCommandOptions {
  std::string dir;
  std::optional<std::string> partition, time;
  std::optional<std::int64_t> max_parallel, per_task;
  bool force = false;
};

std::string own_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's own path: " + ec.message());
  return self.string();
}

int run_slurm(const SlurmCommandOptions& o) {
  const batch::BatchPlan plan = batch::read_plan(o.dir);
  batch::SlurmOptions s;
  s.program = own_path();
  s.batch_dir = fs::absolute(o.dir).lexically_normal().string();
  if (s.batch_dir.size() > 1 && s.batch_dir.back() == '/') s.batch_dir.pop_back();
  s.matches = static_cast<std::int64_t>(plan.matches.size());
  s.partition = o.partition;
  s.time = o.time;
  s.max_parallel = o.max_parallel;
  s.per_task = o.per_task.value_or(batch::default_matches_per_task(s.matches));
  batch::check_slurm_options(s);
  const std::string text = batch::slurm_script(s);
  const std::string path = (fs::path(o.dir) / batch::kSlurmScript).string();
  std::ifstream existing(path);
  std::stringstream there;
  there << existing.rdbuf();
  if (!existing || there.str() != text) {
    StagedOutputFile out({"batch slurm", path, o.force, {}}, StagedOutputFile::Unfinished::Remove);
    std::ofstream(out.path(), std::ios::binary) << text;
    out.publish();
  }
  std::error_code ec;
  fs::create_directories(fs::path(o.dir) / "slurm", ec);
  if (ec) throw std::runtime_error(o.dir + "/slurm: cannot create it (" + ec.message() + ")");
  fmt::print("{}: a job array of {} tasks, {} match(es) each{}\n", path,
             (s.matches + s.per_task - 1) / s.per_task, s.per_task,
             s.max_parallel ? fmt::format(", at most {} at once", *s.max_parallel) : "");
  fmt::print("sbatch {}\n", batch::shell_words({path}));
  return 0;
}

void add_slurm(CLI::App& batch, Runner& run) {
  auto o = std::make_shared<SlurmCommandOptions>();
  CLI::App* c =
      batch.add_subcommand("slurm", "Write DIR/batch.sbatch, a Slurm job array playing the plan");
  c->add_option("dir", o->dir, "Batch directory on a file system every node sees")->required();
  c->add_option("--partition", o->partition, "Slurm partition (default: the cluster's)");
  c->add_option("--max-parallel", o->max_parallel, "At most N array tasks at once (%N)");
  c->add_option("--time", o->time, "Time limit of one array task, as sbatch --time takes it");
  c->add_option("--matches-per-task", o->per_task,
                "Matches each array task plays (default: 1, more when the plan has over 1000)");
  add_force_flag(*c, o->force, "another DIR/batch.sbatch");
  c->callback([o, &run] { run = [o] { return run_slurm(*o); }; });
}

}  // namespace

CLI::App& add_batch_command(CLI::App& app, Runner& run) {
  CLI::App* batch = app.add_subcommand(
      "batch", "Many matches as one experiment: plan, run (Slurm, GNU parallel), status, merge");
  batch->require_subcommand(1);
  add_plan(*batch, run);
  add_run(*batch, run);
  add_status(*batch, run);
  add_slurm(*batch, run);
  return *batch;
}

}  // namespace vsss::cli

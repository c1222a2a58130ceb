// `vsss replay info | upgrade | inspect | verify | diff`: read a match log and re-execute the
// strategy core over its recorded frames (docs/replay.md).
#include <fmt/core.h>

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/bt/tree_printer.h"
#include "core/clock/match_timing.h"
#include "core/version.h"
#include "replay/replay.h"

namespace vsss::cli {

namespace {

using nlohmann::ordered_json;
using replay::MatchLogReader;

// ---------------------------------------------------------------------------------------- info

struct InfoOptions {
  std::string log;
  bool json = false;
};

int run_info(const InfoOptions& o) {
  // A format 2 log's summary, written at close, spares reading every frame.
  replay::LogSummary summary = replay::summarize_log_file(o.log);
  summary.path = o.log;  // as the user named it
  fmt::print("{}",
             o.json ? replay::log_summary_json(summary) + "\n" : replay::log_summary_text(summary));
  return 0;
}

// ------------------------------------------------------------------------------------- upgrade

struct UpgradeOptions {
  std::string old_log, new_log;
  bool force = false;
};

int run_upgrade(const UpgradeOptions& o) {
  const replay::UpgradeResult r = replay::upgrade_log(
      o.old_log, o.new_log, replay::LogWriterOptions{.option = "NEW", .replace = o.force});
  fmt::print("{} (format {}.{}) -> {} (format {}.{}): {} frames, {} traces\n", o.old_log,
             r.from_major, r.from_minor, o.new_log, replay::kLogFormatMajor,
             replay::kLogFormatMinor, r.frames, r.traces);
  return 0;
}

// ------------------------------------------------------------------------------------- inspect

struct InspectOptions {
  std::string log;
  std::int64_t frame = 0;
  std::string team;
  int robot = -1;
  bool json = false;
};

int run_inspect(const InspectOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // The frame alone: the RRT trees are regenerated from a few seconds of frames (regenerate_at).
  const MatchLogReader log = MatchLogReader::open(o.log, replay::ReadWindow{o.frame, o.frame});
  replay::InspectionRequest request;
  if (!o.team.empty()) request.teams.push_back(parse_team_color(o.team));
  request.robot = o.robot;
  request.regenerate_trees = true;
  const replay::FrameInspection f = replay::FrameInspector(log).inspect(o.frame, request);
  for (const replay::TeamInspection& t : f.teams)
    if (!t.has_trace)
      throw std::runtime_error(
          fmt::format("the log holds no {} trace at frame {}", to_string(t.color), o.frame));
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}", o.json ? replay::inspection_json(f, wall_s) + "\n" : replay::inspection_text(f));
  // A regenerated tree of another size means the log no longer re-executes as it ran.
  return f.trees_match ? 0 : 1;
}

// ---------------------------------------------------------------------------------------- step

struct StepOptions {
  std::string log;
  double budget_ms = kTickBudgetMs;
};

int run_step(const StepOptions& o) {
  const MatchLogReader log = MatchLogReader::open(o.log);
  for (const auto& d : log.damage()) fmt::print(stderr, "vsss: damage: {}\n", d);
  replay::StepSession session(log, static_cast<std::int64_t>(o.budget_ms * 1e6));
  // A prompt only for a person at a terminal: a script reads just the answers.
  const bool terminal = ::isatty(STDIN_FILENO) != 0;
  const int errors = session.run(std::cin, std::cout, terminal ? "step> " : "");
  // A script learns that some of its commands were not understood.
  return !terminal && errors > 0 ? 1 : 0;
}

// -------------------------------------------------------------------------------------- verify

struct VerifyOptions {
  std::string log;
  bool json = false;
};

void warn_on_commit(const replay::MatchMetadata& meta) {
  if (meta.software_commit != software_commit())
    fmt::print(stderr,
               "vsss: warning: the log was written by commit {}, this is commit {}: decisions may "
               "differ\n",
               meta.software_commit, software_commit());
}

int run_verify(const VerifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const MatchLogReader log = MatchLogReader::open(o.log);
  warn_on_commit(log.metadata());
  if (replay::strategy_teams(log.metadata()).empty())
    throw std::runtime_error(o.log + ": no strategy team to verify");
  const auto inputs = replay::RecordedInputs::load(log);
  const replay::VerifyResult r = replay::verify(log, inputs);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double match_s = static_cast<double>(r.frames_replayed) / kCameraRateHz;
  const double speed = wall_s > 0 ? match_s / wall_s : 0.0;
  ordered_json j;
  j["ok"] = r.ok();
  j["teams"] = ordered_json::array();
  for (TeamColor c : r.teams) j["teams"].push_back(to_string(c));
  j["frames_checked"] = r.frames_checked;
  j["frames_replayed"] = r.frames_replayed;
  j["traces_missing"] = r.traces_missing;
  j["frames_missing"] = inputs.missing_frames();
  j["wall_s"] = wall_s;
  j["real_time_factor"] = speed;
  j["unverified"] = r.unverified;
  if (r.first)
    j["first_divergence"] = {{"frame", r.first->frame},
                             {"team", to_string(r.first->team)},
                             {"robot", r.first->difference.robot_id},
                             {"what", r.first->difference.what}};
  if (o.json) {
    fmt::print("{}\n", j.dump());
  } else if (r.first) {
    fmt::print("DIVERGES at frame {}: team {}, {}: {}\n", r.first->frame, to_string(r.first->team),
               r.first->difference.robot_id < 0
                   ? std::string("team-wide")
                   : fmt::format("robot {}", r.first->difference.robot_id),
               r.first->difference.what);
    fmt::print("({} decisions checked before it)\n", r.frames_checked - 1);
  } else if (!r.ok()) {
    // Nothing diverged, but nothing (or not every team) was checked either: not an "ok".
    fmt::print("NOT VERIFIED: {} frames checked of {}\n", r.frames_checked, o.log);
    for (const std::string& why : r.unverified) fmt::print("  {}\n", why);
    const auto damage = log.damage();
    if (!damage.empty())
      fmt::print("  the log is damaged ({} reports, `vsss replay info` lists them), first: {}\n",
                 damage.size(), damage.front());
  } else {
    std::string teams;
    for (TeamColor c : r.teams) teams += std::string(teams.empty() ? "" : ", ") + to_string(c);
    fmt::print("ok: {} frames checked ({} of {}), every decision re-executed identically\n",
               r.frames_checked, teams, o.log);
    fmt::print("{} frames ({:.0f} s of play) in {:.2f} s: {:.0f} times real time\n",
               r.frames_replayed, match_s, wall_s, speed);
  }
  if (r.traces_missing > 0 || inputs.missing_frames() > 0)
    fmt::print(stderr, "vsss: warning: {} frames and {} traces missing from the log (damage)\n",
               inputs.missing_frames(), r.traces_missing);
  return r.ok() ? 0 : 1;
}

// ---------------------------------------------------------------------------------------- diff

struct DiffOptions {
  std::string log;
  std::string config_dir;
  std::vector<std::string> sets;
  std::string team;
  bool json = false;
};

int run_diff(const DiffOptions& o) {
  if (o.config_dir.empty() == o.sets.empty())
    throw std::runtime_error("diff: give either --config DIR or one or more --set key=value");
  const MatchLogReader log = MatchLogReader::open(o.log);
  const replay::MatchMetadata& meta = log.metadata();
  std::vector<TeamColor> teams =
      o.team.empty() ? replay::strategy_teams(meta) : std::vector{parse_team_color(o.team)};
  if (teams.empty()) throw std::runtime_error(o.log + ": no strategy team to diff");
  const auto inputs = replay::RecordedInputs::load(log);
  SteppingClock clock;
  ordered_json j;
  j["teams"] = ordered_json::array();
  std::string text;
  std::int64_t total = 0;
  for (TeamColor color : teams) {
    const replay::TeamInfo* info = replay::find_team(meta, color);
    if (!info || !info->runs_strategy())
      throw std::runtime_error(
          fmt::format("{}: no strategy team plays {}", o.log, to_string(color)));
    std::shared_ptr<const TeamConfig> config;
    if (!o.config_dir.empty()) {
      config = std::make_shared<const TeamConfig>(load_team_config(o.config_dir, meta.field));
    } else {
      ConfigFiles files = info->config_files;
      for (const std::string& s : o.sets) apply_override(files, s);
      config = std::make_shared<const TeamConfig>(
          team_config_from_files(files, "the log's files with --set", meta.field));
    }
    const replay::DiffResult d = replay::diff(log, inputs, color, config, clock);
    total += d.frames_different;
    ordered_json tj{{"color", to_string(color)},
                    {"frames_compared", d.frames_compared},
                    {"frames_different", d.frames_different},
                    {"role_changes", d.role_changes},
                    {"node_status_changes", d.node_status_changes},
                    {"command_changes", d.command_changes},
                    {"ranges", ordered_json::array()}};
    for (const replay::DiffRange& r : d.ranges)
      tj["ranges"].push_back({{"first_frame", r.first_frame},
                              {"last_frame", r.last_frame},
                              {"robot", r.first.robot_id},
                              {"what", r.first.what}});
    j["teams"].push_back(tj);
    text += fmt::format("{}: {} of {} frames differ", to_string(color), d.frames_different,
                        d.frames_compared);
    if (d.frames_different == 0) {
      text += ": no differences\n";
      continue;
    }
    text += fmt::format(" in {} ranges (roles {}, node statuses {}, commands {})\n",
                        d.ranges.size(), d.role_changes, d.node_status_changes, d.command_changes);
    for (const replay::DiffRange& r : d.ranges)
      text += fmt::format("  frames {}..{} ({:.2f}..{:.2f} s): {}: {}\n", r.first_frame,
                          r.last_frame, static_cast<double>(r.first_frame) / kCameraRateHz,
                          static_cast<double>(r.last_frame) / kCameraRateHz,
                          r.first.robot_id < 0 ? std::string("team-wide")
                                               : fmt::format("robot {}", r.first.robot_id),
                          r.first.what);
  }
  j["frames_different"] = total;
  if (o.json)
    fmt::print("{}\n", j.dump());
  else
    fmt::print("{}{}", text, total == 0 ? "no differences\n" : "");
  // Like diff(1): 0 when the decisions are the same, 1 when some differ.
  return total == 0 ? 0 : 1;
}

}  // namespace

CLI::App& add_replay_command(CLI::App& app, Runner& run) {
  CLI::App* cmd = app.add_subcommand(
      "replay", "Read a match log and re-execute the strategy over its recorded frames");
  cmd->require_subcommand(1);

  auto info = std::make_shared<InfoOptions>();
  CLI::App* c = cmd->add_subcommand("info", "What a match log holds");
  c->add_option("log", info->log, "Match log (.vsslog)")->required();
  c->add_flag("--json", info->json, "Print one JSON object");
  c->callback([info, &run] { run = [info] { return run_info(*info); }; });

  auto upg = std::make_shared<UpgradeOptions>();
  c = cmd->add_subcommand("upgrade", "Rewrite a match log of an older format in the current one");
  c->add_option("old", upg->old_log, "Match log to read (.vsslog, format 1.x)")->required();
  c->add_option("new", upg->new_log, "Match log to write")->required();
  c->add_flag("--force", upg->force,
              "Replace an existing NEW log (only ever a regular file, as for simulate --out)");
  c->callback([upg, &run] { run = [upg] { return run_upgrade(*upg); }; });

  auto ins = std::make_shared<InspectOptions>();
  c = cmd->add_subcommand("inspect", "One frame: referee, roles, trees, RRT calls, timing");
  c->add_option("log", ins->log, "Match log (.vsslog)")->required();
  c->add_option("--frame", ins->frame, "Frame number")
      ->required()
      ->check(whole_number_in(0, std::numeric_limits<std::int64_t>::max()));
  c->add_option("--team", ins->team, "yellow | blue (default: every team with a trace)");
  c->add_option("--robot", ins->robot, "Only this robot id")
      ->check(whole_number_in(0, std::numeric_limits<int>::max()));
  c->add_flag("--json", ins->json, "Print one JSON object (docs/replay.md)");
  c->callback([ins, &run] { run = [ins] { return run_inspect(*ins); }; });

  auto step = std::make_shared<StepOptions>();
  c = cmd->add_subcommand("step",
                          "Move through the match frame by frame, switch by switch (commands on "
                          "stdin, h for help)");
  c->add_option("log", step->log, "Match log (.vsslog)")->required();
  c->add_option("--budget-ms", step->budget_ms, "Tick budget for 'b' (default 10 ms)")
      ->check(finite_in(0.001, 1000.0, "ms"));
  c->callback([step, &run] { run = [step] { return run_step(*step); }; });

  auto ver = std::make_shared<VerifyOptions>();
  c = cmd->add_subcommand("verify",
                          "Re-execute every strategy team and compare every recorded decision");
  c->add_option("log", ver->log, "Match log (.vsslog)")->required();
  c->add_flag("--json", ver->json, "Print one JSON object");
  c->callback([ver, &run] { run = [ver] { return run_verify(*ver); }; });

  auto dif = std::make_shared<DiffOptions>();
  c = cmd->add_subcommand("diff", "Re-execute with another configuration; where decisions change");
  c->add_option("log", dif->log, "Match log (.vsslog)")->required();
  c->add_option("--config", dif->config_dir, "Configuration directory to run instead");
  c->add_option("--set", dif->sets, "key=value over the recorded strategy.json (repeatable)");
  c->add_option("--team", dif->team, "yellow | blue (default: every strategy team)");
  c->add_flag("--json", dif->json, "Print one JSON object");
  c->callback([dif, &run] { run = [dif] { return run_diff(*dif); }; });
  return *cmd;
}

}  // namespace vsss::cli

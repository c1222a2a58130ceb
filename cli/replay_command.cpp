// `vsss replay info | inspect | verify | diff`: read a match log and re-execute the strategy
// core over its recorded frames (docs/replay.md).
#include <fmt/core.h>

#include <unistd.h>

#include <chrono>
#include <iostream>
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

std::string role_name(Role r) {
  return to_string(r);
}

double ms(std::int64_t ns) {
  return static_cast<double>(ns) / 1e6;
}

ordered_json vec(Vec2 v) {
  return ordered_json::array({v.x, v.y});
}

std::string fmt_vec(Vec2 v) {
  return fmt::format("({:.3f}, {:.3f})", v.x, v.y);
}

ordered_json referee_json(const RefereeCommand& c) {
  return {{"foul", std::string(to_string(c.foul))},
          {"team", to_string(c.team)},
          {"quadrant", static_cast<int>(c.quadrant)},
          {"half", std::string(to_string(c.half))}};
}

std::string referee_text(const RefereeCommand& c) {
  std::string s(to_string(c.foul));
  if (c.team != TeamColor::None) s += fmt::format(" for {}", to_string(c.team));
  if (c.quadrant != Quadrant::None) s += fmt::format(" quadrant {}", static_cast<int>(c.quadrant));
  return s + fmt::format(" ({})", to_string(c.half));
}

// ---------------------------------------------------------------------------------------- info

struct InfoOptions {
  std::string log;
  bool json = false;
};

int run_info(const InfoOptions& o) {
  const MatchLogReader log = MatchLogReader::open(o.log);
  const replay::MatchMetadata& m = log.metadata();
  ordered_json j;
  j["log"] = o.log;
  j["format"] = fmt::format("{}.{}", m.format_major, m.format_minor);
  j["software"] = {{"version", m.software_version}, {"commit", m.software_commit}};
  j["created_utc"] = m.created_utc;
  j["source"] = m.source;
  j["match_seed"] = m.match_seed;
  j["teams"] = ordered_json::array();
  // One pass over each team's traces: what they hold, and where to look with inspect.
  struct TraceCounts {
    std::int64_t traces = 0, switches = 0, rrt_calls = 0, rrt_trees = 0, over_budget = 0;
    std::int64_t last_tree_frame = -1;  // the last frame with an RRT call that grew a tree
  };
  std::map<TeamColor, TraceCounts> counts;
  for (const replay::TeamInfo& t : m.teams) {
    TraceCounts& c = counts[t.color];
    log.for_each_trace(t.color, [&](const TickTrace& tr) {
      ++c.traces;
      c.switches += static_cast<std::int64_t>(tr.switches.size());
      if (tr.total_ns > kTickBudgetNs) ++c.over_budget;
      for (const RobotTrace& r : tr.robots)
        for (const RrtCall& call : r.rrt_calls) {
          ++c.rrt_calls;
          if (call.tree_vertices > 0) {
            ++c.rrt_trees;
            c.last_tree_frame = tr.frame_number;
          }
        }
    });
    j["teams"].push_back({{"color", to_string(t.color)},
                          {"name", t.name},
                          {"kind", t.kind.name()},
                          {"config_files", t.config_files.size()}});
  }
  const std::string sy = log.final_value("score_yellow"), sb = log.final_value("score_blue");
  j["score"] = sy.empty() || sb.empty()
                   ? ordered_json(nullptr)
                   : ordered_json{{"yellow", std::stoi(sy)}, {"blue", std::stoi(sb)}};
  j["frames"] = log.frame_count();
  j["first_frame"] = log.first_frame();
  j["last_frame"] = log.last_frame();
  j["duration_s"] =
      log.frame_count() > 0 ? static_cast<double>(log.last_frame() + 1) / kCameraRateHz : 0.0;
  const auto commands = log.referee_commands();
  const auto events = log.events();
  ordered_json holds;
  holds["frames"] = log.frame_count();
  holds["traces"] = ordered_json::object();
  holds["role_switches"] = ordered_json::object();
  holds["rrt"] = ordered_json::object();
  holds["ticks_over_budget"] = ordered_json::object();
  for (const auto& [color, c] : counts) {
    holds["traces"][to_string(color)] = c.traces;
    holds["role_switches"][to_string(color)] = c.switches;
    holds["rrt"][to_string(color)] = {
        {"calls", c.rrt_calls}, {"trees", c.rrt_trees}, {"last_tree_frame", c.last_tree_frame}};
    holds["ticks_over_budget"][to_string(color)] = c.over_budget;
  }
  holds["referee_commands"] = commands.size();
  holds["events"] = events.size();
  std::map<std::string, int> by_kind;
  for (const auto& e : events) by_kind[e.kind]++;
  holds["events_by_kind"] = by_kind;
  j["holds"] = holds;
  j["damage"] = log.damage();
  if (o.json) {
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("log:      {} (format {})\n", o.log, j["format"].get<std::string>());
  fmt::print("software: vsss {} (commit {})\n", m.software_version, m.software_commit);
  fmt::print("created:  {} ({}), match seed {}\n", m.created_utc, m.source, m.match_seed);
  for (const replay::TeamInfo& t : m.teams)
    fmt::print("team:     {:<6} {} [{}]\n", to_string(t.color), t.name, t.kind.name());
  if (!sy.empty() && !sb.empty()) fmt::print("score:    yellow {} - {} blue\n", sy, sb);
  fmt::print("duration: {:.1f} s, {} frames ({} to {})\n", j["duration_s"].get<double>(),
             log.frame_count(), log.first_frame(), log.last_frame());
  fmt::print("holds:    {} frames, {} referee commands, {} events\n", log.frame_count(),
             commands.size(), events.size());
  for (const auto& [color, c] : counts)
    fmt::print(
        "          {} traces: {} ({} role switches, {} RRT calls of which {} grew a tree, "
        "last at frame {}; {} ticks over the {:.0f} ms budget)\n",
        to_string(color), c.traces, c.switches, c.rrt_calls, c.rrt_trees, c.last_tree_frame,
        c.over_budget, kTickBudgetMs);
  for (const auto& [kind, n] : by_kind) fmt::print("          events {}: {}\n", kind, n);
  const auto damage = log.damage();
  if (damage.empty()) fmt::print("damage:   none\n");
  for (const auto& d : damage) fmt::print("damage:   {}\n", d);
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

ordered_json rrt_json(const RrtCall& c, const RrtCall* regenerated) {
  ordered_json j{{"purpose", c.purpose},
                 {"start_m", vec(c.start_m)},
                 {"goal_m", vec(c.goal_m)},
                 {"start_used_m", vec(c.start_used_m)},
                 {"goal_used_m", vec(c.goal_used_m)},
                 {"seed", c.seed},
                 {"iterations", c.iterations},
                 {"max_iterations", c.max_iterations},
                 {"solved", c.solved},
                 {"tree_vertices", c.tree_vertices},
                 {"tree_edges", c.tree_edges},
                 {"path_m", ordered_json::array()},
                 {"duration_ms", ms(c.duration_ns)}};
  for (Vec2 p : c.path_m) j["path_m"].push_back(vec(p));
  if (regenerated) {
    const auto v = static_cast<std::int64_t>(regenerated->tree_vertex_m.size());
    const auto e = static_cast<std::int64_t>(regenerated->tree_edge.size());
    ordered_json r{{"vertices", v},
                   {"edges", e},
                   {"matches_recorded", v == c.tree_vertices && e == c.tree_edges},
                   {"vertex_m", ordered_json::array()},
                   {"edge", ordered_json::array()}};
    for (Vec2 p : regenerated->tree_vertex_m) r["vertex_m"].push_back(vec(p));
    for (const RrtEdge& ed : regenerated->tree_edge) r["edge"].push_back({ed.from, ed.to});
    j["regenerated_tree"] = r;
  } else {
    j["regenerated_tree"] = nullptr;
  }
  return j;
}

int run_inspect(const InspectOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // The frame alone: the RRT trees are regenerated from a few seconds of frames (regenerate_at).
  const MatchLogReader log = MatchLogReader::open(o.log, replay::ReadWindow{o.frame, o.frame});
  const replay::MatchMetadata& meta = log.metadata();
  std::vector<TeamColor> teams;
  if (!o.team.empty())
    teams.push_back(parse_team_color(o.team));
  else
    for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
      if (log.trace(c, o.frame)) teams.push_back(c);
  const auto frame = log.frame(o.frame);
  if (!frame) throw std::runtime_error(fmt::format("the log holds no frame {}", o.frame));
  const RefereeCommand referee = log.referee_at(o.frame);

  ordered_json j;
  j["frame"] = o.frame;
  j["time_s"] = frame->time_s;
  j["referee"] = referee_json(referee);
  j["budget_ms"] = kTickBudgetMs;
  j["teams"] = ordered_json::array();
  std::string text = fmt::format("frame {} (t = {:.3f} s), referee {}\n", o.frame, frame->time_s,
                                 referee_text(referee));
  bool all_trees_match = true;
  SteppingClock clock;  // re-executed durations are not reported; the recorded ones are

  for (TeamColor color : teams) {
    const auto recorded = log.trace(color, o.frame);
    if (!recorded)
      throw std::runtime_error(
          fmt::format("the log holds no {} trace at frame {}", to_string(color), o.frame));
    const replay::TeamInfo* info = replay::find_team(meta, color);
    const bool strategy = info && info->runs_strategy();
    std::shared_ptr<const TeamConfig> config;
    if (strategy) config = replay::recorded_config(meta, color);

    // The RRT trees are not stored: re-execute, only when some call of the robots shown grew a
    // tree.
    bool needs_trees = false;
    for (const RobotTrace& r : recorded->robots)
      if (o.robot < 0 || r.robot_id == o.robot)
        for (const RrtCall& call : r.rrt_calls) needs_trees = needs_trees || call.tree_vertices > 0;
    std::optional<TickTrace> regenerated;
    std::optional<replay::Regeneration> regen_info;
    double regen_s = 0.0;
    if (strategy && needs_trees) {
      const auto r0 = std::chrono::steady_clock::now();
      regen_info = replay::regenerate_at(o.log, color, o.frame, clock);
      if (regen_info) regenerated = std::move(regen_info->trace);
      regen_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    }

    ordered_json tj;
    tj["color"] = to_string(color);
    tj["kind"] = info ? info->kind.name() : "";
    tj["timing_ms"] = {{"world", ms(recorded->world_ns)},
                       {"coach", ms(recorded->coach_ns)},
                       {"total", ms(recorded->total_ns)},
                       {"over_budget", recorded->total_ns > kTickBudgetNs}};
    tj["roles"] = ordered_json::array();
    for (const RobotTrace& r : recorded->robots)
      tj["roles"].push_back({{"robot", r.robot_id}, {"role", role_name(r.role)}});
    tj["switches"] = ordered_json::array();
    text += fmt::format("\n== {} ({}) ==\n", to_string(color), info ? info->kind.name() : "?");
    text += fmt::format(
        "timing: world {:.3f} ms, coach {:.3f} ms, total {:.3f} ms of {:.0f} ms "
        "({:.0f}%){}\n",
        ms(recorded->world_ns), ms(recorded->coach_ns), ms(recorded->total_ns), kTickBudgetMs,
        100.0 * static_cast<double>(recorded->total_ns) / static_cast<double>(kTickBudgetNs),
        recorded->total_ns > kTickBudgetNs ? "  OVER BUDGET" : "");
    text += "roles:";
    for (const RobotTrace& r : recorded->robots)
      text += fmt::format(" robot {} {}", r.robot_id, role_name(r.role));
    text += "\n";
    for (const RoleSwitch& s : recorded->switches) {
      ordered_json sj{{"robot", s.robot_id},
                      {"from", role_name(s.from)},
                      {"to", role_name(s.to)},
                      {"reason", s.reason},
                      {"costs", ordered_json::array()}};
      text += fmt::format("switch: robot {} {} -> {}: {}\n", s.robot_id, role_name(s.from),
                          role_name(s.to), s.reason);
      for (const RoleCosts& c : s.costs) {
        sj["costs"].push_back({{"robot", c.robot_id},
                               {"to_ball_s", c.to_ball_s},
                               {"to_own_goal_m", c.to_own_goal_m}});
        text += fmt::format("        robot {}: to ball {:.3f} s, to own goal {:.3f} m\n",
                            c.robot_id, c.to_ball_s, c.to_own_goal_m);
      }
      tj["switches"].push_back(sj);
    }
    if (recorded->switches.empty()) text += "switches: none\n";
    if (regen_info) {
      text += fmt::format("(RRT trees regenerated by re-executing frames {}..{} in {:.3f} s{})\n",
                          regen_info->from_frame, o.frame, regen_s,
                          regen_info->warm ? ", a warm start with the recorded roles" : "");
      tj["regenerated_from_frame"] = regen_info->from_frame;
      tj["warm_start"] = regen_info->warm;
    }

    tj["robots"] = ordered_json::array();
    for (std::size_t i = 0; i < recorded->robots.size(); ++i) {
      const RobotTrace& r = recorded->robots[i];
      if (o.robot >= 0 && r.robot_id != o.robot) continue;
      const RobotTrace* rr = nullptr;
      if (regenerated)
        for (const RobotTrace& x : regenerated->robots)
          if (x.robot_id == r.robot_id) rr = &x;
      ordered_json rj{
          {"robot", r.robot_id},
          {"role", role_name(r.role)},
          {"present", r.present},
          {"root_status", std::string(bt::to_string(r.root_status))},
          {"nodes", ordered_json::array()},
          {"halted", r.halted},
          {"target_m", vec(r.target_m)},
          {"command",
           {{"left_radps", r.command.left_radps}, {"right_radps", r.command.right_radps}}},
          {"timing_ms", {{"tree", ms(r.tree_ns)}, {"control", ms(r.control_ns)}}}};
      text += fmt::format("\n-- robot {}: {}, root {}, tree {:.3f} ms, control {:.3f} ms --\n",
                          r.robot_id, role_name(r.role), bt::to_string(r.root_status),
                          ms(r.tree_ns), ms(r.control_ns));
      if (!r.present) text += "not seen: nothing ticked\n";
      const bt::TreeDefinition* tree =
          config ? config->trees[static_cast<int>(r.role)].get() : nullptr;
      std::vector<bool> ticked(tree ? tree->size() : 0, false);
      for (const NodeTick& n : r.nodes) {
        ordered_json nj{{"id", n.node_id},
                        {"status", std::string(bt::to_string(n.status))},
                        {"duration_ns", n.duration_ns}};
        if (tree && n.node_id < tree->size()) {
          nj["path"] = tree->nodes[n.node_id].path;
          ticked[n.node_id] = true;
        }
        rj["nodes"].push_back(nj);
      }
      ordered_json not_ticked = ordered_json::array();
      for (std::size_t k = 0; k < ticked.size(); ++k)
        if (!ticked[k]) not_ticked.push_back(k);
      rj["not_ticked"] = not_ticked;
      if (tree) text += bt::to_text(*tree, &r.nodes);
      if (!r.halted.empty()) {
        text += "halted:";
        for (auto h : r.halted) text += fmt::format(" [{}]", h);
        text += "\n";
      }
      text += fmt::format("target {}, wheels left {:.3f} right {:.3f} rad/s\n", fmt_vec(r.target_m),
                          r.command.left_radps, r.command.right_radps);
      rj["rrt_calls"] = ordered_json::array();
      for (std::size_t c = 0; c < r.rrt_calls.size(); ++c) {
        const RrtCall& call = r.rrt_calls[c];
        const RrtCall* regen = rr && c < rr->rrt_calls.size() ? &rr->rrt_calls[c] : nullptr;
        // A call whose start saw its goal grew no tree: nothing to regenerate, and no reason to
        // re-execute the match for it.
        static const RrtCall kNoTree;
        if (!regen && !regenerated && strategy && call.tree_vertices == 0 && call.tree_edges == 0)
          regen = &kNoTree;
        rj["rrt_calls"].push_back(rrt_json(call, regen));
        text += fmt::format(
            "rrt {} {}: {} -> {}, {}/{} iterations, {}, tree {} vertices {} edges, path {} "
            "points, {:.3f} ms\n",
            c, call.purpose, fmt_vec(call.start_m), fmt_vec(call.goal_m), call.iterations,
            call.max_iterations, call.solved ? "solved" : "NOT solved", call.tree_vertices,
            call.tree_edges, call.path_m.size(), ms(call.duration_ns));
        if (!call.path_m.empty()) {
          text += "    path:";
          for (Vec2 p : call.path_m) text += fmt::format(" {}", fmt_vec(p));
          text += "\n";
        }
        if (regen) {
          const auto v = static_cast<std::int64_t>(regen->tree_vertex_m.size());
          const auto e = static_cast<std::int64_t>(regen->tree_edge.size());
          const bool match = v == call.tree_vertices && e == call.tree_edges;
          all_trees_match = all_trees_match && match;
          text +=
              fmt::format("    regenerated tree: {} vertices, {} edges: {}\n", v, e,
                          match ? "equals the recorded size" : "DIFFERS from the recorded size");
        } else if (strategy) {
          all_trees_match = false;
          text += "    regenerated tree: missing (the re-execution made no such call)\n";
        }
      }
      tj["robots"].push_back(rj);
    }
    j["teams"].push_back(tj);
  }
  j["trees_match"] = all_trees_match;
  j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.json)
    fmt::print("{}\n", j.dump());
  else
    fmt::print("{}", text);
  // A regenerated tree of another size means the log no longer re-executes as it ran.
  return all_trees_match ? 0 : 1;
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
  SteppingClock clock;  // durations are not decisions: the cheapest clock will do
  const replay::VerifyResult r = replay::verify(log, inputs, clock);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double match_s = static_cast<double>(r.frames_replayed) / kCameraRateHz;
  const double speed = wall_s > 0 ? match_s / wall_s : 0.0;
  ordered_json j;
  j["ok"] = !r.first;
  j["teams"] = ordered_json::array();
  for (TeamColor c : r.teams) j["teams"].push_back(to_string(c));
  j["frames_checked"] = r.frames_checked;
  j["frames_replayed"] = r.frames_replayed;
  j["traces_missing"] = r.traces_missing;
  j["frames_missing"] = inputs.missing_frames();
  j["wall_s"] = wall_s;
  j["real_time_factor"] = speed;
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
  return r.first ? 1 : 0;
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

  auto ins = std::make_shared<InspectOptions>();
  c = cmd->add_subcommand("inspect", "One frame: referee, roles, trees, RRT calls, timing");
  c->add_option("log", ins->log, "Match log (.vsslog)")->required();
  c->add_option("--frame", ins->frame, "Frame number")->required();
  c->add_option("--team", ins->team, "yellow | blue (default: every team with a trace)");
  c->add_option("--robot", ins->robot, "Only this robot id");
  c->add_flag("--json", ins->json, "Print one JSON object (docs/replay.md)");
  c->callback([ins, &run] { run = [ins] { return run_inspect(*ins); }; });

  auto step = std::make_shared<StepOptions>();
  c = cmd->add_subcommand("step",
                          "Move through the match frame by frame, switch by switch (commands on "
                          "stdin, h for help)");
  c->add_option("log", step->log, "Match log (.vsslog)")->required();
  c->add_option("--budget-ms", step->budget_ms, "Tick budget for 'b' (default 10 ms)");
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

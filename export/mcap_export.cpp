#include "export/mcap_export.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/clock/clock.h"
#include "core/trace/trace_diff.h"
#include "core/world/team_frame.h"
#include "export/json_schemas.h"
#include "export/match_messages.h"
#include "export/scene_messages.h"
#include "replay/recorded_sides.h"
#include "replay/reexecution.h"

namespace vsss::mcap {

namespace {

constexpr const char* kJson = "json";
constexpr const char* kJsonSchemaEncoding = "jsonschema";
// How often the channels that do not change from frame to frame are written again.
constexpr std::uint64_t kStaticPeriodNs = 1'000'000'000;

std::uint64_t time_ns(double time_s) {
  if (!(time_s > 0.0)) return 0;  // NaN and negatives (never in a log) at the start
  return static_cast<std::uint64_t>(std::llround(time_s * 1e9));
}

char team_letter(TeamColor t) {
  return t == TeamColor::Yellow ? 'Y' : 'B';
}

// The channels, registered as they are first needed (a robot's on its first tick), each with its
// count for the summary.
class Channels {
 public:
  explicit Channels(McapWriter& writer) : writer_(writer) {}

  std::uint16_t get(const std::string& topic, const std::string& schema,
                    const std::map<std::string, std::string>& metadata = {}) {
    const auto found = by_topic_.find(topic);
    if (found != by_topic_.end()) return found->second;
    auto s = schema_ids_.find(schema);
    if (s == schema_ids_.end())
      s = schema_ids_
              .emplace(schema, writer_.add_schema(schema, kJsonSchemaEncoding, json_schema(schema)))
              .first;
    const std::uint16_t id = writer_.add_channel(s->second, topic, kJson, metadata);
    by_topic_.emplace(topic, id);
    summaries_.push_back({topic, schema, kJson, 0});
    return id;
  }
  void write(std::uint16_t channel, std::uint64_t log_time_ns, const std::string& data) {
    writer_.write_message(channel, log_time_ns, log_time_ns, data);
    ++summaries_[channel - 1].messages;
  }
  const std::vector<ChannelSummary>& summaries() const { return summaries_; }

 private:
  McapWriter& writer_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::map<std::string, std::uint16_t> by_topic_;
  std::vector<ChannelSummary> summaries_;  // by channel id - 1
};

// The assistant's positioning samples of one strategy team, drawn in field coordinates for the
// side the team defends in each half (the samples are in the team's frame, which is the field
// turned by pi for a team defending +x: core/world/team_frame.h).
struct Triangulation {
  TeamColor team = TeamColor::None;
  std::shared_ptr<const DelaunayPositioning> samples;
  TeamSides sides;
  std::vector<std::array<int, 3>> triangles;

  // The vertices in field coordinates, for each of the two sides.
  std::vector<Vec2> vertex_m[2];

  Triangulation(TeamColor t, std::shared_ptr<const DelaunayPositioning> s, TeamSides d)
      : team(t), samples(std::move(s)), sides(d), triangles(samples->triangles()) {
    for (const bool positive_x : {false, true})
      for (const PositioningSample& p : samples->samples())
        vertex_m[positive_x].push_back(
            TeamFrame::defending_positive_x(positive_x).to_field(p.ball_m));
  }

  // The triangle holding the ball on the side defended in `half` (an index into triangles), or
  // -1 when there is no ball or it is outside the samples' hull.
  int ball_triangle(Half half, const std::optional<Vec2>& ball_m) const {
    if (!ball_m) return -1;
    const TeamFrame side = TeamFrame::defending_positive_x(sides.defends_positive_x(half));
    const auto where = samples->locate(side.to_team(*ball_m));
    if (!where.inside_hull) return -1;
    std::array<int, 3> corners = where.sample;
    std::sort(corners.begin(), corners.end());
    int found = -1;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
      std::array<int, 3> t = triangles[k];
      std::sort(t.begin(), t.end());
      if (t == corners) found = static_cast<int>(k);
    }
    return found;
  }

  TriangulationMarker marker(Half half, const std::optional<Vec2>& ball_m) const {
    TriangulationMarker m;
    m.team = team;
    m.vertex_m = vertex_m[sides.defends_positive_x(half)];
    m.triangles = triangles;
    m.ball_triangle = ball_triangle(half, ball_m);
    return m;
  }
};

// --rrt-trees: each strategy team re-executed alongside the export, every frame from the log's
// first, so that its trees are those of the recorded decisions (contract 1).
struct TreeRegeneration {
  TeamColor team = TeamColor::None;
  std::unique_ptr<replay::Reexecution> run;
};

std::string robot_label(const RobotObservation& o, TeamColor team, const TickTrace* trace,
                        std::string& role) {
  role.clear();
  if (trace)
    for (const RobotTrace& r : trace->robots)
      if (r.robot_id == o.id && r.present) role = to_string(r.role);
  std::string label = fmt::format("{}{}", team_letter(team), o.id);
  if (!role.empty()) label += " " + role;
  return label;
}

}  // namespace

ExportSummary export_mcap(const std::string& log_path, const std::string& out_path,
                          const ExportOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const double from_s = options.from_s.value_or(-std::numeric_limits<double>::infinity());
  const double to_s = options.to_s.value_or(std::numeric_limits<double>::infinity());
  if (options.from_s && options.to_s && *options.to_s < *options.from_s)
    throw std::runtime_error(
        fmt::format("--to {} is before --from {}", *options.to_s, *options.from_s));

  // Only the frames needed are read: the window's (a margin of a second each side, the frames'
  // times being the camera's period apart only nominally), from the first frame when the trees
  // are regenerated.
  replay::ReadWindow window;
  if (options.from_s && !options.rrt_trees)
    window.first_frame = static_cast<std::int64_t>(std::floor(from_s * kCameraRateHz)) - 60;
  if (options.to_s)
    window.last_frame = static_cast<std::int64_t>(std::ceil(to_s * kCameraRateHz)) + 60;
  const auto log = replay::MatchLogReader::open(log_path, window);
  const replay::MatchMetadata& meta = log.metadata();
  const auto referee = log.referee_commands();
  const replay::RecordedSides recorded_sides(meta, referee);

  // The strategy teams' configurations: node names, executing leaves, the triangulation.
  std::map<TeamColor, std::shared_ptr<const TeamConfig>> configs;
  std::vector<Triangulation> triangulations;
  for (TeamColor team : replay::strategy_teams(meta)) {
    try {
      configs[team] = replay::recorded_config(meta, team);
    } catch (const std::exception&) {
      continue;  // a configuration that no longer loads: names stay empty
    }
    if (const auto& samples = configs[team]->assistant_positions)
      triangulations.emplace_back(team, samples, replay::recorded_sides(meta, team));
  }
  std::vector<TeamColor> traced;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
    if (log.traced(team)) traced.push_back(team);

  const SteppingClock clock;
  std::vector<TreeRegeneration> regenerations;
  if (options.rrt_trees)
    for (TeamColor team : replay::strategy_teams(meta))
      regenerations.push_back({team, std::make_unique<replay::Reexecution>(
                                         meta, team, nullptr, /*keep_rrt_trees=*/true, clock)});

  McapWriterOptions writer_options = options.writer;
  if (writer_options.library == McapWriterOptions{}.library)
    writer_options.library = "vsss " + meta.software_version;
  McapWriter writer(out_path, writer_options);
  Channels channels(writer);
  // The channels every frame has, in a fixed order: the topic list reads the same for every log.
  const std::uint16_t field_ch = channels.get("/field", kSceneUpdateSchema);
  const std::uint16_t robots_ch = channels.get("/robots", kSceneUpdateSchema);
  const std::uint16_t plans_ch = channels.get("/plans", kSceneUpdateSchema);
  const std::uint16_t triangulation_ch =
      triangulations.empty() ? 0 : channels.get("/triangulation", kSceneUpdateSchema);
  const std::uint16_t trees_ch =
      options.rrt_trees ? channels.get("/rrt_trees", kSceneUpdateSchema) : 0;
  const std::uint16_t referee_ch = channels.get("/referee", kRefereeSchema);
  const std::uint16_t events_ch = channels.get("/events", kLogSchema);
  std::map<TeamColor, std::uint16_t> roles_ch, timing_ch;
  std::map<std::pair<TeamColor, int>, std::uint16_t> behaviour_ch;  // made on a robot's first tick
  for (TeamColor team : traced) {
    const std::string t = to_string(team);
    roles_ch[team] = channels.get("/" + t + "/roles", kTeamRolesSchema, {{"team", t}});
    timing_ch[team] = channels.get("/" + t + "/timing", kTickTimingSchema, {{"team", t}});
  }

  // The messages that change only in their time stamps, built once (scene_messages.h).
  const TimedText field_text([&](std::uint64_t t) { return field_scene(meta.field, t); });
  std::map<std::vector<bool>, TimedText> triangulation_texts;
  // Of (triangulation, defending +x, triangle): the ball's triangle entity.
  std::map<std::tuple<std::size_t, bool, int>, TimedText> ball_triangle_texts;

  std::uint64_t last_static_ns = 0;
  std::vector<bool> last_sides;

  ExportSummary summary;
  auto write_event = [&](const replay::MatchEvent& e, std::uint64_t ns) {
    std::string text = e.kind;
    if (e.team != TeamColor::None) text += fmt::format(" {}", to_string(e.team));
    if (e.robot_id >= 0) text += fmt::format(" robot {}", e.robot_id);
    if (!e.detail.empty()) text += ": " + e.detail;
    if (!e.reason.empty()) text += " (" + e.reason + ")";
    channels.write(events_ch, ns, log_message(LogLevel::Info, "referee", text, ns));
  };
  const std::vector<replay::MatchEvent> events = log.events();
  std::size_t next_event = 0;
  std::uint64_t last_ns = 0;
  std::string role;

  log.for_each_frame([&](const Frame& frame) {
    const bool inside = frame.time_s >= from_s && frame.time_s <= to_s;
    // The trees' re-execution ticks every frame up to the window's end.
    std::map<TeamColor, const TickTrace*> regenerated;
    std::map<TeamColor, std::optional<TickTrace>> traces;
    for (TreeRegeneration& g : regenerations) {
      if (frame.time_s > to_s) break;
      const auto& recorded = traces[g.team] = log.trace(g.team, frame.number);
      regenerated[g.team] =
          &g.run->tick(frame, log.referee_at(frame.number), recorded ? &*recorded : nullptr);
    }
    if (!inside) {
      // Events before the window are not exported.
      while (next_event < events.size() && events[next_event].frame <= frame.number) ++next_event;
      return;
    }
    const std::uint64_t ns = std::max(time_ns(frame.time_s), last_ns);
    last_ns = ns;
    if (summary.frames == 0) summary.first_time_s = frame.time_s;
    summary.last_time_s = frame.time_s;
    ++summary.frames;
    const RefereeCommand command = log.referee_at(frame.number);

    // Events of this frame (and of frames the log lost), then the coach's switches, on the Log.
    while (next_event < events.size() && events[next_event].frame <= frame.number)
      write_event(events[next_event++], ns);

    for (TeamColor team : traced)
      if (!traces.contains(team)) traces[team] = log.trace(team, frame.number);

    std::vector<RobotMarker> robots;
    for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
      const TickTrace* trace = traces.count(team) && traces[team] ? &*traces[team] : nullptr;
      for (const RobotObservation& o : frame.team(team)) {
        if (!o.seen) continue;
        RobotMarker m{team, o.id, o.pose, robot_label(o, team, trace, role), role};
        robots.push_back(std::move(m));
      }
    }
    std::optional<Vec2> ball;
    if (frame.ball.seen) ball = frame.ball.position_m;

    channels.write(robots_ch, ns, robots_scene(meta.field, robots, ball, ns));

    // The field and the triangulation's edges change only at half time (the sides): written at
    // the first frame, again each second (so that a viewer which starts reading anywhere has one
    // within a second; on a seek, Foxglove also shows the last message before), and at a change.
    std::vector<bool> sides;
    std::vector<std::string> ball_triangles;
    for (std::size_t i = 0; i < triangulations.size(); ++i) {
      const Triangulation& t = triangulations[i];
      sides.push_back(t.sides.defends_positive_x(command.half));
      const int k = t.ball_triangle(command.half, ball);
      if (k < 0) continue;
      // A team's triangle on one side is the same entity whenever the ball is in it: built once
      // (it was a fifth of the export's time built anew every frame).
      auto text = ball_triangle_texts.find({i, sides.back(), k});
      if (text == ball_triangle_texts.end()) {
        TriangulationMarker m = t.marker(command.half, {});
        m.ball_triangle = k;
        text =
            ball_triangle_texts
                .emplace(std::make_tuple(i, sides.back(), k),
                         TimedText([&](std::uint64_t at) { return ball_triangle_entity(m, at); }))
                .first;
      }
      ball_triangles.push_back(text->second.at(ns));
    }
    const bool static_due =
        summary.frames == 1 || ns >= last_static_ns + kStaticPeriodNs || sides != last_sides;
    if (static_due) {
      last_static_ns = ns;
      last_sides = sides;
      channels.write(field_ch, ns, field_text.at(ns));
    }
    if (static_due && triangulation_ch != 0) {
      auto edges = triangulation_texts.find(sides);
      if (edges == triangulation_texts.end()) {
        std::vector<TriangulationMarker> marks;
        for (const Triangulation& t : triangulations) marks.push_back(t.marker(command.half, {}));
        edges =
            triangulation_texts
                .emplace(sides,
                         TimedText([&](std::uint64_t t) { return triangulation_scene(marks, t); }))
                .first;
      }
      channels.write(triangulation_ch, ns, edges->second.at(ns));
    }

    // Paths, targets, and the triangle of the assistant's triangulation that holds the ball (the
    // one its place is blended from).
    std::vector<PlanMarker> plans;
    std::vector<TargetMarker> targets;
    for (TeamColor team : traced) {
      if (!traces[team]) continue;
      for (const RobotTrace& r : traces[team]->robots) {
        if (!r.present) continue;
        for (std::size_t k = 0; k < r.rrt_calls.size(); ++k)
          plans.push_back({team, r.robot_id, r.rrt_calls[k].path_m, k + 1 == r.rrt_calls.size()});
        targets.push_back({team, r.robot_id, r.target_m});
      }
    }
    channels.write(plans_ch, ns, with_entities(plans_scene(plans, targets, ns), ball_triangles));

    if (trees_ch != 0) {
      std::vector<TreeMarker> trees;
      for (const auto& [team, trace] : regenerated) {
        ++summary.regenerated_ticks;
        if (traces.count(team) && traces[team] && first_difference(*traces[team], *trace))
          ++summary.regenerated_mismatches;
        for (const RobotTrace& r : trace->robots)
          for (std::size_t k = 0; k < r.rrt_calls.size(); ++k)
            trees.push_back({team, r.robot_id, static_cast<int>(k), r.rrt_calls[k].tree_vertex_m,
                             r.rrt_calls[k].tree_edge});
      }
      channels.write(trees_ch, ns, rrt_trees_scene(trees, ns));
    }

    channels.write(referee_ch, ns, referee_message(frame.number, command));

    for (TeamColor team : traced) {
      if (!traces[team]) continue;
      const TickTrace& trace = *traces[team];
      const std::string t = to_string(team);
      for (const RoleSwitch& s : trace.switches)
        channels.write(events_ch, ns,
                       log_message(LogLevel::Info, "coach." + t,
                                   fmt::format("{} robot {}: {} -> {}: {}", t, s.robot_id,
                                               to_string(s.from), to_string(s.to), s.reason),
                                   ns));
      channels.write(roles_ch[team], ns, team_roles_message(trace));
      channels.write(timing_ch[team], ns, tick_timing_message(trace, options.budget_ns));
      const auto config = configs.find(team);
      for (const RobotTrace& r : trace.robots) {
        std::uint16_t& ch = behaviour_ch[{team, r.robot_id}];
        if (ch == 0)
          ch = channels.get(fmt::format("/{}/robot{}/behaviour", t, r.robot_id),
                            kRobotBehaviourSchema,
                            {{"team", t}, {"robot", std::to_string(r.robot_id)}});
        const bt::TreeDefinition* tree =
            config == configs.end() ? nullptr
                                    : config->second->trees[static_cast<int>(r.role)].get();
        channels.write(ch, ns, robot_behaviour_message(frame.number, r, tree));
      }
    }
  });
  // Events after the last frame (the end of the match is recorded at the frame after it), inside
  // the window, at the last frame's time: log times never go back.
  for (; next_event < events.size(); ++next_event)
    if (summary.frames > 0 && events[next_event].time_s <= to_s)
      write_event(events[next_event], last_ns);
  if (summary.frames == 0)
    throw std::runtime_error(
        options.from_s || options.to_s
            ? fmt::format("{}: no frame between {} s and {} s", log_path, from_s, to_s)
            : fmt::format("{}: no frame to export", log_path));

  summary.mcap = writer.finish();
  summary.channels = channels.summaries();
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace vsss::mcap

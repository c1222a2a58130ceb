#include "view/viewer_api.h"

#include <fmt/core.h>

#include <charconv>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "core/clock/clock.h"
#include "core/planning/ball_prediction.h"
#include "view/page_assets.h"

namespace vsss::view {

namespace {

using nlohmann::ordered_json;

// What the page draws of the ball's future: the straight roll, at constant speed and without
// bounces, that the strategy's "Predictive RRT to Ball" assumes, sampled every 50 ms for 1 s.
constexpr double kPredictionHorizonS = 1.0;
constexpr double kPredictionStepS = 0.05;

// A request refused, with the status and message to answer.
struct Refusal {
  int status;
  std::string message;
};

// The query's parameters, each checked against what the endpoint takes.
class Query {
 public:
  Query(const QueryParams& params, std::initializer_list<const char*> allowed) {
    check_size(params);
    for (const auto& [name, value] : params) {
      bool known = false;
      for (const char* a : allowed) known = known || name == a;
      if (!known) throw Refusal{400, fmt::format("unknown parameter '{}'", printable(name))};
      if (!values_.emplace(name, value).second)
        throw Refusal{400, fmt::format("parameter '{}' given twice", printable(name))};
    }
  }

  std::optional<std::int64_t> integer(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    const std::string& s = it->second;
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      throw Refusal{400, fmt::format("{}={} is not a whole number", name, printable(s))};
    return v;
  }
  std::int64_t required_integer(const std::string& name) const {
    if (const auto v = integer(name)) return *v;
    throw Refusal{400, fmt::format("parameter '{}' is missing", name)};
  }
  std::optional<TeamColor> team(const std::string& name = "team") const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    if (const auto c = team_color_from_string(it->second)) return c;
    throw Refusal{400, fmt::format("team={} is not 'yellow' or 'blue'", printable(it->second))};
  }
  bool flag(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return false;
    if (it->second == "1" || it->second == "true") return true;
    if (it->second == "0" || it->second == "false") return false;
    throw Refusal{400, fmt::format("{}={} is not 0 or 1", name, printable(it->second))};
  }

  static void check_size(const QueryParams& params) {
    std::size_t bytes = 0;
    for (const auto& [name, value] : params) bytes += name.size() + value.size() + 2;
    if (bytes > kMaxQueryBytes)
      throw Refusal{414, fmt::format("the query is longer than {} bytes", kMaxQueryBytes)};
  }

  // A value quoted in a message: at most 40 bytes, each outside printable ASCII as '?', so that an
  // error never echoes a huge or binary query back, nor bytes that are not UTF-8 (which JSON
  // cannot hold: the answer itself would fail).
  static std::string printable(const std::string& s) {
    std::string out;
    for (char c : s.substr(0, 40)) {
      const auto b = static_cast<unsigned char>(c);
      out += b < 0x20 || b >= 0x7f ? '?' : c;
    }
    if (s.size() > 40) out += "...";
    return out;
  }

 private:
  std::map<std::string, std::string> values_;
};

ordered_json vec(Vec2 v) {
  return ordered_json::array({v.x, v.y});
}

ApiResponse json_response(std::string body) {
  return {200, "application/json", std::move(body)};
}

// The frame asked for, checked to be one the log holds.
std::int64_t frame_in_log(const LogSnapshot& s, std::int64_t frame) {
  if (s.last_frame < s.first_frame) throw Refusal{404, "the log holds no complete frame yet"};
  if (frame < s.first_frame || frame > s.last_frame)
    throw Refusal{404, fmt::format("frame {} is outside the log (frames {} to {})", frame,
                                   s.first_frame, s.last_frame)};
  return frame;
}

const replay::TeamInfo& team_in_log(const LoadedLog& log, TeamColor c) {
  for (const replay::TeamInfo& t : log.reader().metadata().teams)
    if (t.color == c) return t;
  throw Refusal{404, fmt::format("the log has no {} team", to_string(c))};
}

ordered_json ball_prediction(const LoadedLog& log, const replay::FrameInspection& f) {
  ordered_json points = ordered_json::array();
  if (!f.ball.seen || !f.ball.has_velocity) return points;
  const FieldGeometry& field = log.reader().metadata().field;
  for (double t = 0.0; t <= kPredictionHorizonS + 1e-9; t += kPredictionStepS)
    points.push_back(
        vec(predict_ball(field, f.ball.position_m, f.ball.velocity_mps, t, 0.0, false).position_m));
  return points;
}

// A frame as the page draws it: the inspection (what `inspect --json` prints) and what the page
// needs beside it: the ball's predicted roll and the side each team defended at this frame.
std::string frame_body(const LoadedLog& log, std::int64_t frame,
                       const replay::InspectionRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  const replay::FrameInspection f = log.inspector().inspect(frame, request);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ordered_json sides = ordered_json::object();
  for (const replay::TeamInfo& t : log.reader().metadata().teams)
    sides[to_string(t.color)] = t.defends_positive_x_in(f.referee.half);
  return "{\"inspection\":" + replay::inspection_json(f, wall_s) +
         ",\"ball_prediction_m\":" + ball_prediction(log, f).dump() +
         ",\"defends_positive_x\":" + sides.dump() + "}";
}

replay::InspectionRequest frame_request(const LoadedLog& log) {
  replay::InspectionRequest r;
  r.budget_ns = log.budget_ns();
  return r;
}

ordered_json extent_json(const LogSnapshot& s) {
  return {{"first_frame", s.first_frame},
          {"last_frame", s.last_frame},
          {"frames", s.frame_count},
          // As `replay info` counts it: the match time up to the end of the last frame.
          {"duration_s",
           s.frame_count > 0 ? static_cast<double>(s.last_frame + 1) / kCameraRateHz : 0.0}};
}

ApiResponse match(const LogSnapshot& s, const Query&) {
  const LoadedLog& log = *s.base;
  const auto& r = log.reader();
  const replay::MatchMetadata& m = r.metadata();
  ordered_json j;
  j["log"] = r.path();
  j["follow"] = s.follows;
  j.update(extent_json(s));
  j["frame_rate_hz"] = kCameraRateHz;
  j["budget_ms"] = ns_to_ms(log.budget_ns());
  j["field"] = ordered_json::parse(field_geometry_to_json(m.field));
  j["teams"] = ordered_json::array();
  for (const replay::TeamInfo& t : m.teams)
    j["teams"].push_back({{"color", to_string(t.color)},
                          {"name", t.name},
                          {"kind", t.kind.name()},
                          {"runs_strategy", t.runs_strategy()},
                          {"traced", r.traced(t.color)},
                          {"defends_positive_x", t.defends_positive_x},
                          {"swaps_sides_at_half", t.swaps_sides_at_half}});
  return json_response(j.dump());
}

// A frame inside the log's range that its file lost (damage: the timeline's gaps).
void require_readable(const LoadedLog& log, std::int64_t frame) {
  if (!log.reader().frame(frame))
    throw Refusal{404, fmt::format("frame {} is not in the log: it was lost to damage", frame)};
}

ApiResponse frame(const LogSnapshot& s, const Query& q) {
  const std::int64_t n = frame_in_log(s, q.required_integer("frame"));
  require_readable(s.holding(n), n);
  return json_response(frame_body(s.holding(n), n, frame_request(s.holding(n))));
}

ApiResponse frames(const LogSnapshot& s, const Query& q) {
  const std::int64_t first = frame_in_log(s, q.required_integer("first"));
  const std::int64_t count = q.integer("count").value_or(1);
  if (count < 1 || count > kMaxFramesPerRequest)
    throw Refusal{400,
                  fmt::format("count={} is not between 1 and {}", count, kMaxFramesPerRequest)};
  const std::int64_t last = std::min(first + count - 1, s.last_frame);
  std::string body = "{\"frames\":[";
  bool any = false;
  for (std::int64_t n = first; n <= last; ++n) {
    const LoadedLog& log = s.holding(n);
    if (!log.reader().frame(n)) continue;  // lost to damage: the timeline lists it as a gap
    if (any) body += ',';
    body += frame_body(log, n, frame_request(log));
    any = true;
  }
  return json_response(body + "]}");
}

ApiResponse rrt(const LogSnapshot& s, const Query& q) {
  const std::int64_t n = frame_in_log(s, q.required_integer("frame"));
  const LoadedLog& log = s.holding(n);
  require_readable(log, n);
  replay::InspectionRequest r = frame_request(log);
  r.regenerate_trees = true;
  if (const auto team = q.team()) {
    team_in_log(log, *team);
    r.teams = {*team};
  }
  return json_response(frame_body(log, n, r));
}

ApiResponse trees(const LoadedLog& log, const Query& q) {
  const auto team = q.team();
  if (!team) throw Refusal{400, "parameter 'team' is missing"};
  team_in_log(log, *team);
  const auto config = log.inspector().config(*team);
  if (!config)
    throw Refusal{404,
                  fmt::format("the {} team has no behaviour trees in the log", to_string(*team))};
  ordered_json j;
  j["team"] = to_string(*team);
  j["roles"] = ordered_json::object();
  for (Role role : {Role::Goalkeeper, Role::Main, Role::Assistant}) {
    const auto& tree = config->trees[static_cast<int>(role)];
    if (!tree) continue;
    ordered_json nodes = ordered_json::array();
    for (const bt::NodeDefinition& n : tree->nodes)
      nodes.push_back({{"id", n.id},
                       {"parent", n.parent},
                       {"kind", bt::to_string(n.kind)},
                       {"type", n.type},
                       {"name", n.name},
                       {"path", n.path},
                       {"children", n.children}});
    j["roles"][to_string(role)] = {{"file", tree->file}, {"nodes", std::move(nodes)}};
  }
  return json_response(j.dump());
}

ordered_json positioning_json(const DelaunayPositioning* p) {
  if (!p) return nullptr;
  ordered_json samples = ordered_json::array();
  for (const PositioningSample& s : p->samples()) samples.push_back(vec(s.ball_m));
  return {{"ball_m", std::move(samples)}, {"triangles", p->triangles()}};
}

ApiResponse positioning(const LoadedLog& log, const Query& q) {
  const auto team = q.team();
  if (!team) throw Refusal{400, "parameter 'team' is missing"};
  team_in_log(log, *team);
  const auto config = log.inspector().config(*team);
  if (!config)
    throw Refusal{
        404, fmt::format("the {} team has no positioning samples in the log", to_string(*team))};
  ordered_json j;
  j["team"] = to_string(*team);
  j["frame"] = "team";  // positions in the team's frame: it attacks +x
  j["assistant"] = positioning_json(config->assistant_positions.get());
  j["main_wait"] = positioning_json(config->main_wait_positions.get());
  return json_response(j.dump());
}

}  // namespace

ApiResponse error_response(int status, const std::string& message) {
  // A message may quote what a damaged log holds: bytes that are not UTF-8 are replaced, not
  // thrown on (an error answer must not fail in turn).
  return {status, "application/json",
          ordered_json{{"error", message}, {"status", status}}.dump(
              -1, ' ', false, ordered_json::error_handler_t::replace)};
}

ApiResponse ViewerApi::get(const std::string& path, const QueryParams& params) const {
  try {
    if (path.rfind("/api/", 0) != 0) {
      // A page asset, by exact name: "/" is the page; no name holds a '/', so no path can
      // reach outside the assets, encoded or not.
      const PageAsset* asset =
          path.empty() || path[0] != '/'
              ? nullptr  // no path at all: httplib gives "" for a target such as "#x"
              : page_asset(path == "/" ? std::string_view("index.html")
                                       : std::string_view(path).substr(1));
      if (!asset) throw Refusal{404, fmt::format("no such page: {}", Query::printable(path))};
      Query::check_size(params);
      return {200, std::string(asset->content_type), std::string(asset->body)};
    }
    const std::string endpoint = path.substr(5);
    if (endpoint == "wait") {
      const Query q(params, {"after", "timeout_ms", "frame"});
      const std::int64_t after = q.required_integer("after");
      const std::int64_t timeout_ms = q.integer("timeout_ms").value_or(kMaxWaitMs);
      if (timeout_ms < 0 || timeout_ms > kMaxWaitMs)
        throw Refusal{400,
                      fmt::format("timeout_ms={} is not between 0 and {}", timeout_ms, kMaxWaitMs)};
      const bool with_frame = q.flag("frame");
      const auto s = source_.wait_for_frame_after(after, static_cast<int>(timeout_ms));
      ordered_json j = extent_json(*s);
      j["follow"] = s->follows;
      std::string body = j.dump();
      // The newest frame in the same answer: a live page draws it without another request.
      if (with_frame && s->last_frame > after && s->last_frame >= s->first_frame) {
        body.pop_back();
        body += ",\"newest\":" +
                frame_body(s->holding(s->last_frame), s->last_frame,
                           frame_request(s->holding(s->last_frame))) +
                "}";
      }
      return json_response(body);
    }
    const auto s = source_.snapshot();
    if (endpoint == "match") return match(*s, Query(params, {}));
    if (endpoint == "frame") return frame(*s, Query(params, {"frame"}));
    if (endpoint == "frames") return frames(*s, Query(params, {"first", "count"}));
    if (endpoint == "rrt") return rrt(*s, Query(params, {"frame", "team"}));
    if (endpoint == "timeline") {
      Query(params, {});
      return json_response(s->timeline_body());
    }
    if (endpoint == "timing") {
      Query(params, {});
      return json_response(s->timing_body());
    }
    if (endpoint == "summary") {
      Query(params, {});
      // As `replay info --json` gives it; while following, of the log as last loaded whole.
      return json_response(replay::log_summary_json(s->base->summary()));
    }
    if (endpoint == "trees") return trees(*s->base, Query(params, {"team"}));
    if (endpoint == "positioning") return positioning(*s->base, Query(params, {"team"}));
    throw Refusal{404, fmt::format("no such endpoint: {}", Query::printable(path))};
  } catch (const Refusal& r) {
    return error_response(r.status, r.message);
  } catch (const std::exception& e) {
    // A damaged row the reader could not give back, or a re-execution that failed.
    return error_response(500, e.what());
  }
}

}  // namespace vsss::view

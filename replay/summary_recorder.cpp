#include "replay/summary_recorder.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/clock/match_timing.h"

namespace vsss::replay::detail {

void SummaryRecorder::frame(std::int64_t number) {
  if (!frames_.empty() && number <= frames_.back()) in_order_ = false;
  frames_.push_back(number);
}

void SummaryRecorder::trace(TeamColor team, const TickTrace& t) {
  auto& v = traces_[team == TeamColor::Blue ? 0 : 1];
  if (!v.empty() && t.frame_number <= v.back().frame) in_order_ = false;
  TraceFacts f{t.frame_number,
               static_cast<std::int64_t>(t.switches.size()),
               0,
               0,
               -1,
               t.total_ns > kTickBudgetNs};
  for (const RobotTrace& r : t.robots)
    for (const RrtCall& call : r.rrt_calls) {
      ++f.rrt_calls;
      if (call.tree_vertices > 0) {
        ++f.rrt_trees;
        f.last_tree_frame = t.frame_number;
      }
    }
  v.push_back(f);
}

std::optional<std::string> SummaryRecorder::json() const {
  if (!in_order_) return std::nullopt;
  // As MatchLogReader finds it: the last frame at which every traced team has a trace.
  auto has_trace = [&](int team, std::int64_t frame) {
    const auto& v = traces_[team];
    auto it = std::lower_bound(v.begin(), v.end(), frame,
                               [](const TraceFacts& f, std::int64_t n) { return f.frame < n; });
    return it != v.end() && it->frame == frame;
  };
  std::int64_t first = 0, last = -1, count = 0;
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    bool complete = true;
    for (int team = 0; team < 2; ++team)
      if (!traces_[team].empty() && !has_trace(team, *it)) complete = false;
    if (!complete) continue;
    last = *it;
    first = frames_.front();
    count = static_cast<std::int64_t>(frames_.rend() - it);
    break;
  }
  nlohmann::ordered_json j;
  j["budget_ns"] = kTickBudgetNs;
  j["frames"] = count;
  j["first_frame"] = first;
  j["last_frame"] = last;
  for (int team = 0; team < 2; ++team) {
    std::int64_t traces = 0, switches = 0, calls = 0, trees = 0, over = 0, last_tree = -1;
    for (const TraceFacts& f : traces_[team]) {
      if (f.frame < first || f.frame > last) continue;
      ++traces;
      switches += f.switches;
      calls += f.rrt_calls;
      trees += f.rrt_trees;
      over += f.over_budget;
      if (f.last_tree_frame >= 0) last_tree = f.last_tree_frame;
    }
    j["traces"][to_string(static_cast<TeamColor>(team))] = {
        {"traces", traces},   {"switches", switches}, {"rrt_calls", calls},
        {"rrt_trees", trees}, {"over_budget", over},  {"last_tree_frame", last_tree}};
  }
  return j.dump();
}

bool apply_recorded_summary(const std::string& json, LogSummary& s) {
  try {
    const auto j = nlohmann::json::parse(json);
    if (j.at("budget_ns").get<std::int64_t>() != s.budget_ns) return false;
    LogSummary out = s;
    out.frames = j.at("frames").get<std::int64_t>();
    out.first_frame = j.at("first_frame").get<std::int64_t>();
    out.last_frame = j.at("last_frame").get<std::int64_t>();
    out.duration_s = out.frames > 0 ? static_cast<double>(out.last_frame + 1) / kCameraRateHz : 0.0;
    for (auto& [color, c] : out.traces) {
      const auto& t = j.at("traces").at(std::string(to_string(color)));
      c.traces = t.at("traces").get<std::int64_t>();
      c.switches = t.at("switches").get<std::int64_t>();
      c.rrt_calls = t.at("rrt_calls").get<std::int64_t>();
      c.rrt_trees = t.at("rrt_trees").get<std::int64_t>();
      c.over_budget = t.at("over_budget").get<std::int64_t>();
      c.last_tree_frame = t.at("last_tree_frame").get<std::int64_t>();
    }
    s = std::move(out);
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace vsss::replay::detail

#include "replay/step_session.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>

#include "core/clock/clock.h"
#include "core/saturating.h"
#include "replay/inspection_text.h"
#include "replay/reexecution.h"

namespace vsss::replay {

namespace {

// How many values a step command takes after it; none for a word that is no command.
std::optional<int> values_taken(const std::string& cmd) {
  if (cmd == "tree") return 2;
  if (cmd == "n" || cmd == "p" || cmd == "g" || cmd == "t") return 1;
  for (const char* c : {"q", "quit", "exit", "h", "help", "?", "s", "e", "b", "f"})
    if (cmd == c) return 0;
  return std::nullopt;
}

constexpr const char* kHelp =
    "commands:\n"
    "  n [K]          next frame (K frames on)        p [K]   previous frame (K back)\n"
    "  g FRAME        go to a frame                   t SECONDS  go to a match time\n"
    "  s              next role switch                e       next goal or foul\n"
    "  b              next tick over the budget       f       the current frame again\n"
    "  tree ROBOT [yellow|blue]   a robot's behaviour tree with this frame's statuses\n"
    "  h              this help                       q       quit\n";

std::optional<std::int64_t> parse_int(const std::string& s) {
  std::int64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_double(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

StepSession::StepSession(const MatchLogReader& log, std::int64_t budget_ns)
    : log_(log), inspector_(log), budget_ns_(budget_ns) {
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
    if (log.trace(c, log.last_frame())) teams_.push_back(c);
  log.for_each_frame([&](const Frame& f) { frames_.push_back(f.number); });
  for (TeamColor c : teams_)
    log.for_each_trace(c, [&](const TickTrace& t) {
      if (!t.switches.empty()) switches_.push_back(t.frame_number);
      if (t.total_ns > budget_ns_) over_.push_back(t.frame_number);
    });
  for (const MatchEvent& e : log.events())
    if (e.kind == "goal" || e.kind == "foul") events_.push_back(e.frame);
  for (auto* v : {&switches_, &over_, &events_}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  if (!frames_.empty()) frame_ = frames_.front();
}

int StepSession::run(std::istream& in, std::ostream& out, const std::string& prompt) {
  out << fmt::format(
      "{} frames ({} to {}), {} role switches, {} goals and fouls, {} ticks over "
      "the {:.0f} ms budget; h for help\n",
      frames_.size(), log_.first_frame(), log_.last_frame(), switches_.size(), events_.size(),
      over_.size(), ns_to_ms(budget_ns_));
  if (frame_ >= 0) show(out);
  std::string line;
  for (;;) {
    out << prompt << std::flush;
    if (!std::getline(in, line)) break;
    if (!execute(line, out)) break;
  }
  return errors_;
}

bool StepSession::execute(const std::string& line, std::ostream& out) {
  std::istringstream words(line);
  std::string cmd, a, b, extra;
  words >> cmd >> a >> b >> extra;
  auto fail = [&](const std::string& what) {
    ++errors_;
    out << "error: " << what << " (h for help)\n";
    return true;
  };
  if (cmd.empty()) return true;
  // A word too many is a typo to point out, not to drop: "g 120 5" is not frame 120.
  if (const auto taken = values_taken(cmd)) {
    const std::string* surplus = *taken == 0 ? &a : *taken == 1 ? &b : &extra;
    if (!surplus->empty())
      return fail(fmt::format("{} takes {}; '{}' is one word too many", cmd,
                              *taken == 0   ? "no value"
                              : *taken == 1 ? "one value"
                                            : "at most two values",
                              *surplus));
  }
  if (cmd == "q" || cmd == "quit" || cmd == "exit") return false;
  if (cmd == "h" || cmd == "help" || cmd == "?") {
    out << kHelp;
    return true;
  }
  if (frames_.empty()) return fail("the log holds no complete frame");
  if (cmd == "n" || cmd == "p") {
    std::int64_t k = 1;
    if (!a.empty()) {
      const auto v = parse_int(a);
      if (!v || *v < 1) return fail("'" + a + "' is not a positive count");
      k = *v;
    }
    // Steps are over the frames the log holds, so a gap left by damage is stepped over.
    const auto it = std::lower_bound(frames_.begin(), frames_.end(), frame_);
    const auto at = static_cast<std::int64_t>(it - frames_.begin());
    const auto last = static_cast<std::int64_t>(frames_.size()) - 1;
    // k is typed by the user, up to INT64_MAX: the sum saturates (at - k cannot overflow).
    const std::int64_t to =
        cmd == "n" ? std::min(saturating_add(at, k), last) : std::max(at - k, std::int64_t{0});
    if (to == at) out << (cmd == "n" ? "(the last frame)\n" : "(the first frame)\n");
    move_to(frames_[static_cast<std::size_t>(to)], out);
    return true;
  }
  if (cmd == "g") {
    const auto v = parse_int(a);
    if (!v) return fail("g needs a frame number");
    if (*v < frames_.front() || *v > frames_.back())
      return fail(fmt::format("frame {} is outside {} to {}", *v, frames_.front(), frames_.back()));
    move_to(*v, out);
    return true;
  }
  if (cmd == "t") {
    const auto v = parse_double(a);
    if (!v) return fail("t needs a time in seconds");
    // The first frame at or after that time, by the frames' own times (live play is not exactly
    // 60 Hz), which grow with the frame number.
    const auto it = std::partition_point(frames_.begin(), frames_.end(), [&](std::int64_t f) {
      const auto fr = log_.frame(f);
      return fr && fr->time_s < *v;
    });
    move_to(it == frames_.end() ? frames_.back() : *it, out);
    return true;
  }
  if (cmd == "s") return next_in(switches_, "role switch", out), true;
  if (cmd == "e") return next_in(events_, "goal or foul", out), true;
  if (cmd == "b") return next_in(over_, "tick over the budget", out), true;
  if (cmd == "f") return show(out), true;
  if (cmd == "tree") {
    const auto robot = parse_int(a);
    // An id beyond int would be cut to another robot's.
    if (!robot || *robot < 0 || *robot > std::numeric_limits<int>::max())
      return fail("tree needs a robot id");
    if (teams_.empty()) return fail("the log holds no traces");
    TeamColor team = teams_.front();
    if (!b.empty()) {
      const auto c = team_color_from_string(b);
      if (!c) return fail("'" + b + "' is not yellow or blue");
      team = *c;
    }
    show_tree(out, team, static_cast<int>(*robot));
    return true;
  }
  return fail("unknown command '" + cmd + "'");
}

void StepSession::move_to(std::int64_t frame, std::ostream& out) {
  // A frame the log lacks (damage): the nearest one after it.
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), frame);
  frame_ = it == frames_.end() ? frames_.back() : *it;
  show(out);
}

void StepSession::next_in(const std::vector<std::int64_t>& frames, const char* what,
                          std::ostream& out) {
  const auto it = std::upper_bound(frames.begin(), frames.end(), frame_);
  if (it == frames.end()) {
    out << fmt::format("(no {} after frame {})\n", what, frame_);
    return;
  }
  move_to(*it, out);
}

FrameInspection StepSession::inspect() const {
  InspectionRequest request;
  request.teams = teams_;
  request.budget_ns = budget_ns_;
  return inspector_.inspect(frame_, request);
}

void StepSession::show(std::ostream& out) const {
  if (!log_.frame(frame_)) {
    out << fmt::format("frame {}: unreadable\n", frame_);
    return;
  }
  out << inspection_summary_text(inspect());
}

void StepSession::show_tree(std::ostream& out, TeamColor team, int robot) const {
  if (!log_.frame(frame_)) {
    out << fmt::format("frame {}: unreadable\n", frame_);
    return;
  }
  InspectionRequest request;
  request.teams = {team};
  request.robot = robot;
  out << robot_tree_text(inspector_.inspect(frame_, request), team, robot);
}

}  // namespace vsss::replay

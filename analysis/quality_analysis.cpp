#include "analysis/quality_analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>

#include "analysis/quality_analysis_builder.h"
#include "analysis/table_cells.h"
#include "core/geometry/angle.h"

namespace vsss::analysis {

namespace {

constexpr double kEps = 1e-9;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TeamColor team_of_order(int order) {
  return order == 0 ? TeamColor::Yellow : TeamColor::Blue;
}

// A span of `seconds` in frames (at least one).
int frames_in(double seconds, double period_s) {
  return std::max(1, static_cast<int>(std::lround(seconds / period_s)));
}

// How far the robot's square body is from touching a wall (negative: into it). The walls: the
// side walls, the end walls beside the goal mouth, the corner triangles and, for a robot whose
// centre is past the goal line, the goal's back and sides. The body reaches half its side times
// (|cos| + |sin|) of its heading toward a wall along x or y, and likewise toward a diagonal.
double wall_gap_m(const FieldGeometry& f, Vec2 p, double heading_rad) {
  const double a = f.robot_size_m / 2.0;
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  const double extent = a * (std::abs(c) + std::abs(s));
  const double ax = std::abs(p.x), ay = std::abs(p.y);
  const double hl = f.half_length_m(), hw = f.half_width_m(), mouth = f.goal_width_m / 2.0;
  double gap = hw - ay - extent;
  if (ax <= hl) {
    if (ay + extent > mouth) gap = std::min(gap, hl - ax - extent);
  } else {
    gap = std::min({gap, hl + f.goal_depth_m - ax - extent, mouth - ay - extent});
  }
  // The corner triangle's hypotenuse |x| + |y| = hl + hw - leg, its normal along (sx, sy).
  const double sx = p.x < 0 ? -1.0 : 1.0, sy = p.y < 0 ? -1.0 : 1.0;
  const double diagonal =
      a * (std::abs(c * sx + s * sy) + std::abs(c * sy - s * sx)) / std::numbers::sqrt2;
  return std::min(gap, (hl + hw - f.corner_triangle_m - ax - ay) / std::numbers::sqrt2 - diagonal);
}

// Prefix sums of one robot's samples over the frames, for least-squares slopes and means over
// windows of frames in O(1). k is the frame number less that of the first frame of the sample's
// segment: a window never spans two segments, and small k keep the sums exact enough.
class WindowSums {
 public:
  explicit WindowSums(std::size_t frames) {
    for (auto* v : {&n_, &k_, &kk_, &x_, &kx_, &y_, &ky_}) {
      v->reserve(frames + 1);
      v->push_back(0.0);
    }
  }
  void add(bool valid, double k, Vec2 p) {
    if (!valid) k = 0.0, p = {};
    n_.push_back(n_.back() + (valid ? 1.0 : 0.0));
    k_.push_back(k_.back() + k);
    kk_.push_back(kk_.back() + k * k);
    x_.push_back(x_.back() + p.x);
    kx_.push_back(kx_.back() + k * p.x);
    y_.push_back(y_.back() + p.y);
    ky_.push_back(ky_.back() + k * p.y);
  }
  // Over the frames [a, b] (indices, inclusive).
  double count(int a, int b) const { return sum(n_, a, b); }
  Vec2 mean(int a, int b) const {
    const double n = count(a, b);
    return {sum(x_, a, b) / n, sum(y_, a, b) / n};
  }
  // Per frame; nullopt with fewer than min_count samples.
  std::optional<Vec2> slope(int a, int b, double min_count) const {
    const double n = count(a, b);
    if (n < std::max(min_count, 2.0)) return std::nullopt;
    const double sk = sum(k_, a, b), denom = n * sum(kk_, a, b) - sk * sk;
    if (denom <= 0.0) return std::nullopt;
    return Vec2{(n * sum(kx_, a, b) - sk * sum(x_, a, b)) / denom,
                (n * sum(ky_, a, b) - sk * sum(y_, a, b)) / denom};
  }

 private:
  static double sum(const std::vector<double>& v, int a, int b) {
    return v[static_cast<std::size_t>(b) + 1] - v[static_cast<std::size_t>(a)];
  }
  std::vector<double> n_, k_, kk_, x_, kx_, y_, ky_;
};

// Counts the flips of a direction between beyond +threshold and beyond -threshold: a value
// between the two keeps the direction it had, so noise around 0 never counts.
class ReversalCounter {
 public:
  explicit ReversalCounter(double threshold) : threshold_(threshold) {}
  void reset() { direction_ = 0; }
  void add(double v) {
    const int d = v > threshold_ ? 1 : v < -threshold_ ? -1 : 0;
    if (d == 0) return;
    if (direction_ == -d) ++count_;
    direction_ = d;
  }
  int count() const { return count_; }

 private:
  double threshold_;
  int direction_ = 0;
  int count_ = 0;
};

// One robot over the frames: where it was in play, cut into segments (a run of play frames
// without a stop, a gap in the log or a vision jump; a frame without the robot does not cut).
struct Track {
  int order = 0, id = 0;
  std::vector<char> valid;  // in play and seen
  std::vector<Vec2> position_m;
  std::vector<double> heading_rad;
  std::vector<int> seg;  // -1 where not valid
  std::vector<int> seg_first, seg_last;
  std::vector<double> still_mps;  // speed over the still window; NaN when too few samples
  // From the traces: the command of the frame, if its trace has the robot present.
  std::vector<char> commanded;
  std::vector<double> forward_radps;
  std::vector<char> moving;  // a wheel faster than stuck_command_radps
};

// A jam being followed over consecutive play frames.
struct OpenJam {
  int first = 0, last = 0;                // frame indices
  std::set<std::pair<int, int>> current;  // the group that continued it at `last`
  std::set<std::pair<int, int>> robots;   // every robot it has had
  Vec2 place_sum;
  int samples = 0;
};

RobotSpread spread(const std::vector<double>& values) {
  RobotSpread s;
  if (values.empty()) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

}  // namespace

QualityAnalysisBuilder::QualityAnalysisBuilder(const AnalysisOptions& options,
                                               const FieldGeometry& field, double frame_period_s)
    : options_(options),
      field_(field),
      period_s_(frame_period_s > 0.0 ? frame_period_s : kCameraPeriodS) {}

void QualityAnalysisBuilder::add_frame(const Frame& f) {
  if (!frames_.empty() && f.number <= frames_.back().number) return;
  frames_.push_back(
      {f.number, f.time_s, f.ball.seen && f.ball.position_m.is_finite(), f.ball.position_m});
  const std::size_t n = frames_.size();
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
    for (const RobotObservation& r : f.team(c)) {
      std::vector<RobotRow>& rows = robots_[{team_order(c), r.id}];
      if (rows.size() >= n) continue;  // an id listed twice: the first counts
      rows.resize(n - 1);              // unseen in the frames it was absent from
      const bool seen =
          r.seen && r.pose.position_m.is_finite() && std::isfinite(r.pose.heading_rad);
      rows.push_back({seen, r.pose.position_m, r.pose.heading_rad});
    }
}

void QualityAnalysisBuilder::add_referee(std::int64_t frame, const RefereeCommand& command) {
  referee_.emplace_back(frame, command.foul);
}

void QualityAnalysisBuilder::add_trace(TeamColor team, const TickTrace& trace) {
  const int order = team_order(team);
  if (order > 1) return;
  traced_[static_cast<std::size_t>(order)] = true;
  for (const RobotTrace& r : trace.robots) {
    const double l = r.command.left_radps, rr = r.command.right_radps;
    commands_[{order, r.robot_id}].push_back(
        {trace.frame_number, r.present, (l + rr) / 2.0, std::max(std::abs(l), std::abs(rr))});
  }
}

QualityAnalysis QualityAnalysisBuilder::finish() const {
  const AnalysisOptions& o = options_;
  const int n = static_cast<int>(frames_.size());
  const auto at = [](auto& v, int i) -> auto& {
    return v[static_cast<std::size_t>(i)];
  };
  QualityAnalysis out;

  // Play: the GAME_ON frames, in stretches of consecutive frames.
  std::vector<std::pair<std::int64_t, vsss::Foul>> referee = referee_;
  std::stable_sort(referee.begin(), referee.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> stretch(static_cast<std::size_t>(n), -1);
  {
    std::size_t next = 0;
    vsss::Foul in_force =
        vsss::Foul::Halt;  // before the first command, as MatchLogReader::referee_at
    int id = -1;
    for (int i = 0; i < n; ++i) {
      for (; next < referee.size() && referee[next].first <= at(frames_, i).number; ++next)
        in_force = referee[next].second;
      if (!referee.empty() && in_force != vsss::Foul::GameOn) continue;
      const bool continues = i > 0 && at(stretch, i - 1) >= 0 &&
                             at(frames_, i).number == at(frames_, i - 1).number + 1;
      at(stretch, i) = continues ? id : ++id;
      ++out.game_on_frames;
    }
  }
  out.game_on_s = static_cast<double>(out.game_on_frames) * period_s_;
  const auto pct = [&](double s) { return out.game_on_s > 0 ? 100.0 * s / out.game_on_s : 0.0; };
  const auto per_min = [&](int count) {
    return out.game_on_s > 0 ? count * 60.0 / out.game_on_s : 0.0;
  };

  // Windows in frames: centred ones of 2h + 1 frames need h + 1 samples (so a segment's first
  // frame has its speed from the frames after it); stuck looks back w_stuck frames.
  const int h_reversal = std::max(1, frames_in(o.reversal_window_s, period_s_) / 2);
  const int h_still = std::max(1, frames_in(o.still_window_s, period_s_) / 2);
  const int h_smooth = frames_in(o.stuck_smoothing_s, period_s_) / 2;
  const int w_stuck = frames_in(o.stuck_window_s, period_s_);
  const double stuck_moving_needed = o.stuck_command_fraction * (w_stuck + 1) - kEps;
  const double stuck_seen_needed = (w_stuck + 1) / 2.0;

  std::vector<Track> tracks;
  for (const auto& [key, rows] : robots_) {
    Track t;
    t.order = key.first;
    t.id = key.second;
    const auto size = static_cast<std::size_t>(n);
    t.valid.assign(size, 0);
    t.position_m.assign(size, Vec2{});
    t.heading_rad.assign(size, 0.0);
    t.seg.assign(size, -1);
    t.still_mps.assign(size, kNaN);
    WindowSums sums(size);
    int previous = -1;
    for (int i = 0; i < n; ++i) {
      const bool valid =
          at(stretch, i) >= 0 && i < static_cast<int>(rows.size()) && at(rows, i).seen;
      if (valid) {
        const RobotRow& r = at(rows, i);
        bool fresh = previous < 0 || at(stretch, previous) != at(stretch, i);
        if (!fresh) {
          const double dt =
              static_cast<double>(at(frames_, i).number - at(frames_, previous).number) * period_s_;
          // A step faster than any robot is a vision jump, not travel.
          fresh = (r.position_m - at(t.position_m, previous)).norm() >
                  o.max_robot_speed_mps * dt + kEps;
        }
        if (fresh) {
          t.seg_first.push_back(i);
          t.seg_last.push_back(i);
        }
        t.seg_last.back() = i;
        at(t.seg, i) = static_cast<int>(t.seg_first.size()) - 1;
        at(t.valid, i) = 1;
        at(t.position_m, i) = r.position_m;
        at(t.heading_rad, i) = r.heading_rad;
        previous = i;
      }
      const double k =
          valid
              ? static_cast<double>(at(frames_, i).number - at(frames_, t.seg_first.back()).number)
              : 0.0;
      sums.add(valid, k, valid ? at(rows, i).position_m : Vec2{});
    }
    if (previous < 0) continue;  // never seen in play

    // The velocity over the 2h + 1 frames centred on i, inside i's segment.
    const auto velocity = [&](int i, int h) -> std::optional<Vec2> {
      const int s = at(t.seg, i);
      auto v = sums.slope(std::max(i - h, at(t.seg_first, s)), std::min(i + h, at(t.seg_last, s)),
                          h + 1.0);
      if (v) *v = *v / period_s_;
      return v;
    };

    RobotQuality q;
    q.team = team_of_order(t.order);
    q.robot_id = t.id;
    ReversalCounter travel(o.reversal_speed_mps);
    int last_seg = -1;
    std::int64_t seen = 0, near_ball = 0, wall = 0;
    std::vector<Vec2> smooth(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      if (!at(t.valid, i)) continue;
      ++seen;
      const Vec2 p = at(t.position_m, i);
      const double heading = at(t.heading_rad, i);
      const int s = at(t.seg, i);
      if (s != last_seg) {
        travel.reset();
        last_seg = s;
      }
      if (auto v = velocity(i, h_reversal)) travel.add(v->dot(Vec2::from_polar(1.0, heading)));
      if (auto v = velocity(i, h_still)) at(t.still_mps, i) = v->norm();
      const FrameRow& f = at(frames_, i);
      if (f.ball_seen && (p - f.ball_m).norm() <= o.near_ball_m + kEps &&
          at(t.still_mps, i) < o.still_speed_mps)
        ++near_ball;
      if (wall_gap_m(field_, p, heading) <= o.wall_margin_m + kEps) ++wall;
      at(smooth, i) = sums.mean(std::max(i - h_smooth, at(t.seg_first, s)),
                                std::min(i + h_smooth, at(t.seg_last, s)));
    }
    q.seen_s = static_cast<double>(seen) * period_s_;
    q.reversals = travel.count();
    q.reversals_per_min = per_min(q.reversals);
    q.stationary_near_ball_s = static_cast<double>(near_ball) * period_s_;
    q.stationary_near_ball_pct = pct(q.stationary_near_ball_s);
    q.wall_s = static_cast<double>(wall) * period_s_;
    q.wall_pct = pct(q.wall_s);

    if (at(traced_, t.order)) {
      // The command of each frame: the last trace of that frame that has the robot.
      t.commanded.assign(size, 0);
      t.forward_radps.assign(size, 0.0);
      t.moving.assign(size, 0);
      if (auto it = commands_.find(key); it != commands_.end()) {
        std::vector<CommandRow> sorted = it->second;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [](const auto& a, const auto& b) { return a.frame < b.frame; });
        std::size_t c = 0;
        for (int i = 0; i < n; ++i) {
          const std::int64_t number = at(frames_, i).number;
          for (; c < sorted.size() && sorted[c].frame <= number; ++c) {
            if (sorted[c].frame != number || !sorted[c].present) continue;
            at(t.commanded, i) = 1;
            at(t.forward_radps, i) = sorted[c].forward_radps;
            at(t.moving, i) = sorted[c].fastest_wheel_radps > o.stuck_command_radps;
          }
        }
      }

      // Commanded reversals, in play, reset at every frame without a command or play.
      ReversalCounter commanded(o.reversal_command_radps);
      for (int i = 0; i < n; ++i) {
        const bool continues = at(stretch, i) >= 0 && at(t.commanded, i) &&
                               (i == 0 || at(stretch, i - 1) == at(stretch, i));
        if (!continues) commanded.reset();
        if (at(stretch, i) >= 0 && at(t.commanded, i)) commanded.add(at(t.forward_radps, i));
      }
      q.commanded_reversals = commanded.count();
      q.commanded_reversals_per_min = per_min(commanded.count());

      // Stuck: every frame of a window ending at i in which the robot stayed put (smoothed
      // position and heading) while commanded to move.
      std::vector<int> moving_prefix(size + 1, 0);
      for (int i = 0; i < n; ++i)
        at(moving_prefix, i + 1) = at(moving_prefix, i) + (at(t.moving, i) ? 1 : 0);
      std::vector<char> stuck(size, 0);
      int marked_to = -1;
      for (int i = 0; i < n; ++i) {
        if (!at(t.valid, i)) continue;
        const int a = i - w_stuck;
        if (a < at(t.seg_first, at(t.seg, i))) continue;  // not tracked in play for the window
        if (at(moving_prefix, i + 1) - at(moving_prefix, a) < stuck_moving_needed) continue;
        if (sums.count(a, i) < stuck_seen_needed) continue;
        int ref = a;
        while (!at(t.valid, ref)) ++ref;
        const Vec2 from = at(smooth, ref);
        const double heading = at(t.heading_rad, ref);
        bool put = true;
        for (int j = ref + 1; j <= i && put; ++j)
          put = !at(t.valid, j) || ((at(smooth, j) - from).norm() <= o.stuck_max_travel_m + kEps &&
                                    std::abs(wrap_angle_rad(at(t.heading_rad, j) - heading)) <=
                                        o.stuck_max_turn_rad + kEps);
        if (!put) continue;
        for (int j = std::max(a, marked_to + 1); j <= i; ++j) at(stuck, j) = at(t.valid, j);
        marked_to = i;
      }
      q.stuck_s = static_cast<double>(std::count(stuck.begin(), stuck.end(), 1)) * period_s_;
      q.stuck_pct = pct(*q.stuck_s);
    }
    out.robots.push_back(q);
    tracks.push_back(std::move(t));
  }

  // Jams: each play frame, the still robots linked by proximity; a group of two or more
  // continues an open jam whose group of the frame before shares a robot with it, or opens one.
  std::vector<OpenJam> open;
  const auto close = [&](const OpenJam& j) {
    const double duration =
        static_cast<double>(at(frames_, j.last).number - at(frames_, j.first).number + 1) *
        period_s_;
    if (duration < o.jam_min_duration_s - kEps) return;
    JamEpisode e;
    e.first_frame = at(frames_, j.first).number;
    e.last_frame = at(frames_, j.last).number;
    e.start_s = at(frames_, j.first).time_s;
    e.duration_s = duration;
    for (const auto& [order, id] : j.robots) e.robots.push_back({team_of_order(order), id});
    e.place_m = j.place_sum / static_cast<double>(j.samples);
    out.jams.push_back(std::move(e));
  };
  std::vector<int> still, parent;
  for (int i = 0; i < n; ++i) {
    const bool continues = i > 0 && at(stretch, i) >= 0 && at(stretch, i - 1) == at(stretch, i);
    if (!continues) {
      for (const OpenJam& j : open) close(j);
      open.clear();
    }
    if (at(stretch, i) < 0) continue;
    still.clear();
    for (int r = 0; r < static_cast<int>(tracks.size()); ++r)
      if (at(at(tracks, r).valid, i) && at(at(tracks, r).still_mps, i) < o.jam_speed_mps)
        still.push_back(r);
    if (still.size() < 2) continue;
    // Groups: connected components of "within jam_distance_m" (union-find over a few robots).
    parent.resize(still.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int a) {
      while (at(parent, a) != a) a = at(parent, a);
      return a;
    };
    for (int a = 0; a < static_cast<int>(still.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(still.size()); ++b) {
        const Vec2 pa = at(at(tracks, at(still, a)).position_m, i);
        const Vec2 pb = at(at(tracks, at(still, b)).position_m, i);
        if ((pa - pb).norm() <= o.jam_distance_m + kEps) at(parent, root(b)) = root(a);
      }
    for (int g = 0; g < static_cast<int>(still.size()); ++g) {
      if (root(g) != g) continue;
      std::set<std::pair<int, int>> members;
      Vec2 centre;
      for (int m = 0; m < static_cast<int>(still.size()); ++m)
        if (root(m) == g) {
          const Track& t = at(tracks, at(still, m));
          members.insert({t.order, t.id});
          centre += at(t.position_m, i);
        }
      if (members.size() < 2) continue;
      centre = centre / static_cast<double>(members.size());
      // The open jams whose group of the frame before shares a robot with this group become
      // one, continued by it. When a group splits, its first part (in robot order) continues the
      // jam and the others start jams of their own.
      OpenJam joined{i, i, members, members, centre, 1};
      for (auto it = open.begin(); it != open.end();) {
        const bool shares =
            it->last == i - 1 && std::any_of(it->current.begin(), it->current.end(),
                                             [&](const auto& r) { return members.count(r) > 0; });
        if (!shares) {
          ++it;
          continue;
        }
        joined.first = std::min(joined.first, it->first);
        joined.robots.insert(it->robots.begin(), it->robots.end());
        joined.place_sum += it->place_sum;
        joined.samples += it->samples;
        it = open.erase(it);
      }
      open.push_back(std::move(joined));
    }
    for (auto it = open.begin(); it != open.end();) {
      if (it->last == i) {
        ++it;
        continue;
      }
      close(*it);
      it = open.erase(it);
    }
  }
  for (const OpenJam& j : open) close(j);
  std::sort(out.jams.begin(), out.jams.end(), [](const JamEpisode& a, const JamEpisode& b) {
    return a.first_frame != b.first_frame ? a.first_frame < b.first_frame
                                          : a.last_frame < b.last_frame;
  });
  for (const JamEpisode& e : out.jams)
    for (const JamRobot& r : e.robots)
      for (RobotQuality& q : out.robots)
        if (q.team == r.team && q.robot_id == r.robot_id) {
          ++q.jams;
          q.jam_s += e.duration_s;
        }

  for (int order = 0; order < 2; ++order) {
    const TeamColor c = team_of_order(order);
    TeamQuality team;
    team.team = c;
    team.traced = at(traced_, order);
    std::vector<double> reversals, commanded, near_ball, stuck, wall;
    for (const RobotQuality& q : out.robots) {
      if (q.team != c) continue;
      ++team.robots;
      reversals.push_back(q.reversals_per_min);
      near_ball.push_back(q.stationary_near_ball_pct);
      wall.push_back(q.wall_pct);
      team.stationary_near_ball_s += q.stationary_near_ball_s;
      team.wall_s += q.wall_s;
      if (q.commanded_reversals_per_min) commanded.push_back(*q.commanded_reversals_per_min);
      if (q.stuck_s) {
        stuck.push_back(*q.stuck_pct);
        team.stuck_s = team.stuck_s.value_or(0.0) + *q.stuck_s;
      }
    }
    if (team.robots == 0) continue;
    team.reversals_per_min = spread(reversals);
    team.stationary_near_ball_pct = spread(near_ball);
    team.wall_pct = spread(wall);
    if (team.traced) {
      team.commanded_reversals_per_min = spread(commanded);
      team.stuck_pct = spread(stuck);
      team.stuck_s = team.stuck_s.value_or(0.0);
    }
    for (const JamEpisode& e : out.jams)
      if (std::any_of(e.robots.begin(), e.robots.end(),
                      [&](const JamRobot& r) { return r.team == c; })) {
        ++team.jams;
        team.jam_s += e.duration_s;
      }
    out.teams.push_back(team);
  }
  return out;
}

std::vector<Table> tables(const QualityAnalysis& quality) {
  std::vector<Table> out;
  const auto opt = [](const std::optional<double>& v) { return v ? real_cell(*v) : Cell{}; };
  const auto opt_int = [](const std::optional<int>& v) { return v ? int_cell(*v) : Cell{}; };

  Table teams{"quality_teams",
              "Behaviour quality per team during GAME_ON: direction reversals a minute, shares of "
              "play time still near the ball, stuck and against a wall (mean and max over its "
              "robots), and jams",
              {"team", "robots", "game_on_s", "reversals_per_min_mean", "reversals_per_min_max",
               "commanded_reversals_per_min_mean", "commanded_reversals_per_min_max",
               "stationary_near_ball_pct_mean", "stationary_near_ball_pct_max",
               "stationary_near_ball_s", "stuck_pct_mean", "stuck_pct_max", "stuck_s",
               "wall_pct_mean", "wall_pct_max", "wall_s", "jams", "jam_s"},
              {}};
  for (const TeamQuality& t : quality.teams) {
    const auto& cr = t.commanded_reversals_per_min;
    const auto& st = t.stuck_pct;
    teams.rows.push_back(
        {team_cell(t.team), int_cell(t.robots), real_cell(quality.game_on_s),
         real_cell(t.reversals_per_min.mean), real_cell(t.reversals_per_min.max),
         cr ? real_cell(cr->mean) : Cell{}, cr ? real_cell(cr->max) : Cell{},
         real_cell(t.stationary_near_ball_pct.mean), real_cell(t.stationary_near_ball_pct.max),
         real_cell(t.stationary_near_ball_s), st ? real_cell(st->mean) : Cell{},
         st ? real_cell(st->max) : Cell{}, opt(t.stuck_s), real_cell(t.wall_pct.mean),
         real_cell(t.wall_pct.max), real_cell(t.wall_s), int_cell(t.jams), real_cell(t.jam_s)});
  }
  out.push_back(std::move(teams));

  Table robots{"quality_robots",
               "Behaviour quality per robot during GAME_ON (commanded figures and stuck only for "
               "a team with traces)",
               {"team", "robot", "seen_s", "reversals", "reversals_per_min", "commanded_reversals",
                "commanded_reversals_per_min", "stationary_near_ball_s", "stationary_near_ball_pct",
                "stuck_s", "stuck_pct", "wall_s", "wall_pct", "jams", "jam_s"},
               {}};
  for (const RobotQuality& r : quality.robots)
    robots.rows.push_back(
        {team_cell(r.team), int_cell(r.robot_id), real_cell(r.seen_s), int_cell(r.reversals),
         real_cell(r.reversals_per_min), opt_int(r.commanded_reversals),
         opt(r.commanded_reversals_per_min), real_cell(r.stationary_near_ball_s),
         real_cell(r.stationary_near_ball_pct), opt(r.stuck_s), opt(r.stuck_pct),
         real_cell(r.wall_s), real_cell(r.wall_pct), int_cell(r.jams), real_cell(r.jam_s)});
  out.push_back(std::move(robots));

  Table jams{"quality_jams",
             "Jams: two or more robots close together and all nearly still for at least a second",
             {"first_frame", "last_frame", "start_s", "duration_s", "robots", "x_m", "y_m"},
             {}};
  for (const JamEpisode& e : quality.jams) {
    std::vector<std::string> names;
    for (const JamRobot& r : e.robots)
      names.push_back(fmt::format("{} {}", to_string(r.team), r.robot_id));
    jams.rows.push_back({int_cell(e.first_frame), int_cell(e.last_frame), real_cell(e.start_s),
                         real_cell(e.duration_s),
                         text_cell(fmt::format("{}", fmt::join(names, "; "))),
                         real_cell(e.place_m.x), real_cell(e.place_m.y)});
  }
  out.push_back(std::move(jams));
  return out;
}

}  // namespace vsss::analysis

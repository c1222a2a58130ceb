#include "analysis/quality_analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

#include "analysis/quality_analysis_builder.h"
#include "analysis/table_cells.h"
#include "analysis/team_order.h"
#include "analysis/threshold_slack.h"

namespace vsss::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Jams follow robots in a 64-bit mask; a match has 6 to 10 (ids 0 to 15 a team at most).
constexpr std::size_t kMaxJamRobots = 64;
// Rows reserved per robot at first sight: a minute of frames (a log's traces come after all its
// frames, and get as many rows as there are frames).
constexpr std::size_t kReserveFrames = 3600;

// A span of `seconds` in frames (at least one).
int frames_in(double seconds, double period_s) {
  return std::max(1, static_cast<int>(std::lround(seconds / period_s)));
}

// How far the robot's square body is from touching a wall (negative: into it), the robot facing
// `forward` (a unit vector). The walls: the side walls, the end walls beside the goal mouth, the
// corner triangles and, for a robot whose centre is past the goal line, the goal's back and
// sides. The body reaches half its side times (|cos| + |sin|) of its heading toward a wall along
// x or y, and likewise toward a diagonal.
double wall_gap_m(const FieldGeometry& f, Vec2 p, Vec2 forward) {
  const double a = f.robot_size_m / 2.0;
  const double c = forward.x, s = forward.y;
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
    sums_.reserve(frames + 1);
    sums_.push_back({});
  }
  void add(bool valid, double k, Vec2 p) {
    Sums s = sums_.back();
    if (valid) {
      s.n += 1.0;
      s.k += k;
      s.kk += k * k;
      s.x += p.x;
      s.kx += k * p.x;
      s.y += p.y;
      s.ky += k * p.y;
    }
    sums_.push_back(s);
  }
  // Over the frames [a, b] (indices, inclusive).
  double count(int a, int b) const { return at(b + 1).n - at(a).n; }
  Vec2 mean(int a, int b) const {
    const Sums& hi = at(b + 1);
    const Sums& lo = at(a);
    const double n = hi.n - lo.n;
    return {(hi.x - lo.x) / n, (hi.y - lo.y) / n};
  }
  // Per frame; nullopt with fewer than min_count samples.
  std::optional<Vec2> slope(int a, int b, double min_count) const {
    const Sums& hi = at(b + 1);
    const Sums& lo = at(a);
    const double n = hi.n - lo.n;
    if (n < std::max(min_count, 2.0)) return std::nullopt;
    const double sk = hi.k - lo.k, denom = n * (hi.kk - lo.kk) - sk * sk;
    if (denom <= 0.0) return std::nullopt;
    return Vec2{(n * (hi.kx - lo.kx) - sk * (hi.x - lo.x)) / denom,
                (n * (hi.ky - lo.ky) - sk * (hi.y - lo.y)) / denom};
  }

 private:
  struct Sums {
    double n = 0, k = 0, kk = 0, x = 0, kx = 0, y = 0, ky = 0;
  };
  const Sums& at(int i) const { return sums_[static_cast<std::size_t>(i)]; }
  std::vector<Sums> sums_;
};

// Counts the flips of a direction between beyond +threshold and beyond -threshold: a value
// between the two keeps the direction it had, so noise around 0 never counts.
class ReversalCounter {
 public:
  explicit ReversalCounter(double threshold) : threshold_(threshold) {}
  void reset() { direction_ = 0; }
  // Whether `v` completes a reversal.
  bool add(double v) {
    const int d = v > threshold_ ? 1 : v < -threshold_ ? -1 : 0;
    if (d == 0) return false;
    const bool reversed = direction_ == -d;
    if (reversed) ++count_;
    direction_ = d;
    return reversed;
  }
  int count() const { return count_; }

 private:
  double threshold_;
  int direction_ = 0;
  int count_ = 0;
};

// One robot over the frames, for the jams: where it was in play and whether it was still.
struct Track {
  int order = 0, id = 0;
  std::vector<char> valid;  // in play and seen
  std::vector<Vec2> position_m;
  std::vector<char> jam_still;  // slower than jam_speed_mps
};

// A jam being followed over consecutive play frames; robots as bits of track indices.
struct OpenJam {
  int first = 0, last = 0;    // frame indices
  std::uint64_t current = 0;  // the group that continued it at `last`
  std::uint64_t robots = 0;   // every robot it has had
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

template <class Row>
std::vector<Row>& QualityAnalysisBuilder::rows_of(std::vector<RowsOf<Row>>& all, RobotKey key,
                                                  std::size_t capacity) {
  for (RowsOf<Row>& r : all)
    if (r.key == key) return r.rows;
  all.push_back({key, {}});
  all.back().rows.reserve(capacity);
  return all.back().rows;
}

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
      std::vector<RobotRow>& rows = rows_of(robots_, {team_order(c), r.id}, kReserveFrames);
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
    rows_of(commands_, {order, r.robot_id}, std::max(frames_.size(), kReserveFrames))
        .push_back({trace.frame_number, r.present, (l + rr) / 2.0,
                    std::max(std::abs(l), std::abs(rr)), r.role});
  }
}

QualityAnalysis QualityAnalysisBuilder::finish() const {
  const AnalysisOptions& o = options_;
  const int n = static_cast<int>(frames_.size());
  const auto size = static_cast<std::size_t>(n);
  const auto at = [](auto& v, int i) -> auto& {
    return v[static_cast<std::size_t>(i)];
  };
  const auto squared = [](double v) { return v * v; };
  QualityAnalysis out;

  // Play: the GAME_ON frames, in stretches of consecutive frames.
  std::vector<std::pair<std::int64_t, vsss::Foul>> referee = referee_;
  std::stable_sort(referee.begin(), referee.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> stretch(size, -1);
  {
    std::size_t next = 0;
    vsss::Foul in_force = vsss::Foul::Halt;  // before the first command, as referee_at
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
  const auto seconds = [&](std::int64_t frames) { return static_cast<double>(frames) * period_s_; };

  // Windows in frames: centred ones of 2h + 1 frames need h + 1 samples (so a segment's first
  // frame has its speed from the frames after it); stuck looks back w_stuck frames.
  const int h_reversal = std::max(1, frames_in(o.reversal_window_s, period_s_) / 2);
  const int h_still = std::max(1, frames_in(o.still_window_s, period_s_) / 2);
  const int h_smooth = frames_in(o.stuck_smoothing_s, period_s_) / 2;
  const int w_stuck = frames_in(o.stuck_window_s, period_s_);
  const double stuck_moving_needed = o.stuck_command_fraction * (w_stuck + 1) - kThresholdSlack;
  const double stuck_seen_needed = (w_stuck + 1) / 2.0;
  // Distances and speeds compared squared; a turn through the cosine of the angle between the
  // headings (their unit vectors' dot product).
  const double near_ball_sq = squared(o.near_ball_m + kThresholdSlack);
  const double still_sq = squared(o.still_speed_mps), jam_still_sq = squared(o.jam_speed_mps);
  const double travel_sq = squared(o.stuck_max_travel_m + kThresholdSlack);
  const double turn_cos =
      std::cos(std::min(o.stuck_max_turn_rad + kThresholdSlack, std::numbers::pi));

  std::vector<const RowsOf<RobotRow>*> robots;
  for (const auto& r : robots_) robots.push_back(&r);
  std::sort(robots.begin(), robots.end(), [](auto* a, auto* b) { return a->key < b->key; });

  std::vector<Track> tracks;
  // Per robot, reused: its segments (a run of play frames without a stop, a gap in the log or a
  // vision jump; a frame without the robot does not cut one), headings, smoothed positions.
  std::vector<int> seg(size), seg_first, seg_last;
  std::vector<Vec2> forward(size), smooth(size);
  std::vector<double> speed_sq(size);
  for (const RowsOf<RobotRow>* robot : robots) {
    const RobotKey key = robot->key;
    const std::vector<RobotRow>& rows = robot->rows;
    Track t;
    t.order = key.first;
    t.id = key.second;
    t.valid.assign(size, 0);
    t.position_m.assign(size, Vec2{});
    t.jam_still.assign(size, 0);
    std::fill(seg.begin(), seg.end(), -1);
    seg_first.clear();
    seg_last.clear();
    WindowSums sums(size);
    int previous = -1;
    for (int i = 0; i < n; ++i) {
      const bool valid =
          at(stretch, i) >= 0 && i < static_cast<int>(rows.size()) && at(rows, i).seen;
      if (valid) {
        const RobotRow& r = at(rows, i);
        bool fresh = previous < 0 || at(stretch, previous) != at(stretch, i);
        if (!fresh) {
          // A step faster than any robot is a vision jump, not travel.
          const double limit =
              o.max_robot_speed_mps * period_s_ *
                  static_cast<double>(at(frames_, i).number - at(frames_, previous).number) +
              kThresholdSlack;
          const Vec2 step = r.position_m - at(t.position_m, previous);
          fresh = step.dot(step) > limit * limit;
        }
        if (fresh) {
          seg_first.push_back(i);
          seg_last.push_back(i);
        }
        seg_last.back() = i;
        at(seg, i) = static_cast<int>(seg_first.size()) - 1;
        at(t.valid, i) = 1;
        at(t.position_m, i) = r.position_m;
        at(forward, i) = Vec2::from_polar(1.0, r.heading_rad);
        previous = i;
      }
      const double k =
          valid ? static_cast<double>(at(frames_, i).number - at(frames_, seg_first.back()).number)
                : 0.0;
      sums.add(valid, k, valid ? at(rows, i).position_m : Vec2{});
    }
    if (previous < 0) continue;  // never seen in play

    // The velocity over the 2h + 1 frames centred on i, inside i's segment.
    const auto velocity = [&](int i, int h) -> std::optional<Vec2> {
      const int s = at(seg, i);
      auto v =
          sums.slope(std::max(i - h, at(seg_first, s)), std::min(i + h, at(seg_last, s)), h + 1.0);
      if (v) *v = *v / period_s_;
      return v;
    };

    RobotQuality q;
    q.team = team_of_order(t.order);
    q.robot_id = t.id;
    ReversalCounter travel(o.reversal_speed_mps);
    const std::size_t first_reversal = out.reversals.size();
    std::vector<int> reversal_index;  // each of this robot's reversals: its frame index
    int last_seg = -1;
    std::int64_t seen = 0, near_ball = 0, wall = 0;
    for (int i = 0; i < n; ++i) {
      if (!at(t.valid, i)) continue;
      ++seen;
      const Vec2 p = at(t.position_m, i);
      const int s = at(seg, i);
      if (s != last_seg) {
        travel.reset();
        last_seg = s;
      }
      if (auto v = velocity(i, h_reversal)) {
        const double along = v->dot(at(forward, i));
        if (travel.add(along)) {
          const FrameRow& f = at(frames_, i);
          out.reversals.push_back({.team = q.team,
                                   .robot_id = q.robot_id,
                                   .frame = f.number,
                                   .time_s = f.time_s,
                                   .place_m = p,
                                   .speed_mps = along,
                                   .role = std::nullopt});
          reversal_index.push_back(i);
        }
      }
      const auto v = velocity(i, h_still);
      at(speed_sq, i) = v ? v->dot(*v) : kNaN;
      at(t.jam_still, i) = at(speed_sq, i) < jam_still_sq;
      const FrameRow& f = at(frames_, i);
      if (f.ball_seen && (p - f.ball_m).dot(p - f.ball_m) <= near_ball_sq &&
          at(speed_sq, i) < still_sq)
        ++near_ball;
      if (wall_gap_m(field_, p, at(forward, i)) <= o.wall_margin_m + kThresholdSlack) ++wall;
      at(smooth, i) = sums.mean(std::max(i - h_smooth, at(seg_first, s)),
                                std::min(i + h_smooth, at(seg_last, s)));
    }
    q.seen_s = seconds(seen);
    q.reversals = travel.count();
    q.reversals_per_min = per_min(q.reversals);
    q.stationary_near_ball_s = seconds(near_ball);
    q.stationary_near_ball_pct = pct(q.stationary_near_ball_s);
    q.wall_s = seconds(wall);
    q.wall_pct = pct(q.wall_s);

    if (at(traced_, t.order)) {
      // The command of each frame: the last trace of that frame that has the robot present.
      std::vector<char> commanded(size, 0), moving(size, 0);
      std::vector<double> forward_radps(size, 0.0);
      std::vector<Role> role(size, Role::Assistant);
      for (const auto& c : commands_) {
        if (c.key != key) continue;
        std::vector<CommandRow> sorted;
        const bool in_order =
            std::is_sorted(c.rows.begin(), c.rows.end(),
                           [](const auto& a, const auto& b) { return a.frame < b.frame; });
        if (!in_order) {
          sorted = c.rows;
          std::stable_sort(sorted.begin(), sorted.end(),
                           [](const auto& a, const auto& b) { return a.frame < b.frame; });
        }
        const std::vector<CommandRow>& rows = in_order ? c.rows : sorted;
        std::size_t r = 0;
        for (int i = 0; i < n; ++i) {
          const std::int64_t number = at(frames_, i).number;
          for (; r < rows.size() && rows[r].frame <= number; ++r) {
            if (rows[r].frame != number || !rows[r].present) continue;
            at(commanded, i) = 1;
            at(forward_radps, i) = rows[r].forward_radps;
            at(moving, i) = rows[r].fastest_wheel_radps > o.stuck_command_radps;
            at(role, i) = rows[r].role;
          }
        }
      }

      // Commanded reversals, in play, reset at every frame without a command or play.
      ReversalCounter reversals(o.reversal_command_radps);
      for (int i = 0; i < n; ++i) {
        const bool in_play = at(stretch, i) >= 0 && at(commanded, i);
        if (!in_play || (i > 0 && at(stretch, i - 1) != at(stretch, i))) reversals.reset();
        if (in_play) reversals.add(at(forward_radps, i));
      }
      for (std::size_t k = 0; k < reversal_index.size(); ++k)
        out.reversals[first_reversal + k].role = at(role, reversal_index[k]);
      q.commanded_reversals = reversals.count();
      q.commanded_reversals_per_min = per_min(reversals.count());

      // Stuck: every frame of a window ending at i in which the robot stayed put (smoothed
      // position and heading) while commanded to move.
      std::vector<int> moving_prefix(size + 1, 0);
      for (int i = 0; i < n; ++i)
        at(moving_prefix, i + 1) = at(moving_prefix, i) + (at(moving, i) ? 1 : 0);
      std::vector<char> stuck_at(size, 0);
      int marked_to = -1;
      for (int i = 0; i < n; ++i) {
        if (!at(t.valid, i)) continue;
        const int a = i - w_stuck;
        if (a < at(seg_first, at(seg, i))) continue;  // not tracked in play for the window
        if (at(moving_prefix, i + 1) - at(moving_prefix, a) < stuck_moving_needed) continue;
        if (sums.count(a, i) < stuck_seen_needed) continue;
        int ref = a;
        while (!at(t.valid, ref)) ++ref;
        const Vec2 from = at(smooth, ref), heading = at(forward, ref);
        bool put = true;
        for (int j = ref + 1; j <= i && put; ++j) {
          if (!at(t.valid, j)) continue;
          const Vec2 d = at(smooth, j) - from;
          put = d.dot(d) <= travel_sq && at(forward, j).dot(heading) >= turn_cos;
        }
        if (!put) continue;
        for (int j = std::max(a, marked_to + 1); j <= i; ++j) at(stuck_at, j) = at(t.valid, j);
        marked_to = i;
      }
      // Episodes: runs of stuck frames; a frame without the robot inside a run does not end it.
      std::int64_t stuck = 0;
      for (int i = 0; i < n;) {
        if (!at(stuck_at, i)) {
          ++i;
          continue;
        }
        StuckEpisode e;
        e.team = team_of_order(t.order);
        e.robot_id = t.id;
        e.role = at(role, i);
        e.first_frame = at(frames_, i).number;
        e.start_s = at(frames_, i).time_s;
        std::int64_t count = 0;
        Vec2 sum;
        int last = i;
        for (int j = i; j < n && (at(stuck_at, j) || !at(t.valid, j)); ++j) {
          if (!at(stuck_at, j)) continue;
          ++count;
          sum = sum + at(t.position_m, j);
          last = j;
        }
        e.last_frame = at(frames_, last).number;
        e.duration_s = seconds(count);
        e.place_m = sum / static_cast<double>(count);
        out.stuck.push_back(e);
        stuck += count;
        i = last + 1;
      }
      q.stuck_s = seconds(stuck);
      q.stuck_pct = pct(*q.stuck_s);
    }
    out.robots.push_back(q);
    if (tracks.size() < kMaxJamRobots) tracks.push_back(std::move(t));
  }

  // Jams: each play frame, the still robots linked by proximity; a group of two or more
  // continues an open jam whose group of the frame before shares a robot with it, or opens one.
  std::vector<OpenJam> open;
  const auto close = [&](const OpenJam& j) {
    const double duration = seconds(at(frames_, j.last).number - at(frames_, j.first).number + 1);
    if (duration < o.jam_min_duration_s - kThresholdSlack) return;
    JamEpisode e;
    e.first_frame = at(frames_, j.first).number;
    e.last_frame = at(frames_, j.last).number;
    e.start_s = at(frames_, j.first).time_s;
    e.duration_s = duration;
    for (std::size_t r = 0; r < tracks.size(); ++r)
      if (j.robots >> r & 1u) e.robots.push_back({team_of_order(tracks[r].order), tracks[r].id});
    e.place_m = j.place_sum / static_cast<double>(j.samples);
    out.jams.push_back(std::move(e));
  };
  const double jam_sq = squared(o.jam_distance_m + kThresholdSlack);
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
      if (at(at(tracks, r).valid, i) && at(at(tracks, r).jam_still, i)) still.push_back(r);
    if (still.size() < 2 && open.empty()) continue;
    // Groups: connected components of "within jam_distance_m" (union-find over a few robots).
    const int m = static_cast<int>(still.size());
    parent.resize(still.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int a) {
      while (at(parent, a) != a) a = at(parent, a);
      return a;
    };
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b) {
        const Vec2 d =
            at(at(tracks, at(still, a)).position_m, i) - at(at(tracks, at(still, b)).position_m, i);
        // The lower index becomes the root: groups come in the order of their lowest robot.
        const int ra = root(a), rb = root(b);
        if (d.dot(d) <= jam_sq && ra != rb) at(parent, std::max(ra, rb)) = std::min(ra, rb);
      }
    for (int g = 0; g < m; ++g) {
      if (root(g) != g) continue;
      std::uint64_t members = 0;
      int count = 0;
      Vec2 centre;
      for (int k = 0; k < m; ++k)
        if (root(k) == g) {
          members |= std::uint64_t{1} << at(still, k);
          centre += at(at(tracks, at(still, k)).position_m, i);
          ++count;
        }
      if (count < 2) continue;
      centre = centre / static_cast<double>(count);
      // The open jams whose group of the frame before shares a robot with this group become
      // one, continued by it. When a group splits, its first part (in robot order) continues the
      // jam and the others start jams of their own.
      OpenJam joined{i, i, members, members, centre, 1};
      for (auto it = open.begin(); it != open.end();) {
        if (it->last != i - 1 || (it->current & members) == 0) {
          ++it;
          continue;
        }
        joined.first = std::min(joined.first, it->first);
        joined.robots |= it->robots;
        joined.place_sum += it->place_sum;
        joined.samples += it->samples;
        it = open.erase(it);
      }
      open.push_back(joined);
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

  Table stuck{
      "quality_stuck",
      "Stuck episodes: a robot commanded to move that stayed put (runs of stuck frames), "
      "with its role when it began",
      {"team", "robot", "role", "first_frame", "last_frame", "start_s", "duration_s", "x_m", "y_m"},
      {}};
  for (const StuckEpisode& e : quality.stuck)
    stuck.rows.push_back({text_cell(to_string(e.team)), int_cell(e.robot_id),
                          text_cell(to_string(e.role)), int_cell(e.first_frame),
                          int_cell(e.last_frame), real_cell(e.start_s), real_cell(e.duration_s),
                          real_cell(e.place_m.x), real_cell(e.place_m.y)});
  out.push_back(std::move(stuck));

  Table reversals{"quality_reversals",
                  "Direction reversals: each frame at which a robot's travel along its heading "
                  "turned the other way, with its role then (a team with traces)",
                  {"team", "robot", "role", "frame", "time_s", "x_m", "y_m", "speed_mps"},
                  {}};
  for (const Reversal& r : quality.reversals)
    reversals.rows.push_back({text_cell(to_string(r.team)), int_cell(r.robot_id),
                              r.role ? text_cell(to_string(*r.role)) : Cell{}, int_cell(r.frame),
                              real_cell(r.time_s), real_cell(r.place_m.x), real_cell(r.place_m.y),
                              real_cell(r.speed_mps)});
  out.push_back(std::move(reversals));
  return out;
}

}  // namespace vsss::analysis

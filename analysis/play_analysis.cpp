#include "analysis/play_analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/play_analysis_builder.h"
#include "analysis/table_cells.h"
#include "analysis/threshold_slack.h"

namespace vsss::analysis {

const char* to_string(Possession p) {
  switch (p) {
    case Possession::Blue: return "blue";
    case Possession::Yellow: return "yellow";
    case Possession::Contested: return "contested";
    case Possession::Free: return "free";
    case Possession::Unseen: return "unseen";
  }
  return "?";
}

namespace {

// The cell (0 to cells - 1) of the heat map's row or column that holds coordinate v, the edge
// cells taking everything beyond them. Clamped before the conversion to int: a coordinate read
// from a log may be huge or infinite, and converting that is undefined (found by UBSan).
int heat_cell(double v, double min, double cell, int cells) {
  const double i = (v - min) / cell;
  if (!(i >= 0.0)) return 0;  // NaN too
  return i >= cells - 1 ? cells - 1 : static_cast<int>(i);
}
constexpr int kVelocityFrames = 3;  // the finite-difference span when a frame has no velocity

}  // namespace

PlayAnalysisBuilder::PlayAnalysisBuilder(const AnalysisOptions& options,
                                         const replay::MatchMetadata& meta,
                                         replay::RecordedSides sides,
                                         std::vector<replay::MatchEvent> events,
                                         double frame_period_s)
    : options_(options),
      field_(meta.field),
      period_s_(frame_period_s),
      sides_(std::move(sides)),
      events_(std::move(events)),
      possession_tracker_(frame_period_s),
      heat_cell_m_(options.heatmap_cell_m > 0 ? options.heatmap_cell_m : 0.05) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const auto& a, const auto& b) { return a.frame < b.frame; });
  for (const auto& e : events_) {
    if (e.kind != "goal") continue;
    Goal g;
    g.frame = e.frame;
    g.time_s = e.time_s;
    g.team = e.team;
    g.robot_id = e.robot_id;
    g.robot_source = e.robot_id >= 0 ? "log" : "unknown";
    g.score = e.detail;
    goals_.push_back(g);
  }
  const double cell = heat_cell_m_;
  heat_x_min_ = -(field_.half_length_m() + field_.goal_depth_m);
  heat_y_min_ = -field_.half_width_m();
  heat_columns_ =
      std::max(1, static_cast<int>(std::ceil(-2 * heat_x_min_ / cell - kThresholdSlack)));
  heat_rows_ = std::max(1, static_cast<int>(std::ceil(-2 * heat_y_min_ / cell - kThresholdSlack)));
  heat_frames_.assign(static_cast<std::size_t>(heat_columns_ * heat_rows_), 0);
}

void PlayAnalysisBuilder::add(const Frame& f) {
  ++frames_;
  track_touches(f);
  resolve_goals(f.number);
  count_possession(f);
  detect_shots(f);
  track_robots(f);
  if (f.ball.seen) {
    ++ball_frames_;
    const double x = f.ball.position_m.x, third = field_.length_m / 6.0;
    const bool first_ends =
        sides_.defender_of_positive_x(f.number) == sides_.defender_of_positive_x_in(Half::First);
    ++third_frames_[first_ends ? 0 : 1][x < -third ? 0 : x > third ? 2 : 1];
    const double cell = heat_cell_m_;
    const int col = heat_cell(x, heat_x_min_, cell, heat_columns_);
    const int row = heat_cell(f.ball.position_m.y, heat_y_min_, cell, heat_rows_);
    ++heat_frames_[static_cast<std::size_t>(row * heat_columns_ + col)];
  }
}

void PlayAnalysisBuilder::track_touches(const Frame& f) {
  if (!f.ball.seen) return;
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    double best = options_.touch_distance_m + kThresholdSlack;
    int who = -1;
    for (const RobotObservation& r : f.team(c)) {
      if (!r.seen) continue;
      const double d = (r.pose.position_m - f.ball.position_m).norm();
      if (d <= best) best = d, who = r.id;
    }
    if (who >= 0) {
      last_touch_[team_order(c)] = {who, f.time_s};
      touched_[team_order(c)] = true;
    }
  }
}

void PlayAnalysisBuilder::resolve_goals(std::int64_t up_to_frame) {
  for (; next_goal_ < goals_.size() && goals_[next_goal_].frame <= up_to_frame; ++next_goal_) {
    Goal& g = goals_[next_goal_];
    if (g.robot_id >= 0 || (g.team != TeamColor::Yellow && g.team != TeamColor::Blue)) continue;
    const int o = team_order(g.team);
    if (touched_[o] &&
        last_touch_[o].time_s >= g.time_s - options_.scorer_window_s - kThresholdSlack) {
      g.robot_id = last_touch_[o].robot_id;
      g.robot_source = "last_touch";
    }
  }
}

void PlayAnalysisBuilder::count_possession(const Frame& f) {
  Possession state = Possession::Unseen;
  if (f.ball.seen) {
    double nearest[2] = {std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity()};
    for (int o = 0; o < 2; ++o)
      for (const RobotObservation& r : f.team(o == 0 ? TeamColor::Yellow : TeamColor::Blue))
        if (r.seen)
          nearest[o] = std::min(nearest[o], (r.pose.position_m - f.ball.position_m).norm());
    const double control = options_.control_distance_m + kThresholdSlack;
    const bool yellow_in = nearest[0] <= control, blue_in = nearest[1] <= control;
    if (!yellow_in && !blue_in)
      state = Possession::Free;
    else if (yellow_in && blue_in &&
             std::abs(nearest[0] - nearest[1]) <= options_.contested_margin_m + kThresholdSlack)
      state = Possession::Contested;
    else
      state = nearest[0] < nearest[1] ? Possession::Yellow : Possession::Blue;
  }
  ++possession_frames_[static_cast<int>(state)];
  possession_tracker_.add(f.number, f.time_s, state, possession_intervals_);
}

std::optional<Vec2> PlayAnalysisBuilder::ball_velocity(const Frame& f) const {
  if (f.ball.has_velocity) return f.ball.velocity_mps;
  // ball_history_ holds this frame last; the oldest sample is at most kVelocityFrames back.
  if (ball_history_.size() < 2) return std::nullopt;
  const BallSample& a = ball_history_.front();
  const BallSample& b = ball_history_.back();
  const double dt = b.time_s - a.time_s;
  if (dt <= 0) return std::nullopt;
  return (b.position_m - a.position_m) / dt;
}

void PlayAnalysisBuilder::detect_shots(const Frame& f) {
  if (!f.ball.seen) {
    ball_history_.clear();
    return;
  }
  if (!ball_history_.empty() && ball_history_.back().frame + 1 != f.number) ball_history_.clear();
  ball_history_.push_back({f.number, f.time_s, f.ball.position_m});
  if (ball_history_.size() > kVelocityFrames + 1) ball_history_.erase(ball_history_.begin());

  const auto v = ball_velocity(f);
  if (!v || !v->is_finite()) return;
  const double speed = v->norm();
  if (speed < options_.shot_min_speed_mps || speed > options_.max_ball_speed_mps) return;
  const Vec2 p = f.ball.position_m;
  for (int side = 0; side < 2; ++side) {
    const double line_x = side == 0 ? field_.half_length_m() : -field_.half_length_m();
    const double dx = line_x - p.x;
    // Toward that goal and still in front of its line.
    if (v->x == 0.0 || (dx > 0) != (v->x > 0) || dx == 0.0) continue;
    const double t = dx / v->x;
    if (t < 0 || t > options_.shot_horizon_s + kThresholdSlack) continue;
    const double y = p.y + v->y * t;
    if (std::abs(y) > field_.goal_width_m / 2.0 + kThresholdSlack) continue;

    auto& open = open_attempts_[side];
    if (open && f.time_s - open->last_s <= options_.shot_gap_s + kThresholdSlack) {
      open->shot.last_frame = f.number;
      open->last_s = f.time_s;
      continue;
    }
    if (open) attempts_.push_back(*open);
    // Whose goal it is in this frame's half: the teams change ends at half time.
    const TeamColor positive_x = sides_.defender_of_positive_x(f.number);
    const TeamColor defender = side == 0 ? positive_x : opponent_of(positive_x);
    const TeamColor attacker = opponent_of(defender);
    Attempt a;
    a.shot.team = attacker;
    a.shot.defender = defender;
    const int o = team_order(attacker);
    if (touched_[o] &&
        last_touch_[o].time_s >= f.time_s - options_.scorer_window_s - kThresholdSlack)
      a.shot.robot_id = last_touch_[o].robot_id;
    a.shot.first_frame = a.shot.last_frame = f.number;
    a.shot.start_s = a.last_s = f.time_s;
    a.shot.speed_mps = speed;
    a.shot.crossing_y_m = y;
    open = a;
  }
}

void PlayAnalysisBuilder::add_thirds(PlayAnalysis& out) const {
  const double third = field_.length_m / 6.0, wide = field_.half_length_m() + field_.goal_depth_m;
  const char* names[3] = {"x_negative", "middle", "x_positive"};
  const double bounds[4] = {-wide, -third, third, wide};
  // An end third is defended by one team in the halves at the first half's ends and by the
  // other in those at the other ends: a match that changed ends has a row for each (the one for
  // the other ends only once the log reaches such a half). The middle is nobody's.
  const TeamColor first = sides_.defender_of_positive_x_in(Half::First);
  const bool swapped = sides_.any_swapped_frames();
  auto row = [&](int i, TeamColor defended_by, std::int64_t n) {
    out.thirds.push_back(
        {names[i], defended_by, bounds[i], bounds[i + 1], n, static_cast<double>(n) * period_s_,
         ball_frames_ ? static_cast<double>(n) / static_cast<double>(ball_frames_) : 0.0});
  };
  for (int i = 0; i < 3; ++i) {
    const TeamColor at_positive_x[2] = {first, opponent_of(first)};
    if (i == 1) {
      row(i, TeamColor::None, third_frames_[0][i] + third_frames_[1][i]);
      continue;
    }
    for (int ends = 0; ends < (swapped ? 2 : 1); ++ends)
      row(i, i == 2 ? at_positive_x[ends] : opponent_of(at_positive_x[ends]),
          third_frames_[ends][i]);
  }
}

void PlayAnalysisBuilder::track_robots(const Frame& f) {
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
    for (const RobotObservation& r : f.team(c)) {
      RobotState& s = robots_[{team_order(c), r.id}];
      s.distance.team = s.trajectory.team = c;
      s.distance.robot_id = s.trajectory.robot_id = r.id;
      if (!r.seen || !r.pose.position_m.is_finite()) {
        s.has_last = false;
        continue;
      }
      ++s.distance.frames_seen;
      bool new_segment = true;
      if (s.has_last && s.last_frame + 1 == f.number) {
        const double step = (r.pose.position_m - s.last_m).norm();
        const double dt = f.time_s > s.last_s ? f.time_s - s.last_s : period_s_;
        if (step <= options_.max_robot_speed_mps * dt + kThresholdSlack) {
          s.distance.distance_m += step;
          ++s.distance.steps;
          new_segment = false;
        } else {
          ++s.distance.jumps_skipped;
        }
      }
      if (new_segment) s.trajectory.segments.emplace_back();
      s.trajectory.segments.back().push_back({f.number, f.time_s, r.pose.position_m});
      s.has_last = true;
      s.last_frame = f.number;
      s.last_s = f.time_s;
      s.last_m = r.pose.position_m;
    }
}

PlayAnalysis PlayAnalysisBuilder::finish(std::optional<std::pair<int, int>> final_score) {
  PlayAnalysis out;
  resolve_goals(std::numeric_limits<std::int64_t>::max());
  out.goals = goals_;
  for (const Goal& g : goals_) {
    if (g.team == TeamColor::Yellow) ++out.score_yellow;
    if (g.team == TeamColor::Blue) ++out.score_blue;
  }
  if (final_score) {
    out.score_yellow = final_score->first;
    out.score_blue = final_score->second;
    out.score_from_log_end = true;
  }

  std::map<std::pair<std::string, int>, int> counts;
  for (const auto& e : events_) {
    if (e.kind != "foul") continue;
    Foul fl;
    fl.frame = e.frame;
    fl.time_s = e.time_s;
    fl.team = e.team;
    fl.kind = e.detail;
    fl.reason = e.reason;
    ++counts[{fl.kind, team_order(fl.team)}];
    out.fouls.push_back(std::move(fl));
  }
  for (const auto& [key, n] : counts)
    out.foul_counts.push_back({key.first,
                               key.second == 0   ? TeamColor::Yellow
                               : key.second == 1 ? TeamColor::Blue
                                                 : TeamColor::None,
                               n});

  for (int s = 0; s < kPossessionStates; ++s) {
    const std::int64_t n = possession_frames_[s];
    out.possession.push_back(
        {static_cast<Possession>(s), n, static_cast<double>(n) * period_s_,
         frames_ ? static_cast<double>(n) / static_cast<double>(frames_) : 0.0});
  }
  possession_tracker_.finish(possession_intervals_);
  for (const auto& iv : possession_intervals_)
    out.possession_intervals.push_back(
        {iv.key, iv.first_frame, iv.last_frame, iv.start_s, iv.end_s});

  add_thirds(out);

  for (auto& open : open_attempts_)
    if (open) attempts_.push_back(*open);
  std::sort(attempts_.begin(), attempts_.end(), [](const Attempt& a, const Attempt& b) {
    return a.shot.first_frame < b.shot.first_frame;
  });
  for (Attempt& a : attempts_) {
    for (const Goal& g : goals_)
      if (g.team == a.shot.team && g.time_s >= a.shot.start_s - kThresholdSlack &&
          g.time_s <= a.last_s + options_.shot_scored_window_s + kThresholdSlack)
        a.shot.scored = true;
    out.shots.push_back(a.shot);
  }

  for (auto& [key, s] : robots_) {
    out.distances.push_back(s.distance);
    out.trajectories.push_back(std::move(s.trajectory));
  }

  out.ball_heatmap.cell_m = heat_cell_m_;
  out.ball_heatmap.x_min_m = heat_x_min_;
  out.ball_heatmap.y_min_m = heat_y_min_;
  out.ball_heatmap.columns = heat_columns_;
  out.ball_heatmap.rows = heat_rows_;
  for (std::int64_t n : heat_frames_)
    out.ball_heatmap.seconds.push_back(static_cast<double>(n) * period_s_);
  return out;
}

std::vector<Table> tables(const PlayAnalysis& play) {
  std::vector<Table> out;
  Table goals{"play_goals",
              fmt::format("Goals (final score yellow {} - {} blue); the scorer from the log or "
                          "the last touch",
                          play.score_yellow, play.score_blue),
              {"frame", "time_s", "team", "robot", "robot_source", "score"},
              {}};
  for (const auto& g : play.goals)
    goals.rows.push_back({int_cell(g.frame), real_cell(g.time_s), team_cell(g.team),
                          g.robot_id >= 0 ? int_cell(g.robot_id) : Cell{},
                          text_cell(g.robot_source), text_cell(g.score)});
  out.push_back(std::move(goals));

  Table fouls{"play_fouls",
              "Every foul: its kind, the team awarded the restart and why",
              {"frame", "time_s", "kind", "team", "reason"},
              {}};
  for (const auto& f : play.fouls)
    fouls.rows.push_back({int_cell(f.frame), real_cell(f.time_s), text_cell(f.kind),
                          team_cell(f.team), text_cell(f.reason)});
  out.push_back(std::move(fouls));

  Table counts{"play_foul_counts",
               "Fouls by kind and by the team awarded the restart",
               {"kind", "team", "count"},
               {}};
  for (const auto& c : play.foul_counts)
    counts.rows.push_back({text_cell(c.kind), team_cell(c.team), int_cell(c.count)});
  out.push_back(std::move(counts));

  Table pos{"play_possession",
            "Ball possession: the team whose nearest robot is within control distance and "
            "clearly nearer",
            {"state", "frames", "time_s", "fraction"},
            {}};
  for (const auto& p : play.possession)
    pos.rows.push_back({text_cell(to_string(p.state)), int_cell(p.frames), real_cell(p.time_s),
                        real_cell(p.fraction)});
  out.push_back(std::move(pos));

  Table thirds{"play_thirds",
               "Time the ball spent in each third of the field (along x)",
               {"third", "defended_by", "x_min_m", "x_max_m", "frames", "time_s", "fraction"},
               {}};
  for (const auto& t : play.thirds)
    thirds.rows.push_back({text_cell(t.third), team_cell(t.defended_by), real_cell(t.x_min_m),
                           real_cell(t.x_max_m), int_cell(t.frames), real_cell(t.time_s),
                           real_cell(t.fraction)});
  out.push_back(std::move(thirds));

  Table shots{"play_shots",
              "Shots on goal: the ball fast, toward a goal and predicted to cross between the "
              "posts",
              {"first_frame", "last_frame", "start_s", "team", "defender", "robot", "speed_mps",
               "crossing_y_m", "scored"},
              {}};
  for (const auto& s : play.shots)
    shots.rows.push_back({int_cell(s.first_frame), int_cell(s.last_frame), real_cell(s.start_s),
                          team_cell(s.team), team_cell(s.defender),
                          s.robot_id >= 0 ? int_cell(s.robot_id) : Cell{}, real_cell(s.speed_mps),
                          real_cell(s.crossing_y_m), bool_cell(s.scored)});
  out.push_back(std::move(shots));

  Table dist{"play_distance",
             "Distance each robot travelled, vision jumps and gaps left out",
             {"team", "robot", "distance_m", "frames_seen", "steps", "jumps_skipped"},
             {}};
  for (const auto& d : play.distances)
    dist.rows.push_back({team_cell(d.team), int_cell(d.robot_id), real_cell(d.distance_m),
                         int_cell(d.frames_seen), int_cell(d.steps), int_cell(d.jumps_skipped)});
  out.push_back(std::move(dist));
  return out;
}

}  // namespace vsss::analysis

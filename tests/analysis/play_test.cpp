// Play on staged logs: possession, thirds, distance, goals, fouls and shots on scripted ball and
// robot paths. Blue defends x < 0, yellow x > 0; thirds are cut at x = -/+0.25 m.
#include <gtest/gtest.h>

#include <limits>

#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

void put_ball(Frame& f, Vec2 p, std::optional<Vec2> v = std::nullopt) {
  f.ball.seen = true;
  f.ball.position_m = p;
  f.ball.has_velocity = v.has_value();
  if (v) f.ball.velocity_mps = *v;
}

// 40 frames. 0-9: ball at (0.6, 0), yellow 2 at 5 cm, blue far: yellow's. 10-19: blue 2 at
// 6 cm too: contested (1 cm apart). 20-29: ball at (0, 0.1), nobody within 10 cm: free.
// 30-34: ball at (-0.4, 0), blue 0 at 5 cm: blue's. 35-39: ball unseen.
void stage_possession(replay::MatchLogWriter& w) {
  for (std::int64_t n = 0; n < 40; ++n) {
    Frame f = staged_frame(n);
    if (n < 20) {
      put_ball(f, {0.6, 0.0});
      f.yellow[2].pose.position_m = {0.65, 0.0};
      if (n >= 10) f.blue[2].pose.position_m = {0.54, 0.0};
    } else if (n < 30) {
      put_ball(f, {0.0, 0.1});
    } else if (n < 35) {
      put_ball(f, {-0.4, 0.0});
      f.blue[0].pose.position_m = {-0.45, 0.0};
    }
    w.add_frame(f);
  }
}

TEST(AnalysisPlay, PossessionByTheNearestTeamInControl) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_possession);
  const auto& p = a.play.possession;
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[static_cast<int>(Possession::Yellow)].frames, 10);
  EXPECT_EQ(p[static_cast<int>(Possession::Contested)].frames, 10);
  EXPECT_EQ(p[static_cast<int>(Possession::Free)].frames, 10);
  EXPECT_EQ(p[static_cast<int>(Possession::Blue)].frames, 5);
  EXPECT_EQ(p[static_cast<int>(Possession::Unseen)].frames, 5);
  EXPECT_NEAR(p[static_cast<int>(Possession::Blue)].time_s, 5.0 / 60.0, 1e-12);
  EXPECT_NEAR(p[static_cast<int>(Possession::Blue)].fraction, 5.0 / 40.0, 1e-12);
  ASSERT_EQ(a.play.possession_intervals.size(), 5u);
  EXPECT_EQ(a.play.possession_intervals[1].state, Possession::Contested);
  EXPECT_EQ(a.play.possession_intervals[1].first_frame, 10);
  EXPECT_EQ(a.play.possession_intervals[1].last_frame, 19);

  // With a 5 mm margin, 5 cm against 6 cm is no longer contested.
  AnalysisOptions o;
  o.contested_margin_m = 0.005;
  StagedMatch m2;
  const MatchAnalysis b = m2.analyse_with(stage_possession, o);
  EXPECT_EQ(b.play.possession[static_cast<int>(Possession::Yellow)].frames, 20);
  EXPECT_EQ(b.play.possession[static_cast<int>(Possession::Contested)].frames, 0);
}

TEST(AnalysisPlay, TimeInEachThirdAndTheHeatMap) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_possession);
  const auto& t = a.play.thirds;
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].third, "x_negative");
  EXPECT_EQ(t[0].defended_by, TeamColor::Blue);
  EXPECT_EQ(t[0].frames, 5);
  EXPECT_EQ(t[1].frames, 10);
  EXPECT_EQ(t[2].frames, 20);
  EXPECT_EQ(t[2].defended_by, TeamColor::Yellow);
  EXPECT_NEAR(t[2].time_s, 20.0 / 60.0, 1e-12);
  EXPECT_NEAR(t[2].fraction, 20.0 / 35.0, 1e-12);  // of the frames with the ball seen
  EXPECT_NEAR(t[1].x_min_m, -0.25, 1e-12);

  const BallHeatmap& h = a.play.ball_heatmap;
  EXPECT_EQ(h.columns, 34);  // 1.70 m (field and goals) / 5 cm
  EXPECT_EQ(h.rows, 26);     // 1.30 m / 5 cm
  double total = 0.0, most = 0.0;
  for (double s : h.seconds) total += s, most = std::max(most, s);
  EXPECT_NEAR(total, 35.0 / 60.0, 1e-12);
  EXPECT_NEAR(most, 20.0 / 60.0, 1e-12);
  EXPECT_TRUE(a.play.shots.empty());  // the ball only jumped between spots, never shot
}

// A ball position read from a log may be absurd: it counts in the heat map's edge cell instead of
// being converted to int out of range (UBSan found 2e+301 converted in the cell index).
TEST(AnalysisPlay, AnAbsurdBallPositionCountsInTheHeatMapsEdgeCell) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with([](replay::MatchLogWriter& w) {
    const double huge = 1e300, inf = std::numeric_limits<double>::infinity();
    const Vec2 spots[] = {{huge, 0.0}, {-inf, 0.0}, {0.0, inf}, {-huge, -huge}};
    for (std::int64_t n = 0; n < 4; ++n) {
      Frame f = staged_frame(n);
      put_ball(f, spots[n]);
      w.add_frame(f);
    }
  });
  const BallHeatmap& h = a.play.ball_heatmap;
  const auto seconds = [&](int row, int column) {
    return h.seconds[static_cast<std::size_t>(row * h.columns + column)];
  };
  const int mid_row = static_cast<int>(0.65 / 0.05), mid_column = static_cast<int>(0.85 / 0.05);
  EXPECT_NEAR(seconds(mid_row, h.columns - 1), 1.0 / 60.0, 1e-12);  // x = 1e300
  EXPECT_NEAR(seconds(mid_row, 0), 1.0 / 60.0, 1e-12);              // x = -inf
  EXPECT_NEAR(seconds(h.rows - 1, mid_column), 1.0 / 60.0, 1e-12);  // y = inf
  EXPECT_NEAR(seconds(0, 0), 1.0 / 60.0, 1e-12);                    // both -1e300
}

// Yellow 0: 1 cm a frame for frames 0-29 (0.29 m), a 0.5 m jump at 30 (skipped), 1 cm a frame
// for 30-39 (0.09 m), unseen at 40, then 2 cm a frame for 41-44 (0.06 m after the gap).
TEST(AnalysisPlay, DistanceWithoutJumpsAndGaps) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with([](replay::MatchLogWriter& w) {
    for (std::int64_t n = 0; n < 45; ++n) {
      Frame f = staged_frame(n);
      double x = 0.0;
      if (n < 30)
        x = -0.5 + 0.01 * static_cast<double>(n);
      else if (n < 40)
        x = 0.29 + 0.01 * static_cast<double>(n - 30);
      else
        x = 0.02 * static_cast<double>(n - 41);
      f.yellow[0].pose.position_m = {x, 0.5};
      f.yellow[0].seen = n != 40;
      w.add_frame(f);
    }
  });
  const RobotDistance& d = a.play.distances[0];
  EXPECT_EQ(d.team, TeamColor::Yellow);
  EXPECT_EQ(d.robot_id, 0);
  EXPECT_NEAR(d.distance_m, 0.44, 1e-9);
  EXPECT_EQ(d.frames_seen, 44);
  EXPECT_EQ(d.steps, 41);
  EXPECT_EQ(d.jumps_skipped, 1);
  ASSERT_EQ(a.play.trajectories[0].segments.size(), 3u);
  EXPECT_EQ(a.play.trajectories[0].segments[1].front().frame, 30);
  EXPECT_EQ(a.play.trajectories[0].segments[2].front().frame, 41);
  EXPECT_NEAR(a.play.distances[1].distance_m, 0.0, 1e-12);  // yellow 1 never moved
  EXPECT_EQ(a.play.distances[1].steps, 44);

  const Table t = table_named(tables(a.play), "play_distance");
  EXPECT_EQ(cell_text(t.at(0, "jumps_skipped")), "1");
}

// 600 frames (10 s). Events: fouls at 20 (PENALTY_KICK for yellow, with a reason), 30 (FREE_BALL)
// and 40 (PENALTY_KICK for yellow, no reason); goals for blue at 300 and yellow at 590.
// Ball: with yellow 1 at frames 0-10; with blue 2 at 250-260, then rolling +x at 1.2 m/s from
// 0.32 m on y = 0.1 over frames 261-280 (a shot on yellow's goal, blue 2 touching it last at
// 262); at 400-410 rolling +x on y = 0.35 (wide: no shot); rolling -x from -0.3 m over 500-505
// and 508-510 (one attempt: a 3-frame gap) and 520-522 (another: 10 frames later).
void stage_goals(replay::MatchLogWriter& w) {
  w.add_event({20, 20.0 / 60, "foul", TeamColor::Yellow, -1, "PENALTY_KICK",
               "2 defenders in own goal area"});
  w.add_event({30, 30.0 / 60, "foul", TeamColor::None, -1, "FREE_BALL", "ball stuck"});
  w.add_event({40, 40.0 / 60, "foul", TeamColor::Yellow, -1, "PENALTY_KICK", ""});
  w.add_event({300, 5.0, "goal", TeamColor::Blue, -1, "0-1", ""});
  w.add_event({590, 590.0 / 60, "goal", TeamColor::Yellow, -1, "1-1", ""});
  w.add_event({599, 599.0 / 60, "half", TeamColor::None, -1, "SECOND_HALF", ""});
  for (std::int64_t n = 0; n < 600; ++n) {
    Frame f = staged_frame(n);
    const double k = static_cast<double>(n);
    if (n <= 10) {
      put_ball(f, {0.0, 0.0});
      f.yellow[1].pose.position_m = {0.05, 0.0};
    } else if (n >= 250 && n <= 280) {
      f.blue[2].pose.position_m = {0.25, 0.1};
      if (n <= 260)
        put_ball(f, {0.3, 0.1});
      else
        put_ball(f, {0.3 + 0.02 * (k - 260), 0.1}, Vec2{1.2, 0.0});
    } else if (n >= 400 && n <= 410) {
      put_ball(f, {0.3 + 0.02 * (k - 400), 0.35}, Vec2{1.2, 0.0});
    } else if ((n >= 500 && n <= 505) || (n >= 508 && n <= 510) || (n >= 520 && n <= 522)) {
      put_ball(f, {-0.3 - 0.02 * (k - 500), 0.0}, Vec2{-1.2, 0.0});
    }
    w.add_frame(f);
  }
  w.set_final("score_yellow", "1");
  w.set_final("score_blue", "1");
}

TEST(AnalysisPlay, GoalsWithTheirScorerAndTheScore) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_goals);
  EXPECT_EQ(a.play.score_yellow, 1);
  EXPECT_EQ(a.play.score_blue, 1);
  EXPECT_TRUE(a.play.score_from_log_end);
  ASSERT_EQ(a.play.goals.size(), 2u);
  const Goal& g = a.play.goals[0];
  EXPECT_EQ(g.frame, 300);
  EXPECT_DOUBLE_EQ(g.time_s, 5.0);
  EXPECT_EQ(g.team, TeamColor::Blue);
  EXPECT_EQ(g.robot_id, 2);  // touched the ball last at frame 262, 0.63 s before
  EXPECT_EQ(g.robot_source, "last_touch");
  EXPECT_EQ(g.score, "0-1");
  // Yellow's last touch was at frame 10, 9.7 s before its goal: longer than the 3 s window.
  EXPECT_EQ(a.play.goals[1].robot_id, -1);
  EXPECT_EQ(a.play.goals[1].robot_source, "unknown");

  const Table t = table_named(tables(a.play), "play_goals");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(cell_text(t.at(1, "robot")), "");
}

TEST(AnalysisPlay, FoulsByKindAndTeam) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_goals);
  ASSERT_EQ(a.play.fouls.size(), 3u);
  EXPECT_EQ(a.play.fouls[0].kind, "PENALTY_KICK");
  EXPECT_EQ(a.play.fouls[0].team, TeamColor::Yellow);
  EXPECT_EQ(a.play.fouls[0].reason, "2 defenders in own goal area");
  EXPECT_EQ(a.play.fouls[2].reason, "");
  ASSERT_EQ(a.play.foul_counts.size(), 2u);
  EXPECT_EQ(a.play.foul_counts[0].kind, "FREE_BALL");
  EXPECT_EQ(a.play.foul_counts[0].team, TeamColor::None);
  EXPECT_EQ(a.play.foul_counts[0].count, 1);
  EXPECT_EQ(a.play.foul_counts[1].kind, "PENALTY_KICK");
  EXPECT_EQ(a.play.foul_counts[1].team, TeamColor::Yellow);
  EXPECT_EQ(a.play.foul_counts[1].count, 2);
}

TEST(AnalysisPlay, ShotsOnGoalCountedOncePerAttempt) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_goals);
  ASSERT_EQ(a.play.shots.size(), 3u);
  const Shot& s = a.play.shots[0];
  EXPECT_EQ(s.team, TeamColor::Blue);
  EXPECT_EQ(s.defender, TeamColor::Yellow);
  EXPECT_EQ(s.robot_id, 2);
  EXPECT_EQ(s.first_frame, 261);
  EXPECT_EQ(s.last_frame, 280);
  EXPECT_NEAR(s.speed_mps, 1.2, 1e-12);
  EXPECT_NEAR(s.crossing_y_m, 0.1, 1e-12);
  EXPECT_TRUE(s.scored);  // blue's goal came 20 frames later

  EXPECT_EQ(a.play.shots[1].team, TeamColor::Yellow);
  EXPECT_EQ(a.play.shots[1].first_frame, 500);
  EXPECT_EQ(a.play.shots[1].last_frame, 510);
  EXPECT_EQ(a.play.shots[1].robot_id, -1);
  EXPECT_EQ(a.play.shots[2].first_frame, 520);
  // Yellow scored at 590, 1.13 s after this attempt's last frame: not this attempt's goal.
  EXPECT_FALSE(a.play.shots[2].scored);
}

}  // namespace
}  // namespace vsss::analysis::test

// Behaviour quality on staged logs: each definition on a scripted motion that must be counted
// (a robot rocking near the ball, driving back and forth, pushing a wall, two robots pushing each
// other) and on the look-alikes it must not count (noise, a goalkeeper waiting on its line, a
// brief contact, play stopped). Yellow defends x > 0 and has traces; blue is a chaser without.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/geometry/angle.h"
#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

constexpr double kHalfRobot = 0.0375;

// A log of `frames` frames: staged_frame(n) changed by `frame`, yellow's staged_trace(n) changed
// by `trace` when there is one, and the referee commands given (GAME_ON from frame 0 by default).
struct Stage {
  int frames = 600;
  std::function<void(Frame&)> frame = [](Frame&) {};
  std::function<void(TickTrace&)> trace;
  std::vector<std::pair<std::int64_t, vsss::Foul>> referee{{0, vsss::Foul::GameOn}};
};

MatchAnalysis analyse_stage(const Stage& s, const AnalysisOptions& options = {}) {
  StagedMatch m;
  return m.analyse_with(
      [&](replay::MatchLogWriter& w) {
        for (const auto& [frame, foul] : s.referee) w.add_referee(frame, RefereeCommand{foul});
        for (std::int64_t n = 0; n < s.frames; ++n) {
          Frame f = staged_frame(n);
          s.frame(f);
          w.add_frame(f);
          if (s.trace) {
            TickTrace t = staged_trace(n);
            s.trace(t);
            w.add_trace(TeamColor::Yellow, t);
          }
        }
      },
      options);
}

QualityAnalysis quality_of(const Stage& s, const AnalysisOptions& options = {}) {
  return analyse_stage(s, options).quality;
}

const RobotQuality& robot(const QualityAnalysis& q, TeamColor team, int id) {
  for (const RobotQuality& r : q.robots)
    if (r.team == team && r.robot_id == id) return r;
  throw std::out_of_range("no such robot");
}

const TeamQuality& team(const QualityAnalysis& q, TeamColor c) {
  for (const TeamQuality& t : q.teams)
    if (t.team == c) return t;
  throw std::out_of_range("no such team");
}

void place(RobotObservation& r, Vec2 p, double heading_rad = 0.0) {
  r.pose.position_m = p;
  r.pose.heading_rad = heading_rad;
}

void put_ball(Frame& f, Vec2 p) {
  f.ball.seen = true;
  f.ball.position_m = p;
}

// Back and forth along x at `speed`, turning round every `half` frames (the first turn at
// frame `first_turn`): a triangle wave around x0.
double back_and_forth_x(std::int64_t n, double x0, double speed, int half, int first_turn) {
  const double t = static_cast<double>(n - first_turn + 4 * half);  // positive, same phase
  const double phase = std::fmod(t, 2.0 * half);
  const double leg = phase < half ? phase : 2.0 * half - phase;
  return x0 + speed * kPeriodS * leg;
}

// The FIRASim case: 8 cm from the still ball, the robot alternates every 4 frames between a
// shot at -40/-50 rad/s and an approach at +22/+33 rad/s, rocking by 3 mm.
TEST(AnalysisQuality, RockingRobotReversesItsCommandsSitsStillNearTheBallAndIsStuck) {
  Stage s;
  s.frame = [](Frame& f) {
    put_ball(f, {0.38, 0.0});
    const double wobble =
        0.003 * std::sin(2.0 * std::numbers::pi * static_cast<double>(f.number) / 8.0);
    place(f.yellow[0], {0.30 + wobble, 0.0});
  };
  s.trace = [](TickTrace& t) {
    const bool shot = (t.frame_number / 4) % 2 == 0;
    t.robots[0].command = shot ? WheelCommand{-40, -50} : WheelCommand{22, 33};
  };
  const QualityAnalysis q = quality_of(s);
  EXPECT_NEAR(q.game_on_s, 10.0, 1e-9);
  const RobotQuality& r = robot(q, TeamColor::Yellow, 0);
  // A flip at frames 4, 8, ..., 596: 149 in 10 s.
  ASSERT_TRUE(r.commanded_reversals);
  EXPECT_EQ(*r.commanded_reversals, 149);
  EXPECT_NEAR(*r.commanded_reversals_per_min, 894.0, 1e-9);
  EXPECT_NEAR(r.stationary_near_ball_pct, 100.0, 1e-9);
  EXPECT_NEAR(r.stationary_near_ball_s, 10.0, 1e-9);
  ASSERT_TRUE(r.stuck_pct);
  EXPECT_NEAR(*r.stuck_pct, 100.0, 1e-9);
  // The others rest far from the ball with no command.
  const RobotQuality& other = robot(q, TeamColor::Yellow, 1);
  EXPECT_EQ(*other.commanded_reversals, 0);
  EXPECT_EQ(other.stationary_near_ball_s, 0.0);
  EXPECT_EQ(*other.stuck_s, 0.0);
  const TeamQuality& yellow = team(q, TeamColor::Yellow);
  EXPECT_NEAR(yellow.commanded_reversals_per_min->max, 894.0, 1e-9);
  EXPECT_NEAR(yellow.commanded_reversals_per_min->mean, 894.0 / 3.0, 1e-9);
  EXPECT_NEAR(yellow.stuck_pct->mean, 100.0 / 3.0, 1e-9);
}

TEST(AnalysisQuality, DrivingBackAndForthReversesTheTravelButTurningRoundDoesNot) {
  Stage s;
  s.frame = [](Frame& f) {
    // Robot 1: 0.3 m/s forward, then backward, turning every 30 frames (at 30, 60, ..., 570).
    place(f.yellow[1], {back_and_forth_x(f.number, -0.1, 0.3, 30, 0), 0.2});
    // Robot 2: forward along +x for 2 s, turns on the spot by pi in 0.5 s, forward back along -x.
    const double n = static_cast<double>(f.number), v = 0.2 * kPeriodS;
    if (f.number < 120)
      place(f.yellow[2], {-0.3 + v * n, -0.2}, 0.0);
    else if (f.number < 150)
      place(f.yellow[2], {-0.3 + v * 120, -0.2}, std::numbers::pi * (n - 120) / 30.0);
    else if (f.number < 270)
      place(f.yellow[2], {-0.3 + v * (270 - n), -0.2}, std::numbers::pi);
    else
      place(f.yellow[2], {-0.3, -0.2}, std::numbers::pi);
  };
  s.trace = [](TickTrace& t) {
    const bool out = (t.frame_number / 30) % 2 == 0;
    t.robots[1].command = out ? WheelCommand{15, 15} : WheelCommand{-15, -15};
    t.robots[2].command = t.frame_number < 120 || (t.frame_number >= 150 && t.frame_number < 270)
                              ? WheelCommand{10, 10}
                          : t.frame_number < 150 ? WheelCommand{-8, 8}
                                                 : WheelCommand{};
  };
  const QualityAnalysis q = quality_of(s);
  const RobotQuality& rocking = robot(q, TeamColor::Yellow, 1);
  EXPECT_EQ(rocking.reversals, 19);
  EXPECT_NEAR(rocking.reversals_per_min, 114.0, 1e-9);
  EXPECT_EQ(*rocking.commanded_reversals, 19);
  const RobotQuality& turner = robot(q, TeamColor::Yellow, 2);
  EXPECT_EQ(turner.reversals, 0);
  EXPECT_EQ(*turner.commanded_reversals, 0);  // -8/+8 is a turn: (l + r) / 2 = 0
  EXPECT_EQ(*turner.stuck_s, 0.0);            // it turned: progress
  EXPECT_EQ(team(q, TeamColor::Yellow).reversals_per_min.max, rocking.reversals_per_min);
  // Each reversal listed, at a turn of the rocking robot's commands (every 30 frames, the travel
  // following a few frames later), its sign the new direction, none for the turner.
  std::vector<Reversal> listed;
  for (const Reversal& r : q.reversals)
    if (r.team == TeamColor::Yellow) listed.push_back(r);
  ASSERT_EQ(listed.size(), 19u);
  for (std::size_t k = 0; k < listed.size(); ++k) {
    const Reversal& r = listed[k];
    SCOPED_TRACE(k);
    EXPECT_EQ(r.robot_id, 1);
    const std::int64_t turn = 30 * static_cast<std::int64_t>(k + 1);
    EXPECT_GE(r.frame, turn - 6);
    EXPECT_LE(r.frame, turn + 6);
    EXPECT_GT(r.speed_mps * (k % 2 == 0 ? -1.0 : 1.0), 0.05) << "the new direction";
    EXPECT_NEAR(r.place_m.y, 0.2, 1e-9);
    ASSERT_TRUE(r.role);
  }
  const auto csv = table_named(tables(q), "quality_reversals");
  ASSERT_EQ(csv.rows.size(), q.reversals.size());
  EXPECT_EQ(cell_text(csv.at(0, "robot")), "1");
  EXPECT_EQ(cell_text(csv.at(0, "frame")), std::to_string(listed[0].frame));

  // Only speeds beyond the hysteresis count: at +-0.5 m/s, 0.3 m/s never flips.
  AnalysisOptions o;
  o.reversal_speed_mps = 0.5;
  EXPECT_EQ(robot(quality_of(s, o), TeamColor::Yellow, 1).reversals, 0);
}

TEST(AnalysisQuality, NoiseOfTwoMillimetresMakesNoReversals) {
  std::mt19937_64 rng(11);  // mt19937_64's output is fixed by the standard
  const auto gaussian = [&rng] {
    const double u1 = 1.0 - static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  };
  // 60 s: robots at rest, robot 0 of yellow driving round a circle at 0.2 m/s, all seen with
  // 2 mm (one sigma) on each coordinate and 0.01 rad on the heading; the ball still 10 cm from
  // yellow 1.
  std::vector<Frame> frames;
  for (std::int64_t n = 0; n < 3600; ++n) {
    Frame f = staged_frame(n);
    const double a = 0.2 / 0.15 * static_cast<double>(n) * kPeriodS;
    place(f.yellow[0], Vec2{-0.4, 0.2} + Vec2::from_polar(0.15, a), a + std::numbers::pi / 2);
    put_ball(f, {0.1, 0.5});
    f.ball.position_m += Vec2{gaussian(), gaussian()} * 0.002;
    for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue})
      for (RobotObservation& r : f.team(c)) {
        r.pose.position_m += Vec2{gaussian(), gaussian()} * 0.002;
        r.pose.heading_rad += gaussian() * 0.01;
      }
    frames.push_back(f);
  }
  Stage s;
  s.frames = static_cast<int>(frames.size());
  s.frame = [&frames](Frame& f) { f = frames[static_cast<std::size_t>(f.number)]; };
  s.trace = [](TickTrace& t) { t.robots[0].command = {8.5, 11.5}; };
  const QualityAnalysis q = quality_of(s);
  ASSERT_EQ(q.robots.size(), 6u);
  for (const RobotQuality& r : q.robots) {
    EXPECT_EQ(r.reversals, 0) << to_string(r.team) << " " << r.robot_id;
    EXPECT_EQ(r.jams, 0);
  }
  // Still near the ball, noise or not; the others are 0.5 m from it.
  EXPECT_GT(robot(q, TeamColor::Yellow, 1).stationary_near_ball_pct, 99.5);
  EXPECT_EQ(*robot(q, TeamColor::Yellow, 0).stuck_s, 0.0);  // commanded, and moving

  // The same noise over a 3-frame window (the speed of two frames' difference) flips often.
  AnalysisOptions o;
  o.reversal_window_s = 3.0 * kPeriodS;
  EXPECT_GT(robot(quality_of(s, o), TeamColor::Yellow, 1).reversals, 20);
}

// Near the ball is within 15 cm of it, still is slower than 2 cm/s over 0.5 s: robot 0 circles
// the ball 12 cm from it at 0.3 m/s, robot 1 waits 14 cm from it, robot 2 20 cm from it.
TEST(AnalysisQuality, OnlyARobotStillNearTheBallIsStationaryNearIt) {
  Stage s;
  s.frame = [](Frame& f) {
    const Vec2 ball{0.0, 0.0};
    put_ball(f, ball);
    const double a = 0.3 / 0.12 * static_cast<double>(f.number) * kPeriodS;
    place(f.yellow[0], ball + Vec2::from_polar(0.12, a), a + std::numbers::pi / 2);
    place(f.yellow[1], ball + Vec2{0.14, 0.0});
    place(f.yellow[2], ball + Vec2{-0.20, 0.0});
  };
  const QualityAnalysis q = quality_of(s);
  EXPECT_EQ(robot(q, TeamColor::Yellow, 0).stationary_near_ball_s, 0.0);
  EXPECT_NEAR(robot(q, TeamColor::Yellow, 1).stationary_near_ball_pct, 100.0, 1e-9);
  EXPECT_EQ(robot(q, TeamColor::Yellow, 2).stationary_near_ball_s, 0.0);
  EXPECT_NEAR(team(q, TeamColor::Yellow).stationary_near_ball_pct.mean, 100.0 / 3.0, 1e-9);
  EXPECT_NEAR(team(q, TeamColor::Yellow).stationary_near_ball_s, 10.0, 1e-9);
}

// The goalkeeper waits on its line (yellow defends +x) with corrections of a few rad/s, the
// assistant holds its spot with no command, and robot 0 spins on the spot at -20/+20 rad/s (Goal
// Spin): none of them is stuck, nor against a wall.
TEST(AnalysisQuality, GoalkeeperWaitingOnItsLineIsNotStuck) {
  Stage s;
  s.frame = [](Frame& f) {
    place(f.yellow[2], {0.70, 0.0}, std::numbers::pi / 2);
    place(f.yellow[1], {0.3, 0.3});
    place(f.yellow[0], {-0.3, 0.0}, wrap_angle_rad(4.0 * static_cast<double>(f.number) * kPeriodS));
  };
  s.trace = [](TickTrace& t) {
    t.robots[2].command = t.frame_number % 2 ? WheelCommand{2, -2} : WheelCommand{-1.5, 1};
    t.robots[0].command = {-20, 20};
  };
  const QualityAnalysis q = quality_of(s);
  const RobotQuality& keeper = robot(q, TeamColor::Yellow, 2);
  EXPECT_EQ(*keeper.stuck_s, 0.0);
  EXPECT_EQ(*keeper.commanded_reversals, 0);
  EXPECT_EQ(keeper.wall_s, 0.0);  // in front of the goal mouth
  EXPECT_EQ(*robot(q, TeamColor::Yellow, 1).stuck_s, 0.0);
  EXPECT_EQ(*robot(q, TeamColor::Yellow, 0).stuck_s, 0.0);  // it turns: progress
  EXPECT_EQ(team(q, TeamColor::Yellow).stuck_pct->max, 0.0);

  // On the same spot, commanded at 20 rad/s, it is stuck from the first frame.
  Stage pushing = s;
  pushing.trace = [](TickTrace& t) { t.robots[2].command = {20, 20}; };
  EXPECT_NEAR(*robot(quality_of(pushing), TeamColor::Yellow, 2).stuck_pct, 100.0, 1e-9);
}

TEST(AnalysisQuality, RobotPushingAWallIsStuckAndAgainstTheWall) {
  Stage s;
  s.frames = 300;
  s.frame = [](Frame& f) {
    // Robot 0 faces the wall at y = -0.65, 1 mm off it, shaking by half a millimetre.
    const double shake = 0.0005 * std::sin(static_cast<double>(f.number));
    place(f.yellow[0], {0.3 + shake, -(0.65 - kHalfRobot - 0.001)}, -std::numbers::pi / 2);
    // Robot 1 drives along the wall at y = +0.65, 5 mm off it, at 0.2 m/s.
    place(f.yellow[1],
          {-0.5 + 0.2 * kPeriodS * static_cast<double>(f.number), 0.65 - kHalfRobot - 0.005});
  };
  s.trace = [](TickTrace& t) {
    t.robots[0].command = {30, 30};
    t.robots[1].command = {10, 10};
  };
  const QualityAnalysis q = quality_of(s);
  const RobotQuality& pusher = robot(q, TeamColor::Yellow, 0);
  EXPECT_NEAR(*pusher.stuck_s, 5.0, 1e-9);
  EXPECT_NEAR(*pusher.stuck_pct, 100.0, 1e-9);
  EXPECT_NEAR(pusher.wall_pct, 100.0, 1e-9);
  const RobotQuality& runner = robot(q, TeamColor::Yellow, 1);
  EXPECT_EQ(*runner.stuck_s, 0.0);
  EXPECT_NEAR(runner.wall_pct, 100.0, 1e-9);
  EXPECT_EQ(robot(q, TeamColor::Yellow, 2).wall_s, 0.0);
  const TeamQuality& yellow = team(q, TeamColor::Yellow);
  EXPECT_NEAR(*yellow.stuck_s, 5.0, 1e-9);
  EXPECT_NEAR(yellow.wall_s, 10.0, 1e-9);
  EXPECT_NEAR(yellow.wall_pct.mean, 200.0 / 3.0, 1e-9);
}

// Each robot rests at one place for 60 frames: against a wall (within 1 cm of touching it) or
// not, by the body's extent at its heading, beside or in front of a goal, in a corner.
TEST(AnalysisQuality, WallContactFollowsTheWallsTheGoalMouthAndTheCorners) {
  const double diagonal = kHalfRobot * std::numbers::sqrt2;
  Stage s;
  s.frames = 60;
  s.frame = [&](Frame& f) {
    place(f.yellow[0], {0.0, 0.65 - kHalfRobot - 0.005});  // side wall, 5 mm: against
    place(f.yellow[1], {-0.3, 0.65 - kHalfRobot - 0.02});  // 2 cm: not
    place(f.yellow[2], {0.3, 0.65 - diagonal - 0.005},
          std::numbers::pi / 4);                              // turned, corner 5 mm off
    place(f.blue[0], {-(0.75 - kHalfRobot - 0.005), 0.0});    // in front of the goal: not
    place(f.blue[1], {-(0.75 - kHalfRobot - 0.005), -0.35});  // beside the goal: against
    // Near the corner (x, y > 0): 1.4 mm off the corner triangle, 1.75 cm off the end wall.
    place(f.blue[2], {0.695, 0.558});
  };
  const QualityAnalysis q = quality_of(s);
  const double all = 1.0;  // 60 frames
  EXPECT_NEAR(robot(q, TeamColor::Yellow, 0).wall_s, all, 1e-9);
  EXPECT_EQ(robot(q, TeamColor::Yellow, 1).wall_s, 0.0);
  EXPECT_NEAR(robot(q, TeamColor::Yellow, 2).wall_s, all, 1e-9);
  EXPECT_EQ(robot(q, TeamColor::Blue, 0).wall_s, 0.0);
  EXPECT_NEAR(robot(q, TeamColor::Blue, 1).wall_s, all, 1e-9);
  EXPECT_NEAR(robot(q, TeamColor::Blue, 2).wall_s, all, 1e-9);

  // With the heading along x, yellow 2 is 2 cm off the wall; without the corner triangles blue
  // 2 would be too (a 5 mm margin leaves the end wall out).
  Stage turned = s;
  turned.frame = [&](Frame& f) {
    s.frame(f);
    f.yellow[2].pose.heading_rad = 0.0;
  };
  EXPECT_EQ(robot(quality_of(turned), TeamColor::Yellow, 2).wall_s, 0.0);
  Stage square = s;
  square.frame = [&](Frame& f) {
    s.frame(f);
    place(f.blue[2], {0.695, 0.50});  // the same distance from the end wall, clear of the corner
  };
  EXPECT_EQ(robot(quality_of(square), TeamColor::Blue, 2).wall_s, 0.0);
}

// Yellow 0 drives up to blue 0 (21 cm in 1 s), the two stay 8 cm apart for 2 s, then it backs
// off: one jam of about 2 s (the still speed is taken over 0.5 s, so its ends move a little).
TEST(AnalysisQuality, TwoRobotsPushingEachOtherForTwoSecondsAreAJam) {
  Stage s;
  s.frames = 300;
  s.frame = [](Frame& f) {
    const double n = static_cast<double>(f.number), v = 0.21 * kPeriodS;
    const double x = f.number < 60 ? -0.25 + v * n : f.number < 180 ? -0.04 : -0.04 - v * (n - 180);
    place(f.yellow[0], {std::max(x, -0.25), 0.0});
    place(f.blue[0], {0.04, 0.0}, std::numbers::pi);
  };
  s.trace = [](TickTrace& t) {
    t.robots[0].command = {12, 12};
    t.robots[0].role = Role::Main;
  };
  const QualityAnalysis q = quality_of(s);
  ASSERT_EQ(q.jams.size(), 1u);
  const JamEpisode& j = q.jams[0];
  EXPECT_EQ(j.robots, (std::vector<JamRobot>{{TeamColor::Yellow, 0}, {TeamColor::Blue, 0}}));
  EXPECT_NEAR(static_cast<double>(j.first_frame), 60.0, 8.0);
  EXPECT_NEAR(static_cast<double>(j.last_frame), 179.0, 8.0);
  EXPECT_GT(j.duration_s, 1.7);  // the window's lag at both ends
  EXPECT_LE(j.duration_s, 2.0 + 1e-9);
  EXPECT_NEAR(j.duration_s, static_cast<double>(j.last_frame - j.first_frame + 1) * kPeriodS, 1e-9);
  EXPECT_NEAR(j.place_m.x, 0.0, 0.005);
  EXPECT_NEAR(j.place_m.y, 0.0, 1e-9);
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    EXPECT_EQ(team(q, c).jams, 1);
    EXPECT_NEAR(team(q, c).jam_s, j.duration_s, 1e-9);
    EXPECT_EQ(robot(q, c, 0).jams, 1);
    EXPECT_EQ(robot(q, c, 1).jams, 0);
  }
  // Commanded at 12 rad/s against blue for more than a second: stuck as well.
  EXPECT_GT(*robot(q, TeamColor::Yellow, 0).stuck_s, 1.5);

  const auto csv = table_named(tables(q), "quality_jams");
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(cell_text(csv.at(0, "robots")), "yellow 0; blue 0");

  // Yellow 0's stuck time is two episodes: at the jam, and from about frame 240 on, where it is
  // held at x = -0.25 while still commanded forward. Both as the role its trace gave.
  ASSERT_EQ(q.stuck.size(), 2u);
  const StuckEpisode& e = q.stuck[0];
  EXPECT_EQ(e.team, TeamColor::Yellow);
  EXPECT_EQ(e.robot_id, 0);
  EXPECT_EQ(e.role, Role::Main);
  EXPECT_NEAR(e.duration_s, static_cast<double>(e.last_frame - e.first_frame + 1) * kPeriodS, 1e-9);
  EXPECT_NEAR(static_cast<double>(e.first_frame), 60.0, 8.0);
  EXPECT_NEAR(static_cast<double>(e.last_frame), 180.0, 8.0);
  EXPECT_NEAR(e.place_m.x, -0.04, 0.005);
  EXPECT_NEAR(e.place_m.y, 0.0, 1e-9);
  const StuckEpisode& later = q.stuck[1];
  EXPECT_GT(later.first_frame, e.last_frame + 1);  // moving in between
  EXPECT_NEAR(later.place_m.x, -0.25, 0.01);       // the window reaches back into the last cm
  EXPECT_NEAR(e.duration_s + later.duration_s, *robot(q, TeamColor::Yellow, 0).stuck_s, 1e-9);
  const auto stuck_csv = table_named(tables(q), "quality_stuck");
  ASSERT_EQ(stuck_csv.rows.size(), 2u);
  EXPECT_EQ(cell_text(stuck_csv.at(0, "team")), "yellow");
  EXPECT_EQ(cell_text(stuck_csv.at(0, "role")), "main");
}

// Yellow 0 and blue 0 pass each other 6 cm apart; yellow 1 stops 8 cm from blue 1 for 0.6 s.
TEST(AnalysisQuality, ABriefContactIsNotAJam) {
  Stage s;
  s.frames = 180;
  s.frame = [](Frame& f) {
    const double n = static_cast<double>(f.number), v = 0.3 * kPeriodS;
    place(f.yellow[0], {-0.3 + v * std::min(n, 120.0), 0.03});
    place(f.blue[0], {0.3 - v * std::min(n, 120.0), -0.03}, std::numbers::pi);
    const double w = 0.21 * kPeriodS;
    const double x = f.number < 60   ? -0.25 + w * n
                     : f.number < 96 ? -0.04
                                     : std::max(-0.25, -0.04 - w * (n - 96));
    place(f.yellow[1], {x, 0.35});
    place(f.blue[1], {0.04, 0.35}, std::numbers::pi);
  };
  const QualityAnalysis q = quality_of(s);
  EXPECT_TRUE(q.jams.empty());
  EXPECT_EQ(team(q, TeamColor::Yellow).jams, 0);

  // With jams from 0.3 s on, the stop counts, the passing still does not.
  AnalysisOptions o;
  o.jam_min_duration_s = 0.3;
  const QualityAnalysis shorter = quality_of(s, o);
  ASSERT_EQ(shorter.jams.size(), 1u);
  EXPECT_EQ(shorter.jams[0].robots,
            (std::vector<JamRobot>{{TeamColor::Yellow, 1}, {TeamColor::Blue, 1}}));
}

// STOP for 5 s, GAME_ON for 3 s, a free ball for 1 s, GAME_ON for 1 s: only the 4 s of play
// count, and a reversal never spans a stop.
TEST(AnalysisQuality, OnlyGameOnCounts) {
  Stage s;
  s.referee = {{0, vsss::Foul::Stop},
               {300, vsss::Foul::GameOn},
               {480, vsss::Foul::FreeBall},
               {540, vsss::Foul::GameOn}};
  s.frame = [](Frame& f) {
    place(f.yellow[0], {0.0, 0.65 - kHalfRobot - 0.005});
    // Turning at frames 315, 345, ...: 6 turns in the first stretch of play, 2 in the second.
    place(f.yellow[1], {back_and_forth_x(f.number, -0.1, 0.3, 30, 15), 0.2});
  };
  s.trace = [](TickTrace& t) { t.robots[0].command = {20, 20}; };
  const MatchAnalysis a = analyse_stage(s);
  const QualityAnalysis& q = a.quality;
  EXPECT_EQ(q.game_on_frames, 240);
  EXPECT_NEAR(q.game_on_s, 4.0, 1e-9);
  const RobotQuality& walled = robot(q, TeamColor::Yellow, 0);
  EXPECT_NEAR(walled.wall_s, 4.0, 1e-9);
  EXPECT_NEAR(walled.wall_pct, 100.0, 1e-9);
  EXPECT_NEAR(walled.seen_s, 4.0, 1e-9);
  // Stuck needs a whole second of play without a stop: the 3 s stretch is stuck, the second
  // one (60 frames) is one frame short of a window.
  EXPECT_NEAR(*walled.stuck_s, 3.0, 1e-9);
  EXPECT_EQ(robot(q, TeamColor::Yellow, 1).reversals, 8);
  EXPECT_NEAR(robot(q, TeamColor::Yellow, 1).reversals_per_min, 120.0, 1e-9);

  // Blue has no traces: its commanded figures and stuck are not known, and its cells empty.
  EXPECT_FALSE(robot(q, TeamColor::Blue, 0).stuck_s);
  EXPECT_FALSE(team(q, TeamColor::Blue).stuck_pct);
  const std::vector<Table> all = tables(a);
  const Table teams = table_named(all, "quality_teams");
  const auto blue_row = find_row(teams, {{"team", "blue"}});
  ASSERT_TRUE(blue_row);
  EXPECT_EQ(cell_text(teams.at(*blue_row, "stuck_pct_mean")), "");
  EXPECT_EQ(cell_text(teams.at(*blue_row, "robots")), "3");
  const auto yellow_row = find_row(teams, {{"team", "yellow"}});
  ASSERT_TRUE(yellow_row);
  EXPECT_EQ(cell_text(teams.at(*yellow_row, "wall_s")), "4");
  const Table robots = table_named(all, "quality_robots");
  const auto row = find_row(robots, {{"team", "blue"}, {"robot", "2"}});
  ASSERT_TRUE(row);
  EXPECT_EQ(cell_text(robots.at(*row, "commanded_reversals")), "");
  EXPECT_EQ(cell_text(robots.at(*row, "reversals")), "0");
}

// A log without any referee command (staged, or a session without a referee): all of it is play.
TEST(AnalysisQuality, WithoutRefereeCommandsEveryFrameIsPlay) {
  Stage s;
  s.frames = 120;
  s.referee.clear();
  const QualityAnalysis q = quality_of(s);
  EXPECT_EQ(q.game_on_frames, 120);
  EXPECT_NEAR(robot(q, TeamColor::Blue, 2).seen_s, 2.0, 1e-9);
}

}  // namespace
}  // namespace vsss::analysis::test

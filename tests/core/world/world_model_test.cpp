// The world model: velocities from positions, lost objects predicted then absent, bad
// coordinates rejected and counted, mirroring for a team that defends +x, the referee's state.
#include "core/world/world_model.h"
#include "tests/support/observations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace vsss {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::ball_frame;
using test::frame_at;

RobotObservation robot(int id, Vec2 p, double heading) {
  return test::seen_robot(id, p, heading);
}

TEST(WorldModel, BallVelocityEstimatedFromPositions) {
  WorldModelSettings settings;
  settings.ball_decel_mps2 = 0.0;  // the staged ball does not slow down
  WorldModel w({}, TeamColor::Yellow, false, settings);
  const Vec2 v{0.6, -0.3};
  w.update(ball_frame(0, {0, 0}), test::game_on());
  EXPECT_EQ(w.state().ball.velocity_mps, Vec2{});  // nothing to difference yet
  for (int n = 1; n <= 30; ++n) {
    w.update(ball_frame(n, v * (n * test::kFramePeriodS)), test::game_on());
  }
  EXPECT_NEAR(w.state().ball.velocity_mps.x, v.x, 1e-3);
  EXPECT_NEAR(w.state().ball.velocity_mps.y, v.y, 1e-3);
  // The ball stops: the estimate follows within a few frames, without a jump.
  const Vec2 last = v * (30 * test::kFramePeriodS);
  for (int n = 31; n <= 45; ++n) {
    w.update(ball_frame(n, last), test::game_on());
  }
  EXPECT_NEAR(w.state().ball.velocity_mps.x, 0.0, 0.02);
}

TEST(WorldModel, SourceVelocityIsTakenAsGiven) {
  WorldModel w({}, TeamColor::Yellow, false);
  Frame f = ball_frame(0, {0.1, 0.2});
  f.ball.has_velocity = true;
  f.ball.velocity_mps = {-1.0, 0.5};
  w.update(f, test::game_on());
  EXPECT_EQ(w.state().ball.velocity_mps, (Vec2{-1.0, 0.5}));
}

TEST(WorldModel, RobotVelocityAndTurnRateEstimated) {
  WorldModel w({}, TeamColor::Blue, false);
  for (int n = 0; n <= 30; ++n) {
    Frame f = frame_at(n);
    f.blue = {robot(3, {0.2 * n * test::kFramePeriodS, 0.1}, 1.0 * n * test::kFramePeriodS)};
    w.update(f, test::game_on());
  }
  ASSERT_EQ(w.state().allies.size(), 1u);
  const RobotState& r = w.state().allies[0];
  EXPECT_EQ(r.id, 3);
  EXPECT_NEAR(r.velocity_mps.x, 0.2, 1e-3);
  EXPECT_NEAR(r.velocity_mps.y, 0.0, 1e-9);
  EXPECT_NEAR(r.angular_velocity_radps, 1.0, 1e-3);
  EXPECT_TRUE(w.state().opponents.empty());
}

TEST(WorldModel, TurnRateAcrossTheAngleWrap) {
  WorldModel w({}, TeamColor::Blue, false);
  for (int n = 0; n <= 20; ++n) {
    Frame f = frame_at(n);
    f.blue = {robot(0, {0, 0},
                    std::remainder(std::numbers::pi - 0.1 + 0.6 * n * test::kFramePeriodS,
                                   2 * std::numbers::pi))};
    w.update(f, test::game_on());
  }
  EXPECT_NEAR(w.state().allies[0].angular_velocity_radps, 0.6, 1e-3);
}

TEST(WorldModel, LostBallPredictedForwardThenAbsent) {
  WorldModelSettings settings;
  settings.max_frames_unseen = 5;
  WorldModel w({}, TeamColor::Yellow, false, settings);
  Frame f = ball_frame(0, {0.0, 0.0});
  f.ball.has_velocity = true;
  f.ball.velocity_mps = {0.6, 0.0};
  w.update(f, test::game_on());
  for (int n = 1; n <= 5; ++n) {
    w.update(frame_at(n), test::game_on());  // not seen
    const BallState& b = w.state().ball;
    ASSERT_TRUE(b.present) << n;
    EXPECT_EQ(b.frames_unseen, n);
    // Rolling on, slowing at the constant rolling deceleration.
    const double t = n * test::kFramePeriodS, a = settings.ball_decel_mps2;
    EXPECT_NEAR(b.position_m.x, 0.6 * t - a * t * t / 2, 1e-12) << n;
    EXPECT_NEAR(b.velocity_mps.x, 0.6 - a * t, 1e-12) << n;
    EXPECT_EQ(b.position_m.y, 0.0);
  }
  w.update(frame_at(6), test::game_on());
  EXPECT_FALSE(w.state().ball.present);
  EXPECT_EQ(w.state().ball.velocity_mps, Vec2{});
  // Seen again: present at once.
  w.update(ball_frame(7, {0.3, 0.1}), test::game_on());
  EXPECT_TRUE(w.state().ball.present);
  EXPECT_EQ(w.state().ball.position_m, (Vec2{0.3, 0.1}));
  EXPECT_EQ(w.state().ball.frames_unseen, 0);
}

TEST(WorldModel, BallSeenAgainAfterAShortLossKeepsItsVelocity) {
  WorldModel w({}, TeamColor::Yellow, false);
  const Vec2 v{-1.2, 0.2};
  for (int n = 0; n <= 20; ++n)
    w.update(ball_frame(n, v * (n * test::kFramePeriodS)), test::game_on());
  w.update(frame_at(21), test::game_on());  // one frame missed
  w.update(ball_frame(22, v * (22 * test::kFramePeriodS)), test::game_on());
  // A fast ball does not look still for a frame: the goalkeeper keeps predicting.
  EXPECT_NEAR(w.state().ball.velocity_mps.x, v.x, 0.05);
  EXPECT_NEAR(w.state().ball.velocity_mps.y, v.y, 0.05);
}

TEST(WorldModel, LostRobotPredictedThenAbsent) {
  WorldModel w({}, TeamColor::Yellow, false);
  for (int n = 0; n <= 20; ++n) {
    Frame f = frame_at(n);
    f.yellow = {robot(1, {0.3 * n * test::kFramePeriodS, 0.0}, 0.0)};
    w.update(f, test::game_on());
  }
  const double x20 = w.state().allies[0].pose.position_m.x;
  for (int n = 21; n < 21 + 15; ++n) {  // max_frames_unseen = 15
    w.update(frame_at(n), test::game_on());
    ASSERT_TRUE(w.state().allies[0].present) << n;
  }
  EXPECT_NEAR(w.state().allies[0].pose.position_m.x, x20 + 0.3 * 15 * test::kFramePeriodS, 1e-3);
  w.update(frame_at(36), test::game_on());
  EXPECT_FALSE(w.state().allies[0].present);
  EXPECT_EQ(w.state().allies.size(), 1u);  // the slot stays, in id order
}

TEST(WorldModel, NaNAndFarOutOfFieldAreRejectedCountedAndIgnored) {
  WorldModel w({}, TeamColor::Yellow, false);
  WorldModel twin({}, TeamColor::Yellow, false);  // sees nothing instead of the bad values
  Frame good = ball_frame(0, {0.1, 0.2});
  good.yellow = {robot(0, {-0.5, 0.1}, 0.3)};
  good.blue = {robot(0, {0.5, -0.1}, 2.0)};
  w.update(good, test::game_on());
  twin.update(good, test::game_on());
  const Vec2 bad_positions[] = {{kNaN, 0.0},
                                {0.0, kNaN},
                                {5.0, 0.0},
                                {0.0, -3.0},
                                {std::numeric_limits<double>::infinity(), 0.0}};
  int n = 1;
  for (const Vec2 bad : bad_positions) {
    Frame f = ball_frame(n, bad);
    f.yellow = {robot(0, bad, 0.3)};
    f.blue = {robot(0, {0.5, -0.1}, kNaN)};
    w.update(f, test::game_on());
    twin.update(frame_at(n), test::game_on());
    ++n;
    const WorldState &a = w.state(), &b = twin.state();
    EXPECT_EQ(a.ball.position_m, b.ball.position_m);
    EXPECT_EQ(a.ball.velocity_mps, b.ball.velocity_mps);
    EXPECT_TRUE(a.ball.position_m.is_finite());
    EXPECT_EQ(a.allies[0].pose, b.allies[0].pose);
    EXPECT_EQ(a.opponents[0].pose, b.opponents[0].pose);
    EXPECT_TRUE(std::isfinite(a.opponents[0].pose.heading_rad));
  }
  EXPECT_EQ(w.counters().rejected_ball, 5);
  EXPECT_EQ(w.counters().rejected_robots, 10);
  EXPECT_EQ(twin.counters().rejected_ball, 0);
  // Still the last good values (nothing moved).
  EXPECT_EQ(w.state().ball.position_m, (Vec2{0.1, 0.2}));
  EXPECT_EQ(w.state().allies[0].pose.position_m, (Vec2{-0.5, 0.1}));
}

TEST(WorldModel, NaNVelocityFromTheSourceIsRejected) {
  WorldModel w({}, TeamColor::Yellow, false);
  w.update(ball_frame(0, {0.1, 0.2}), test::game_on());
  Frame f = ball_frame(1, {0.2, 0.2});
  f.ball.has_velocity = true;
  f.ball.velocity_mps = {kNaN, 0.0};
  w.update(f, test::game_on());
  EXPECT_EQ(w.counters().rejected_ball, 1);
  EXPECT_EQ(w.state().ball.position_m, (Vec2{0.1, 0.2}));
  EXPECT_TRUE(w.state().ball.velocity_mps.is_finite());
}

TEST(WorldModel, JustOutsideTheWallsIsStillAccepted) {
  // Vision of a ball in the goal (behind the end line) must not be rejected.
  WorldModel w({}, TeamColor::Yellow, false);
  w.update(ball_frame(0, {-0.80, 0.05}), test::game_on());
  EXPECT_TRUE(w.state().ball.present);
  EXPECT_EQ(w.counters().rejected_ball, 0);
}

TEST(WorldModel, MirroringRotatesTheFieldByPi) {
  WorldModel plain({}, TeamColor::Blue, false), mirrored({}, TeamColor::Blue, true);
  Frame f = ball_frame(0, {0.3, -0.2});
  f.ball.has_velocity = true;
  f.ball.velocity_mps = {0.5, 0.1};
  f.blue = {robot(0, {0.6, 0.1}, 0.25)};
  f.yellow = {robot(2, {-0.4, 0.3}, -2.0)};
  plain.update(f, test::game_on());
  mirrored.update(f, test::game_on());
  const WorldState &a = plain.state(), &b = mirrored.state();
  EXPECT_EQ(b.ball.position_m, -a.ball.position_m);
  EXPECT_EQ(b.ball.velocity_mps, -a.ball.velocity_mps);
  EXPECT_EQ(b.allies[0].pose.position_m, (Vec2{-0.6, -0.1}));
  EXPECT_NEAR(b.allies[0].pose.heading_rad, 0.25 - std::numbers::pi, 1e-12);
  EXPECT_NEAR(b.opponents[0].pose.heading_rad, -2.0 + std::numbers::pi, 1e-12);
  // Its own goal is always at x = -L/2 in its frame: a robot near the +x goal is near its own.
  EXPECT_LT(distance(b.allies[0].pose.position_m, b.field.own_goal_centre()), 0.2);
  // Field <-> team is its own inverse.
  EXPECT_EQ(mirrored.to_field(mirrored.to_team(Vec2{0.123, -0.456})), (Vec2{0.123, -0.456}));
  const Pose p{{0.2, 0.3}, 1.0};
  const Pose back = mirrored.to_field(mirrored.to_team(p));
  EXPECT_NEAR(back.heading_rad, 1.0, 1e-12);
  EXPECT_EQ(back.position_m, p.position_m);
  // Velocity estimated from positions is mirrored too.
  WorldModelSettings constant_speed;
  constant_speed.ball_decel_mps2 = 0.0;  // the staged ball does not slow down
  WorldModel m2({}, TeamColor::Blue, true, constant_speed);
  for (int n = 0; n <= 30; ++n)
    m2.update(ball_frame(n, Vec2{0.4, 0.0} * (n * test::kFramePeriodS)), test::game_on());
  EXPECT_NEAR(m2.state().ball.velocity_mps.x, -0.4, 1e-3);
}

TEST(WorldModel, MirroringSwapsOppositeQuadrants) {
  const WorldModel plain({}, TeamColor::Yellow, false), mirrored({}, TeamColor::Yellow, true);
  EXPECT_EQ(mirrored.to_team(Quadrant::Q1), Quadrant::Q3);
  EXPECT_EQ(mirrored.to_team(Quadrant::Q3), Quadrant::Q1);
  EXPECT_EQ(mirrored.to_team(Quadrant::Q2), Quadrant::Q4);
  EXPECT_EQ(mirrored.to_team(Quadrant::Q4), Quadrant::Q2);
  EXPECT_EQ(mirrored.to_team(Quadrant::None), Quadrant::None);
  for (const Quadrant q : {Quadrant::Q1, Quadrant::Q2, Quadrant::Q3, Quadrant::Q4}) {
    EXPECT_EQ(plain.to_team(q), q);
    // The mark of the quadrant, rotated, is the mark of the mirrored quadrant.
    const FieldGeometry f;
    EXPECT_EQ(f.free_ball_mark(mirrored.to_team(q)), -f.free_ball_mark(q));
  }
  // The referee's quadrant reaches the game state in the team frame.
  WorldModel w({}, TeamColor::Yellow, true);
  RefereeCommand r;
  r.foul = Foul::FreeBall;
  r.team = TeamColor::Blue;
  r.quadrant = Quadrant::Q2;
  w.update(ball_frame(0, {0, 0}), r);
  EXPECT_EQ(w.state().game.quadrant, Quadrant::Q4);
  EXPECT_FALSE(w.state().game.ours);
}

TEST(WorldModel, GameStateRemembersTheSetPieceAcrossStop) {
  WorldModel w({}, TeamColor::Yellow, false);
  RefereeCommand fb;
  fb.foul = Foul::FreeBall;
  fb.team = TeamColor::Yellow;
  fb.quadrant = Quadrant::Q1;
  RefereeCommand stop;
  stop.foul = Foul::Stop;
  int n = 0;
  for (int i = 0; i < 10; ++i) w.update(frame_at(n++), fb);
  EXPECT_EQ(w.state().game.foul, Foul::FreeBall);
  EXPECT_TRUE(w.state().game.ours);
  EXPECT_NEAR(w.state().game.since_command_s, 9 * test::kFramePeriodS, 1e-12);
  for (int i = 0; i < 10; ++i) w.update(frame_at(n++), stop);
  for (int i = 0; i < 10; ++i) {
    RefereeCommand on = test::game_on();
    on.timestamp_s = n * test::kFramePeriodS;  // every packet stamped anew
    w.update(frame_at(n++), on);
  }
  const GameState& g = w.state().game;
  EXPECT_EQ(g.foul, Foul::GameOn);
  EXPECT_EQ(g.last_set_piece, Foul::FreeBall);
  EXPECT_TRUE(g.last_set_piece_ours);
  EXPECT_NEAR(g.since_command_s, 9 * test::kFramePeriodS, 1e-9);

  // The GAME_ON used the free ball up: a later STOP (or HALT) and GAME_ON restart no set piece,
  // so Free Ball Foul Follow Line does not run again a second after it.
  for (const Foul f : {Foul::Stop, Foul::Halt}) {
    RefereeCommand pause;
    pause.foul = f;
    for (int i = 0; i < 5; ++i) w.update(frame_at(n++), pause);
    for (int i = 0; i < 5; ++i) w.update(frame_at(n++), test::game_on());
    EXPECT_EQ(w.state().game.foul, Foul::GameOn);
    EXPECT_FALSE(w.state().game.last_set_piece.has_value()) << to_string(f);
    EXPECT_FALSE(w.state().game.last_set_piece_ours);
  }
}

}  // namespace
}  // namespace vsss

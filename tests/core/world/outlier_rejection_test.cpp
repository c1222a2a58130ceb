// Outlier rejection (docs/world-model.md): a detection outside the Mahalanobis gate is not used
// and counted, so a one-frame vision glitch changes nothing a missing detection would not; a
// real jump (a set piece's placement, a kick) is taken once confirm_frames detections agree on
// it, or at once while the referee has play stopped.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include "core/team/team.h"
#include "core/trace/trace_diff.h"
#include "core/world/synthetic_frames.h"
#include "core/world/world_model.h"
#include "tests/support/observations.h"

namespace vsss {
namespace {

RefereeCommand command(Foul foul) {
  RefereeCommand r;
  r.foul = foul;
  return r;
}

using test::ball_frame;
using test::frame_at;

// A varied stretch of play (SyntheticFrames: the ball and six robots moving over the whole
// field, a few lost detections, shots), positions only for the ball as from a camera.
std::vector<Frame> play(int count, std::uint64_t seed = 3) {
  SyntheticFrames source(seed);
  std::vector<Frame> frames;
  for (int i = 0; i < count; ++i) frames.push_back(source.next());
  return frames;
}

// The frame's ball moved 30 cm toward the centre line (so it stays on the field).
Frame with_ball_glitch(Frame f) {
  f.ball.position_m.x += f.ball.position_m.x > 0 ? -0.30 : 0.30;
  return f;
}

struct TeamRun {
  std::vector<TickTrace> traces;
  std::vector<BallState> balls;
  WorldModelCounters counters;
};

TeamRun run_team(const std::vector<Frame>& frames) {
  static const auto config = std::make_shared<const TeamConfig>(load_team_config("config"));
  SteppingClock clock;
  Team team(config, {TeamColor::Yellow, false, 7, false}, clock);
  TeamRun r;
  for (const Frame& f : frames) {
    r.traces.push_back(team.tick(f, command(Foul::GameOn)));
    r.balls.push_back(team.world_model().state().ball);
  }
  r.counters = team.world_model().counters();
  return r;
}

bool same_roles_and_nodes(const TickTrace& a, const TickTrace& b) {
  if (a.switches != b.switches || a.robots.size() != b.robots.size()) return false;
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const RobotTrace &x = a.robots[i], &y = b.robots[i];
    if (x.role != y.role || x.root_status != y.root_status || x.nodes.size() != y.nodes.size() ||
        x.halted != y.halted)
      return false;
    for (std::size_t k = 0; k < x.nodes.size(); ++k)
      if (x.nodes[k].node_id != y.nodes[k].node_id || x.nodes[k].status != y.nodes[k].status)
        return false;
  }
  return true;
}

TEST(OutlierRejection, AOneFrameBallGlitchChangesNoRoleNoDecisionAndNotTheFilteredBall) {
  const std::vector<Frame> clean = play(360);
  auto seen_around = [&](int g) {
    return clean[g].ball.seen && clean[g - 1].ball.seen && clean[g + 1].ball.seen;
  };
  // A glitch at a frame where one of the two filters restarts (a multiple of
  // filter_memory_frames / 2), and at two where none does.
  int at_restart = 150;
  while (!seen_around(at_restart)) at_restart += 30;
  int between = 163;
  while (!seen_around(between) || between % 30 == 0) ++between;
  int late = 251;
  while (!seen_around(late) || late % 30 == 0) ++late;
  for (const int g : {at_restart, between, late}) {
    SCOPED_TRACE("glitch at frame " + std::to_string(g));
    std::vector<Frame> glitch = clean, missing = clean;
    glitch[g] = with_ball_glitch(clean[g]);
    missing[g].ball.seen = false;
    const TeamRun a = run_team(clean), b = run_team(glitch), c = run_team(missing);
    EXPECT_EQ(b.counters.outliers_ball, a.counters.outliers_ball + 1);
    EXPECT_EQ(b.counters.jumps_ball, a.counters.jumps_ball);
    for (std::size_t n = 0; n < clean.size(); ++n) {
      // Bit for bit what the team decides when the ball is simply not seen in that frame.
      const auto d = first_difference(c.traces[n], b.traces[n]);
      ASSERT_FALSE(d) << "frame " << n << ": robot " << d->robot_id << " " << d->what;
      ASSERT_EQ(b.balls[n].position_m, c.balls[n].position_m) << n;
      ASSERT_EQ(b.balls[n].velocity_mps, c.balls[n].velocity_mps) << n;
      // And against the clean frames: the same roles and every node's status; the filtered
      // ball within a millimetre (the glitch frame is predicted instead of measured).
      ASSERT_TRUE(same_roles_and_nodes(a.traces[n], b.traces[n])) << "frame " << n;
      ASSERT_LT(distance(a.balls[n].position_m, b.balls[n].position_m), 0.001) << n;
    }
  }
}

TEST(OutlierRejection, WithoutTheGateTheGlitchReachesTheBall) {
  // The counter-test: the same glitch, gate wide open, moves the filtered ball by centimetres.
  WorldModelSettings open;
  open.ball_gate_chi2 = 1e12;
  WorldModel gated({}, TeamColor::Yellow, false), ungated({}, TeamColor::Yellow, false, open);
  for (int n = 0; n < 40; ++n) {
    const Frame f = n == 30 ? ball_frame(n, {0.4, 0.1}) : ball_frame(n, {0.1, 0.1});
    gated.update(f, command(Foul::GameOn));
    ungated.update(f, command(Foul::GameOn));
    if (n == 30) {
      EXPECT_EQ(gated.state().ball.position_m, (Vec2{0.1, 0.1}));
      EXPECT_GT(ungated.state().ball.position_m.x, 0.2);
    }
  }
  EXPECT_EQ(gated.counters().outliers_ball, 1);
  EXPECT_EQ(ungated.counters().outliers_ball, 0);
}

TEST(OutlierRejection, AOneFrameRobotJumpChangesNoDecision) {
  const std::vector<Frame> clean = play(240, 5);
  const int g = 171;
  std::vector<Frame> jump = clean, missing = clean;
  ASSERT_TRUE(clean[g].blue[1].seen);
  Vec2& p = jump[g].blue[1].pose.position_m;
  p.y += p.y > 0 ? -0.30 : 0.30;
  missing[g].blue[1].seen = false;
  const TeamRun b = run_team(jump), c = run_team(missing);
  EXPECT_GE(b.counters.outliers_robots, c.counters.outliers_robots + 1);
  for (std::size_t n = 0; n < clean.size(); ++n) {
    const auto d = first_difference(c.traces[n], b.traces[n]);
    ASSERT_FALSE(d) << "frame " << n << ": robot " << d->robot_id << " " << d->what;
  }
}

TEST(OutlierRejection, ATeleportedBallIsTakenWithinConfirmFrames) {
  for (const int confirm : {1, 2, 3, 5}) {
    SCOPED_TRACE("confirm_frames " + std::to_string(confirm));
    WorldModelSettings s;
    s.confirm_frames = confirm;
    WorldModel w({}, TeamColor::Yellow, false, s);
    const Vec2 a{-0.2, 0.1}, b{0.3, -0.2};
    for (int n = 0; n < 40; ++n) w.update(ball_frame(n, a), command(Foul::GameOn));
    for (int k = 0; k < confirm; ++k) {
      w.update(ball_frame(40 + k, b), command(Foul::GameOn));
      const BallState& ball = w.state().ball;
      if (k + 1 < confirm) {
        EXPECT_EQ(ball.position_m, a) << k;  // not yet: it may be a glitch
        EXPECT_EQ(ball.frames_unseen, k + 1);
      } else {
        EXPECT_LT(distance(ball.position_m, b), 1e-9) << k;
        EXPECT_EQ(ball.frames_unseen, 0);
      }
    }
    EXPECT_EQ(w.counters().outliers_ball, confirm - 1);
    EXPECT_EQ(w.counters().jumps_ball, 1);
  }
}

TEST(OutlierRejection, WhilePlayIsStoppedEveryDetectionIsTakenAtOnce) {
  WorldModel w({}, TeamColor::Yellow, false);
  const Vec2 a{-0.2, 0.1}, b{0.3, -0.2};
  for (int n = 0; n < 40; ++n) w.update(ball_frame(n, a), command(Foul::Stop));
  w.update(ball_frame(40, b), command(Foul::Stop));  // the referee placed the ball
  EXPECT_EQ(w.state().ball.position_m, b);
  // A new referee command restarts the filters: the first frame of the free ball is taken as is.
  WorldModel v({}, TeamColor::Yellow, false);
  for (int n = 0; n < 40; ++n) v.update(ball_frame(n, a), command(Foul::GameOn));
  v.update(ball_frame(40, b), command(Foul::FreeBall));
  EXPECT_EQ(v.state().ball.position_m, b);
  EXPECT_EQ(v.state().ball.velocity_mps, Vec2{});
}

TEST(OutlierRejection, ATeleportedRobotIsTakenWithinConfirmFrames) {
  WorldModel w({}, TeamColor::Blue, false);
  for (int n = 0; n < 40; ++n) {
    Frame f = frame_at(n);
    f.blue = {test::seen_robot(2, {-0.3, 0.2}, 0.5)};
    w.update(f, command(Foul::GameOn));
  }
  for (int n = 40; n < 42; ++n) {
    Frame f = frame_at(n);
    f.blue = {test::seen_robot(2, {0.4, -0.1}, -2.0)};
    w.update(f, command(Foul::GameOn));
  }
  const RobotState& r = w.state().allies[0];
  EXPECT_LT(distance(r.pose.position_m, {0.4, -0.1}), 1e-9);
  EXPECT_NEAR(r.pose.heading_rad, -2.0, 1e-9);
  EXPECT_EQ(w.counters().outliers_robots, 1);
  EXPECT_EQ(w.counters().jumps_robots, 1);
}

TEST(OutlierRejection, AKickedBallIsFollowedOneFrameLate) {
  // Position-only vision: at rest, then rolling at 1.5 m/s. The first frame after the kick is
  // outside the gate (it could be a glitch); the second confirms it.
  WorldModel w({}, TeamColor::Yellow, false);
  const Vec2 rest{0.0, 0.0}, v{1.5, 0.0};
  for (int n = 0; n < 30; ++n) w.update(ball_frame(n, rest), command(Foul::GameOn));
  for (int k = 1; k <= 6; ++k) {
    w.update(ball_frame(29 + k, rest + v * (k * test::kFramePeriodS)), command(Foul::GameOn));
    if (k == 1) {
      EXPECT_EQ(w.state().ball.position_m, rest);
    } else {
      EXPECT_LT(distance(w.state().ball.position_m, v * (k * test::kFramePeriodS)), 0.002) << k;
    }
  }
  EXPECT_NEAR(w.state().ball.velocity_mps.x, 1.5, 0.1);
  EXPECT_EQ(w.counters().jumps_ball, 1);
}

TEST(OutlierRejection, ARobotFarOutsideTheFieldIsDroppedAndTheRestOfTheFrameUsed) {
  WorldModel w({}, TeamColor::Yellow, false), twin({}, TeamColor::Yellow, false);
  for (int n = 0; n < 20; ++n) {
    Frame f = ball_frame(n, {0.01 * n, 0.0});
    f.yellow = {test::seen_robot(0, {-0.5, 0.01 * n}, 0.0), test::seen_robot(1, {0.2, 0.2}, 1.0)};
    f.blue = {test::seen_robot(0, {0.5, -0.1}, 2.0)};
    Frame g = f;
    if (n == 12) {
      f.yellow[1].pose.position_m = {3.0, 0.0};  // far outside the field: dropped
      g.yellow[1].seen = false;                  // the twin: not seen at all
    }
    w.update(f, command(Foul::GameOn));
    twin.update(g, command(Foul::GameOn));
    const WorldState &a = w.state(), &b = twin.state();
    ASSERT_EQ(a.ball.position_m, b.ball.position_m) << n;
    ASSERT_EQ(a.ball.velocity_mps, b.ball.velocity_mps) << n;
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_EQ(a.allies[i].pose, b.allies[i].pose) << n;
      ASSERT_EQ(a.allies[i].velocity_mps, b.allies[i].velocity_mps) << n;
      ASSERT_TRUE(a.allies[i].present);
    }
    ASSERT_EQ(a.opponents[0].pose, b.opponents[0].pose) << n;
  }
  EXPECT_EQ(w.counters().rejected_robots, 1);
  // The others kept being updated in that frame: robot 0 of yellow moved on.
  EXPECT_NEAR(w.state().allies[0].pose.position_m.y, 0.19, 0.005);
}

TEST(OutlierRejection, AFrameWithoutTheBallStillPlays) {
  const std::vector<Frame> frames = play(200, 11);
  std::vector<Frame> partial = frames;
  for (int n = 100; n < 104; ++n) partial[n].ball.seen = false;  // occluded for four frames
  const TeamRun r = run_team(partial);
  for (int n = 100; n < 104; ++n) {
    EXPECT_TRUE(r.balls[n].present) << n;
    EXPECT_EQ(r.balls[n].frames_unseen, n - 99);
    int ticked = 0;
    for (const RobotTrace& t : r.traces[n].robots) ticked += !t.nodes.empty();
    EXPECT_EQ(ticked, 3) << "frame " << n << ": every robot's tree ran";
  }
}

}  // namespace
}  // namespace vsss

// The univector baseline (sim/univector_team.h) with the default physics: it plays only on
// GAME_ON, gives its roles by the simple rules, and its attacker scores a still ball from
// wherever it starts.
#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <string>
#include <tuple>

#include "sim/match_runner.h"
#include "sim/physics_world.h"
#include "sim/univector_team.h"
#include "sim/vision_model.h"

namespace vsss::sim {
namespace {

RefereeCommand command(Foul foul, Half half = Half::First) {
  RefereeCommand c;
  c.foul = foul;
  c.half = half;
  return c;
}

// Yellow univector team attacking +x in the first half (TeamSides{}: yellow defends -x), blue
// robots parked along the bottom wall out of the way.
struct Scene {
  PhysicsWorld world{FieldGeometry{}, PhysicsSettings{}};
  UnivectorTeam team;
  VisionModel camera;
  std::int64_t frame = 0;

  explicit Scene(TeamSides sides = {}, VisionNoise noise = {})
      : team(TeamColor::Yellow, sides), camera(noise) {
    for (int id = 0; id < 3; ++id)
      world.place_robot(TeamColor::Blue, id, Pose{{-0.2 + 0.15 * id, -0.6}, 0.0});
  }
  void tick(const RefereeCommand& c) {
    const double t = static_cast<double>(frame) * world.settings().frame_dt_s;
    for (const auto& [id, w] : team.tick(camera.process(world.observe(frame, t)), c))
      world.set_command(TeamColor::Yellow, id, w);
    world.step();
    ++frame;
  }
};

bool moving(const WheelCommand& w) {
  return w.left_radps != 0.0 || w.right_radps != 0.0;
}

// The registry names it, the simulator plays it (vsss simulate --yellow univector).
TEST(UnivectorTeam, IsASimulatedKind) {
  const auto kind = TeamKind::parse("univector");
  ASSERT_TRUE(kind.has_value());
  EXPECT_EQ(kind->id(), TeamKind::Id::Univector);
  EXPECT_NE(TeamKind::names().find("univector"), std::string::npos);
  SteadyClock clock;
  const auto team = make_team_controller(*kind, TeamColor::Blue, TeamSides{}, nullptr, 1, clock);
  EXPECT_EQ(team->kind(), *kind);
  EXPECT_EQ(team->last_trace(), nullptr);
}

// Rules: every robot stops unless the referee says GAME_ON (a set piece is placed by the
// referee, STOP and HALT stop everything).
TEST(UnivectorTeam, MovesOnlyOnGameOn) {
  Scene s;
  s.world.place_ball({0.2, 0.1});
  const Frame f = s.world.observe(0, 0.0);
  for (const Foul foul : {Foul::Halt, Foul::Stop, Foul::Kickoff, Foul::FreeBall, Foul::PenaltyKick,
                          Foul::GoalKick, Foul::FreeKick}) {
    const auto out = s.team.tick(f, command(foul));
    ASSERT_EQ(out.size(), 3u);
    for (const auto& [id, w] : out) EXPECT_FALSE(moving(w)) << to_string(foul) << " robot " << id;
  }
  int moving_robots = 0;
  for (const auto& [id, w] : s.team.tick(f, command(Foul::GameOn))) moving_robots += moving(w);
  EXPECT_GE(moving_robots, 2);  // at least the attacker and the defender go somewhere
  // And back to STOP: everything stops at once.
  for (const auto& [id, w] : s.team.tick(f, command(Foul::Stop))) EXPECT_FALSE(moving(w)) << id;
}

// The robot nearest its goal keeps, the nearest the ball of the others attacks; after half time
// the team defends the other goal and the roles follow.
TEST(UnivectorTeam, NearestOwnGoalKeepsNearestBallAttacks) {
  for (const bool second_half : {false, true}) {
    Scene s(TeamSides{false, true});
    const double own = second_half ? 1.0 : -1.0;  // the side of the goal yellow defends
    s.world.place_robot(TeamColor::Yellow, 0, Pose{{own * 0.6, 0.1}, 0.0});   // by its goal
    s.world.place_robot(TeamColor::Yellow, 1, Pose{{own * -0.1, 0.3}, 0.0});  // at the ball
    s.world.place_robot(TeamColor::Yellow, 2, Pose{{own * 0.3, -0.2}, 0.0});
    s.world.place_ball({own * -0.2, 0.3});
    s.tick(command(Foul::GameOn, second_half ? Half::Second : Half::First));
    const auto& roles = s.team.roles();
    ASSERT_EQ(roles.size(), 3u) << second_half;
    EXPECT_EQ(roles.at(0), UnivectorRole::Goalkeeper) << second_half;
    EXPECT_EQ(roles.at(1), UnivectorRole::Attacker) << second_half;
    EXPECT_EQ(roles.at(2), UnivectorRole::Defender) << second_half;
  }
}

// The goalkeeper stays on its line within the goal mouth, following the ball's y.
TEST(UnivectorTeam, TheGoalkeeperFollowsTheBallOnItsLine) {
  Scene s;
  s.world.place_robot(TeamColor::Yellow, 0, Pose{{0.4, 0.3}, 0.0});
  s.world.place_robot(TeamColor::Yellow, 1, Pose{{0.0, -0.4}, 0.0});
  s.world.place_robot(TeamColor::Yellow, 2, Pose{{-0.71, 0.0}, std::numbers::pi / 2});
  s.world.place_ball({0.3, 0.5});  // still, high up the field: the keeper goes to the post
  for (int i = 0; i < 120; ++i) s.tick(command(Foul::GameOn));
  const Vec2 keeper = s.world.robot(TeamColor::Yellow, 2).pose.position_m;
  EXPECT_NEAR(keeper.x, -0.71, 0.02);  // 0.04 from the goal line
  EXPECT_GT(keeper.y, 0.10);
  EXPECT_LT(keeper.y, 0.20);  // not beyond the goal mouth
}

struct Start {
  const char* name;
  Pose attacker;
  Vec2 ball;
};

// Perfect vision, or the camera the matches are measured with (docs/baselines.md): noise, drops
// and 2 frames of latency.
enum class Camera { Perfect, Match };

class UnivectorAttacker : public ::testing::TestWithParam<std::tuple<Start, Camera>> {};

// From behind, beside or in front of the ball, facing any way, the ball in the open or at the
// wall: the attacker drives the still ball into the goal it attacks within 15 s (most take 2 to
// 4 s; a miss costs a second try), and never into its own.
TEST_P(UnivectorAttacker, DrivesTheStillBallIntoTheGoal) {
  const auto [start, camera] = GetParam();
  VisionNoise noise;
  if (camera == Camera::Match) {
    noise = VisionNoise::camera();
    noise.latency_frames = 2;
    noise.seed = 7;
  }
  Scene s(TeamSides{}, noise);
  s.world.place_robot(TeamColor::Yellow, 0, start.attacker);
  s.world.place_robot(TeamColor::Yellow, 1, Pose{{-0.65, -0.5}, 0.0});  // further from the ball
  s.world.place_robot(TeamColor::Yellow, 2, Pose{{-0.71, 0.0}, std::numbers::pi / 2});
  s.world.place_ball(start.ball);
  constexpr int kMaxFrames = 900;  // 15 s
  int frames = 0;
  while (frames < kMaxFrames && s.world.ball_in_goal() == 0) {
    s.tick(command(Foul::GameOn));
    // The robot nearest the ball attacks from the first frame the camera delivers.
    if (frames == noise.latency_frames) {
      ASSERT_EQ(s.team.roles().count(0), 1u) << start.name;
      EXPECT_EQ(s.team.roles().at(0), UnivectorRole::Attacker) << start.name;
    }
    ++frames;
  }
  EXPECT_EQ(s.world.ball_in_goal(), 1)
      << start.name << ": ball at " << s.world.ball().pose.position_m.x << ", "
      << s.world.ball().pose.position_m.y << " after " << frames << " frames";
}

INSTANTIATE_TEST_SUITE_P(
    Starts, UnivectorAttacker,
    ::testing::Combine(
        ::testing::Values(Start{"behind", {{-0.3, 0.0}, 0.0}, {0.1, 0.0}},
                          Start{"facing_away", {{-0.3, -0.1}, 3.1}, {0.1, 0.0}},
                          Start{"far_behind_across", {{-0.5, -0.4}, 1.0}, {0.0, 0.2}},
                          Start{"beside", {{0.25, 0.45}, -std::numbers::pi / 2}, {0.25, 0.1}},
                          Start{"in_front", {{0.55, 0.0}, 3.1}, {0.2, 0.0}},
                          Start{"in_front_off_line", {{0.6, -0.25}, 2.0}, {0.15, -0.1}},
                          Start{"ball_by_the_wall", {{-0.2, 0.3}, 0.0}, {0.2, 0.6}}),
        ::testing::Values(Camera::Perfect, Camera::Match)),
    [](const ::testing::TestParamInfo<std::tuple<Start, Camera>>& i) {
      return std::string(std::get<0>(i.param).name) +
             (std::get<1>(i.param) == Camera::Perfect ? "_perfect" : "_camera");
    });

// A whole match against each, as docs/baselines.md measures them (seed 1, camera noise, 2 frames
// of latency, physics jitter): the univector team beats both simple baselines by two goals or
// more (there: 3-1 and 31-0; seed 1 is its closest match against the chaser of seeds 1-20).
TEST(UnivectorTeam, BeatsTheChaserAndTheWall) {
  SteadyClock clock;
  for (const TeamKind::Id opponent : {TeamKind::Id::Chaser, TeamKind::Id::Wall}) {
    MatchSettings m;
    m.seed = 1;
    m.yellow = TeamKind::of(TeamKind::Id::Univector);
    m.blue = TeamKind::of(opponent);
    m.noise = VisionNoise::camera();
    m.noise.latency_frames = 2;
    m.physics_jitter = 1.0;
    const MatchSummary r = run_match(m, nullptr, clock);
    EXPECT_GE(r.score.yellow, r.score.blue + 2)
        << m.blue.name() << " " << r.score.yellow << "-" << r.score.blue;
  }
}

}  // namespace
}  // namespace vsss::sim

// Whole simulated matches: deterministic, the strategy plays, the baselines do what they say.
#include <gtest/gtest.h>

#include <map>

#include "sim/match_recording.h"
#include "sim/match_runner.h"
#include "sim/physics_jitter.h"
#include "sim/physics_profile.h"
#include "sim/physics_world.h"

namespace vsss::sim {
namespace {

std::shared_ptr<const TeamConfig> strategy() {
  static const auto config = std::make_shared<const TeamConfig>(load_team_config("config"));
  return config;
}

using Id = TeamKind::Id;

MatchSettings settings(Id yellow, Id blue, double duration_s, std::uint64_t seed = 3) {
  MatchSettings s;
  s.seed = seed;
  s.duration_s = duration_s;
  s.yellow = TeamKind::of(yellow);
  s.blue = TeamKind::of(blue);
  if (s.yellow.runs_strategy()) s.yellow_config = strategy();
  if (s.blue.runs_strategy()) s.blue_config = strategy();
  return s;
}

struct Counting final : MatchObserver {
  std::int64_t frames = 0, traces = 0, referee_changes = 0;
  std::vector<RefereeEvent> events;
  void on_frame(const Frame&) override { ++frames; }
  void on_trace(TeamColor, const TickTrace&) override { ++traces; }
  void on_referee(std::int64_t, const RefereeCommand&) override { ++referee_changes; }
  void on_event(const RefereeEvent& e) override { events.push_back(e); }
};

TEST(MatchRunner, SameSettingsGiveTheSameMatchBitForBit) {
  SteadyClock clock;
  const MatchSummary a = run_match(settings(Id::Strategy, Id::Chaser, 20.0), nullptr, clock);
  const MatchSummary b = run_match(settings(Id::Strategy, Id::Chaser, 20.0), nullptr, clock);
  EXPECT_EQ(a.final_state_hash, b.final_state_hash);
  EXPECT_EQ(a.frames, 1200);
  EXPECT_EQ(a.score.yellow, b.score.yellow);
  // The hash sees a change: the same match through a noisy camera ends elsewhere.
  MatchSettings noisy = settings(Id::Strategy, Id::Chaser, 20.0);
  noisy.noise.position_sigma_m = 0.002;
  const MatchSummary c = run_match(noisy, nullptr, clock);
  EXPECT_NE(a.final_state_hash, c.final_state_hash);
}

// The physics jitter is drawn from the match seed: the same jittered match twice is the same
// match, and another than without the jitter.
TEST(MatchRunner, AJitteredMatchIsTheSameMatchTwice) {
  SteadyClock clock;
  MatchSettings s = settings(Id::Strategy, Id::Chaser, 10.0);
  s.physics_jitter = 1.0;
  const MatchSummary a = run_match(s, nullptr, clock);
  const MatchSummary b = run_match(s, nullptr, clock);
  EXPECT_EQ(a.final_state_hash, b.final_state_hash);
  EXPECT_NE(a.final_state_hash,
            run_match(settings(Id::Strategy, Id::Chaser, 10.0), nullptr, clock).final_state_hash);
}

TEST(MatchRunner, ReportsEveryFrameTraceAndRefereeChange) {
  SteadyClock clock;
  Counting seen;
  const MatchSummary m = run_match(settings(Id::Strategy, Id::Strategy, 10.0), &seen, clock);
  EXPECT_EQ(seen.frames, m.frames);
  EXPECT_EQ(seen.traces, 2 * m.frames);  // both teams are the strategy
  EXPECT_GE(seen.referee_changes, 3);    // KICKOFF, STOP, GAME_ON
}

// With the physics the strategy is tuned to, the simulator's before its FIRASim calibration. With
// the calibrated physics it does not score yet (none in 600 s, seed 3): FIRASim's robots hold
// their ground, so the idle goalkeeper stops every penalty kick, and the strategy has not been
// retuned for that (docs/physics.md).
TEST(MatchRunner, TheStrategyScoresAgainstIdle) {
  SteadyClock clock;
  MatchSettings s = settings(Id::Strategy, Id::Idle, 120.0);
  s.physics = physics_profile("legacy");
  s.physics_profile = "legacy";
  const MatchSummary m = run_match(s, nullptr, clock);
  EXPECT_GE(m.score.yellow, 1) << "no goal in 120 s against robots that stand still";
  EXPECT_EQ(m.score.blue, 0);
}

TEST(MatchRunner, UnknownTeamKindIsAnError) {
  SteadyClock clock;
  MatchSettings s = settings(Id::Strategy, Id::Idle, 1.0);
  s.blue = TeamKind::from_record("nobody");
  EXPECT_THROW(run_match(s, nullptr, clock), std::invalid_argument);
  s.blue = TeamKind::of(Id::External);  // a live opponent: not something the simulator plays
  EXPECT_THROW(run_match(s, nullptr, clock), std::invalid_argument);
}

// Baselines: a chaser's robots close in on a still ball; the wall's stay at their goal.
TEST(Baselines, ChaserDrivesAtTheBallAndWallGuardsItsGoal) {
  SteadyClock clock;
  for (const Id kind : {Id::Chaser, Id::Wall, Id::Idle}) {
    auto team =
        make_team_controller(TeamKind::of(kind), TeamColor::Blue, TeamSides{}, nullptr, 1, clock);
    PhysicsWorld world(FieldGeometry{}, PhysicsSettings{});
    world.set_kickoff_positions(true);
    world.place_ball({0.3, 0.3});
    RefereeCommand game_on;
    game_on.foul = Foul::GameOn;
    const double before = distance(world.robot(TeamColor::Blue, 1).pose.position_m, {0.3, 0.3});
    for (int i = 0; i < 90; ++i) {
      for (const auto& [id, w] : team->tick(world.observe(i, i / 60.0), game_on))
        world.set_command(TeamColor::Blue, id, w);
      world.step();
    }
    const Vec2 p = world.robot(TeamColor::Blue, 1).pose.position_m;
    if (kind == Id::Chaser) {
      EXPECT_LT(distance(p, {0.3, 0.3}), before - 0.2) << TeamKind::of(kind).name();
    } else if (kind == Id::Wall) {
      EXPECT_LT(p.x, -0.4) << TeamKind::of(kind).name();
    } else {
      EXPECT_NEAR(distance(p, {0.3, 0.3}), before, 1e-9) << TeamKind::of(kind).name();
    }
  }
}

// The wall baseline takes its side from each tick's half: in the second half of a match that
// changes ends, blue (on the left in the first) guards the goal at +x.
TEST(Baselines, TheWallGuardsTheGoalOfTheHalf) {
  SteadyClock clock;
  for (const bool swap : {true, false}) {
    auto team = make_team_controller(TeamKind::of(Id::Wall), TeamColor::Blue,
                                     TeamSides{false, swap}, nullptr, 1, clock);
    PhysicsWorld world(FieldGeometry{}, PhysicsSettings{});
    world.set_kickoff_positions(true);
    world.place_robot(TeamColor::Blue, 1, Pose{{0.0, 0.0}, 0.0});
    world.place_ball({0.0, 0.3});
    RefereeCommand game_on;
    game_on.foul = Foul::GameOn;
    game_on.half = Half::Second;
    for (int i = 0; i < 90; ++i) {
      for (const auto& [id, w] : team->tick(world.observe(i, i / 60.0), game_on))
        world.set_command(TeamColor::Blue, id, w);
      world.step();
    }
    const Vec2 p = world.robot(TeamColor::Blue, 1).pose.position_m;
    if (swap)
      EXPECT_GT(p.x, 0.3);
    else
      EXPECT_LT(p.x, -0.3);
  }
}

// Where each team stands on the first frame of each half, the kick-off placed: yellow (on +x in
// the first half) in the -x half after half time, blue in the +x half; the strategy places
// itself (Team::placement), the chaser takes the referee's default placement.
struct HalfStarts final : MatchObserver {
  Half half = Half::None;
  std::map<Half, Frame> first_frame;
  Frame last;
  void on_frame(const Frame& f) override { last = f; }
  void on_referee(std::int64_t, const RefereeCommand& c) override {
    if (c.half != half) first_frame[c.half] = last;
    half = c.half;
  }
};

TEST(MatchRunner, TheHalfTimeKickoffPutsEachTeamInItsNewHalf) {
  SteadyClock clock;
  for (const bool swap : {true, false}) {
    MatchSettings s = settings(Id::Strategy, Id::Chaser, 6.0);
    s.referee.swap_sides_at_half = swap;
    HalfStarts seen;
    run_match(s, &seen, clock);
    ASSERT_EQ(seen.first_frame.count(Half::Second), 1u);
    const Frame& second = seen.first_frame.at(Half::Second);
    EXPECT_EQ(second.number, 180);
    const double yellow = swap ? -1.0 : 1.0;  // the sign of yellow's half after half time
    ASSERT_EQ(second.team(TeamColor::Yellow).size(), 3u);
    for (const RobotObservation& r : second.team(TeamColor::Yellow))
      EXPECT_GT(r.pose.position_m.x * yellow, 0.0) << swap << " yellow " << r.id;
    for (const RobotObservation& r : second.team(TeamColor::Blue))
      EXPECT_LT(r.pose.position_m.x * yellow, 0.0) << swap << " blue " << r.id;
  }
  const replay::MatchMetadata meta = match_metadata(settings(Id::Strategy, Id::Chaser, 6.0));
  ASSERT_EQ(meta.teams.size(), 2u);
  for (const replay::TeamInfo& t : meta.teams) EXPECT_TRUE(t.swaps_sides_at_half);
}

// The match log records the physics: the profile, the jitter scale and what it drew.
TEST(PhysicsJitter, TheMatchLogRecordsProfileScaleAndDraw) {
  MatchSettings s;
  s.seed = 11;
  s.physics = physics_profile("legacy");
  s.physics_profile = "legacy";
  s.physics_jitter = 1.0;
  const replay::MatchMetadata meta = match_metadata(s);
  EXPECT_EQ(meta.extra.at("physics_profile"), "legacy");
  EXPECT_EQ(meta.extra.at("physics_jitter"), "1");
  EXPECT_EQ(meta.extra.at("physics_jitter_draw"), PhysicsJitter::draw(1.0, 11).to_string());
}

}  // namespace
}  // namespace vsss::sim

// The required scenarios for a team of either colour that defends either goal: the same
// situation in the team's frame gives the same decisions, and targets and paths that are the
// mirror image (a half turn) in field coordinates.
#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "tests/core/team/scenario.h"

namespace vsss::testing {
namespace {

using bt::Status;

using Script = std::function<void(Scenario&)>;  // sets up, then ticks

struct Outcome {
  std::vector<RobotTrace> robots;    // the last tick, field coordinates
  std::vector<std::string> running;  // per robot
  std::vector<std::vector<bt::Status>> statuses;
};

Outcome play(const Side& side, const Script& script) {
  ScenarioOptions o;
  o.color = side.color;
  o.defends_positive_x = side.defends_positive_x;
  Scenario s(o);
  s.ally(0, {-0.70, 0.0}, std::numbers::pi / 2)
      .ally(1, {-0.20, 0.25}, 0.0)
      .ally(2, {0.20, -0.30}, 0.0);
  s.opponent(0, {0.70, 0.0}, std::numbers::pi)
      .opponent(1, {0.45, 0.45}, std::numbers::pi)
      .opponent(2, {0.45, -0.45}, std::numbers::pi);
  script(s);
  Outcome out;
  out.robots = s.last().robots;
  for (const RobotTrace& r : out.robots) {
    out.running.push_back(running_action(s.team(), r));
    std::vector<bt::Status> st;
    for (const NodeTick& t : r.nodes) st.push_back(t.status);
    out.statuses.push_back(st);
  }
  return out;
}

void expect_mirrored(const Script& script, const std::string& robot1_action) {
  const Outcome ref = play(kSides[0], script);
  ASSERT_EQ(ref.robots.size(), 3u);
  for (const Side& side : kSides) {
    const Outcome o = play(side, script);
    const double k = side.defends_positive_x ? -1.0 : 1.0;
    ASSERT_EQ(o.robots.size(), ref.robots.size()) << name(side);
    EXPECT_EQ(o.running[1], robot1_action) << name(side);
    for (std::size_t i = 0; i < o.robots.size(); ++i) {
      const RobotTrace &a = ref.robots[i], &b = o.robots[i];
      EXPECT_EQ(a.role, b.role) << name(side) << " robot " << i;
      EXPECT_EQ(ref.running[i], o.running[i]) << name(side) << " robot " << i;
      EXPECT_EQ(ref.statuses[i], o.statuses[i]) << name(side) << " robot " << i;
      EXPECT_NEAR(b.target_m.x, k * a.target_m.x, 1e-6) << name(side) << " robot " << i;
      EXPECT_NEAR(b.target_m.y, k * a.target_m.y, 1e-6) << name(side) << " robot " << i;
      // The same wheel speeds: a half turn keeps every turn's sense.
      EXPECT_NEAR(b.command.left_radps, a.command.left_radps, 1e-6) << name(side);
      EXPECT_NEAR(b.command.right_radps, a.command.right_radps, 1e-6) << name(side);
      ASSERT_EQ(a.rrt_calls.size(), b.rrt_calls.size()) << name(side);
      for (std::size_t c = 0; c < a.rrt_calls.size(); ++c) {
        const auto &pa = a.rrt_calls[c].path_m, &pb = b.rrt_calls[c].path_m;
        ASSERT_EQ(pa.size(), pb.size()) << name(side);
        for (std::size_t j = 0; j < pa.size(); ++j) {
          EXPECT_NEAR(pb[j].x, k * pa[j].x, 1e-6);
          EXPECT_NEAR(pb[j].y, k * pa[j].y, 1e-6);
        }
      }
    }
  }
}

TEST(Mirrored, GoalPredict) {
  const Outcome ref = play(kSides[0], [](Scenario& s) {
    s.ball({0.30, 0.25}, (Vec2{-0.75, -0.12} - Vec2{0.30, 0.25}).normalized() * 1.2);
    s.run(3);
  });
  EXPECT_EQ(ref.running[0], "GoalPredict");
  for (const Side& side : kSides) {
    // In field coordinates the crossing is at (+-0.75, -+0.12).
    const Outcome o = play(side, [](Scenario& s) {
      s.ball({0.30, 0.25}, (Vec2{-0.75, -0.12} - Vec2{0.30, 0.25}).normalized() * 1.2);
      s.run(3);
    });
    const double k = side.defends_positive_x ? -1.0 : 1.0;
    EXPECT_EQ(o.running[0], "GoalPredict") << name(side);
    EXPECT_NEAR(o.robots[0].target_m.y, k * -0.12, 0.01) << name(side);
    EXPECT_NEAR(o.robots[0].target_m.x, k * -0.70, 1e-9) << name(side);
  }
  expect_mirrored(
      [](Scenario& s) {
        s.ball({0.30, 0.25}, (Vec2{-0.75, -0.12} - Vec2{0.30, 0.25}).normalized() * 1.2);
        s.run(3);
      },
      "RRTToBallAimingEnemyGoal");
}

TEST(Mirrored, WaitForBallToLeaveAllyGoalieArea) {
  expect_mirrored(
      [](Scenario& s) {
        s.ball({-0.68, 0.10});
        s.run(3);
      },
      "WaitForBallToLeaveAllyGoalieArea");
}

TEST(Mirrored, FreeBallFoulFollowLine) {
  for (const Quadrant q : {Quadrant::Q1, Quadrant::Q4}) {
    expect_mirrored(
        [q](Scenario& s) {
          const Vec2 mark = s.field().free_ball_mark(q);
          s.ally(1, mark - Vec2{0.20, 0.0}, 0.0).ally(2, {-0.20, -mark.y}).ball(mark);
          s.referee(Foul::FreeBall, false, q).run(10);
          s.referee(Foul::Stop).run(10);
          s.referee(Foul::GameOn).run(2);
        },
        "FreeBallFoulFollowLine");
  }
}

TEST(Mirrored, AttackAndClearance) {
  expect_mirrored(
      [](Scenario& s) {
        s.ball({0.15, -0.05});
        s.run(3);
      },
      "RRTToBallAimingEnemyGoal");
  expect_mirrored(
      [](Scenario& s) {
        s.ball({-0.42, 0.12});
        s.run(3);
      },
      "RRTToBallAimingFarFromAllyGoal");
}

}  // namespace
}  // namespace vsss::testing

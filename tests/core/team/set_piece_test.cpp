// Set pieces (docs/vsss-rules.md): every robot stops and no tree runs outside GAME_ON; the
// placement a team asks of the referee respects the rules of each restart, for both colours and
// both sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/core/team/scenario.h"
#include "tests/support/observations.h"

namespace vsss::testing {
namespace {

constexpr double kRobotHalf = 0.0375;

Scenario playing_team(ScenarioOptions o = {}) {
  Scenario s(std::move(o));
  s.ally(0, {-0.70, 0.0}, std::numbers::pi / 2).ally(1, {-0.10, 0.20}).ally(2, {-0.40, -0.30});
  s.opponent(0, {0.70, 0.0}, std::numbers::pi)
      .opponent(1, {0.30, 0.20}, std::numbers::pi)
      .opponent(2, {0.20, -0.30}, std::numbers::pi);
  s.ball({0.10, 0.05}, {0.1, 0.0});
  return s;
}

TEST(SetPieces, StopAndHaltStopEveryRobotAndTickNoTree) {
  for (const Foul f : {Foul::Stop, Foul::Halt}) {
    Scenario s = playing_team();
    s.run(5);
    int moving = 0;
    for (const RobotTrace& r : s.last().robots) {
      ASSERT_FALSE(r.nodes.empty());
      if (!(r.command == WheelCommand{})) ++moving;
    }
    ASSERT_GE(moving, 2);  // they were playing
    s.referee(f).tick();
    for (const RobotTrace& r : s.last().robots) {
      EXPECT_TRUE(r.nodes.empty()) << to_string(f) << " robot " << r.robot_id;
      EXPECT_EQ(r.command, WheelCommand{}) << to_string(f) << " robot " << r.robot_id;
      EXPECT_TRUE(r.rrt_calls.empty());
      EXPECT_FALSE(r.halted.empty()) << "the running tree is halted";  // once, on the first tick
    }
    for (int i = 0; i < 30; ++i) {
      s.tick();
      for (const RobotTrace& r : s.last().robots) {
        EXPECT_TRUE(r.nodes.empty());
        EXPECT_EQ(r.command, WheelCommand{});
        EXPECT_TRUE(r.halted.empty());
      }
    }
    // Play resumes.
    s.referee(Foul::GameOn).tick();
    for (const RobotTrace& r : s.last().robots) EXPECT_FALSE(r.nodes.empty());
  }
}

TEST(SetPieces, NoTreeRunsWhileASetPieceIsBeingPlaced) {
  for (const Foul f : {Foul::Kickoff, Foul::FreeBall, Foul::PenaltyKick, Foul::GoalKick}) {
    Scenario s = playing_team();
    s.referee(f, true, Quadrant::Q1).run(3);
    for (const RobotTrace& r : s.last().robots) {
      EXPECT_TRUE(r.nodes.empty()) << to_string(f);
      EXPECT_EQ(r.command, WheelCommand{}) << to_string(f);
    }
  }
}

// --- placement ------------------------------------------------------------------------------

RobotObservation robot(int id, Vec2 p, double heading) {
  return test::seen_robot(id, p, heading);
}

// A team of three spread over its half, and three opponents, in field coordinates.
Frame spread_frame(const Side& side) {
  const double own = side.defends_positive_x ? 1.0 : -1.0;  // the sign of the own half's x
  Frame f;
  f.ball = {true, {0.0, 0.0}, false, {}};
  auto& us = f.team(side.color);
  us = {robot(0, {own * 0.20, 0.30}, 0.0), robot(1, {own * 0.65, -0.05}, 1.0),
        robot(2, {own * 0.35, -0.40}, 2.0)};
  auto& them = f.team(opponent_of(side.color));
  them = {robot(0, {-own * 0.60, 0.0}, 0.0), robot(1, {-own * 0.20, 0.2}, 0.0),
          robot(2, {-own * 0.20, -0.2}, 0.0)};
  return f;
}

struct Placed {
  std::vector<PlacedRobot> robots;
  double own;  // sign of the own half's x in field coordinates
};

Placed place(const Side& side, Foul foul, bool ours, Quadrant q = Quadrant::None) {
  ScenarioOptions o;
  o.color = side.color;
  o.defends_positive_x = side.defends_positive_x;
  Scenario s(o);
  RefereeCommand c;
  c.foul = foul;
  c.team = ours ? side.color : opponent_of(side.color);
  c.quadrant = q;
  Placed p;
  p.robots = s.team().placement(c, spread_frame(side));
  p.own = side.defends_positive_x ? 1.0 : -1.0;
  return p;
}

const FieldGeometry kField;

void expect_valid_poses(const Placed& p, const std::string& what) {
  ASSERT_EQ(p.robots.size(), 3u) << what;
  std::vector<int> ids;
  for (const PlacedRobot& r : p.robots) {
    ids.push_back(r.id);
    EXPECT_TRUE(kField.contains(r.pose.position_m, kRobotHalf)) << what << " robot " << r.id;
    EXPECT_TRUE(std::isfinite(r.pose.heading_rad));
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2})) << what;
  for (std::size_t i = 0; i < p.robots.size(); ++i)
    for (std::size_t j = i + 1; j < p.robots.size(); ++j)
      EXPECT_GT(distance(p.robots[i].pose.position_m, p.robots[j].pose.position_m), 2 * kRobotHalf)
          << what << ": robots " << p.robots[i].id << " and " << p.robots[j].id << " overlap";
}

// The robot placed nearest its own goal: the goalkeeper (robot 1 in spread_frame).
const PlacedRobot& keeper(const Placed& p) {
  return *std::min_element(p.robots.begin(), p.robots.end(), [&](const auto& a, const auto& b) {
    return distance(a.pose.position_m, {p.own * 0.75, 0}) <
           distance(b.pose.position_m, {p.own * 0.75, 0});
  });
}

TEST(Placement, KickoffEveryoneInTheOwnHalf) {
  for (const Side& side : kSides) {
    for (const bool ours : {true, false}) {
      const Placed p = place(side, Foul::Kickoff, ours);
      const std::string what = name(side) + (ours ? ", our kickoff" : ", their kickoff");
      expect_valid_poses(p, what);
      for (const PlacedRobot& r : p.robots) {
        // The whole robot in the own half.
        EXPECT_GE(r.pose.position_m.x * p.own, kRobotHalf) << what << " robot " << r.id;
        // The team without the kick stays out of the centre circle.
        if (!ours) {
          EXPECT_GE(r.pose.position_m.norm(), kField.centre_radius_m + kRobotHalf) << what;
        }
      }
      EXPECT_EQ(keeper(p).id, 1) << what;  // the robot nearest the own goal keeps it
      EXPECT_TRUE(kField.in_own_goal_area(p.own > 0 ? -keeper(p).pose.position_m
                                                    : keeper(p).pose.position_m))
          << what;
      if (ours) {
        // Someone takes the kick: in the circle, facing the enemy goal.
        const auto kicker =
            std::min_element(p.robots.begin(), p.robots.end(), [](const auto& a, const auto& b) {
              return a.pose.position_m.norm() < b.pose.position_m.norm();
            });
        EXPECT_LT(kicker->pose.position_m.norm(), kField.centre_radius_m) << what;
        EXPECT_GT(std::cos(kicker->pose.heading_rad) * -p.own, 0.99) << what;
      }
    }
  }
}

TEST(Placement, FreeBallOneRobotTwentyCentimetresFromTheMarkOthersOutOfTheQuadrant) {
  for (const Side& side : kSides) {
    for (const Quadrant q : {Quadrant::Q1, Quadrant::Q2, Quadrant::Q3, Quadrant::Q4}) {
      for (const bool ours : {true, false}) {
        const Placed p = place(side, Foul::FreeBall, ours, q);
        const std::string what = name(side) + ", free ball in Q" +
                                 std::to_string(static_cast<int>(q)) +
                                 (ours ? " (ours)" : " (theirs)");
        expect_valid_poses(p, what);
        const Vec2 mark = kField.free_ball_mark(q);  // the quadrant is in field coordinates
        int at_mark = 0;
        for (const PlacedRobot& r : p.robots) {
          const Vec2 pos = r.pose.position_m;
          if (std::abs(distance(pos, mark) - kField.free_ball_robot_distance_m) < 1e-6) {
            ++at_mark;
            // On the mark's line along x, on the own goal's side of the ball, facing it.
            EXPECT_NEAR(pos.y, mark.y, 1e-9) << what;
            EXPECT_GT((pos.x - mark.x) * p.own, 0.0) << what;
            EXPECT_GT(std::abs(std::cos(r.pose.heading_rad)), 0.99) << what;
            continue;
          }
          // Everyone else out of the quadrant, the whole robot; the goalkeeper may stay in its
          // goal area.
          const bool in_own_area = kField.in_own_goal_area(p.own > 0 ? -pos : pos);
          if (&r == &keeper(p) && in_own_area) continue;
          for (const Vec2 corner : {Vec2{1, 1}, Vec2{1, -1}, Vec2{-1, 1}, Vec2{-1, -1}})
            EXPECT_NE(FieldGeometry::quadrant_of(pos + corner * kRobotHalf), q)
                << what << " robot " << r.id << " at " << pos.x << ", " << pos.y;
        }
        EXPECT_EQ(at_mark, 1) << what;
      }
    }
  }
}

TEST(Placement, FreeBallKeeperStaysInItsGoalArea) {
  for (const Side& side : kSides) {
    for (const Quadrant q : {Quadrant::Q1, Quadrant::Q2, Quadrant::Q3, Quadrant::Q4}) {
      const Placed p = place(side, Foul::FreeBall, false, q);
      const Vec2 k = keeper(p).pose.position_m;
      EXPECT_TRUE(kField.in_own_goal_area(p.own > 0 ? -k : k)) << name(side);
      EXPECT_EQ(keeper(p).id, 1) << name(side);
    }
  }
}

TEST(Placement, PenaltyAgainstKeeperOnItsLineOthersInTheOtherHalf) {
  for (const Side& side : kSides) {
    const Placed p = place(side, Foul::PenaltyKick, false);
    const std::string what = name(side) + ", penalty against";
    expect_valid_poses(p, what);
    const PlacedRobot& k = keeper(p);
    EXPECT_EQ(k.id, 1) << what;
    // Touching its goal line (x = own * 0.75), between the posts.
    EXPECT_LE(0.75 - std::abs(k.pose.position_m.x), kRobotHalf + 0.005) << what;
    EXPECT_GT(k.pose.position_m.x * p.own, 0.0) << what;
    EXPECT_LT(std::abs(k.pose.position_m.y), kField.goal_width_m / 2) << what;
    for (const PlacedRobot& r : p.robots) {
      if (r.id == k.id) continue;
      // The other half: the whole robot beyond the centre line.
      EXPECT_GE(-r.pose.position_m.x * p.own, kRobotHalf) << what << " robot " << r.id;
    }
  }
}

TEST(Placement, PenaltyForKickerBehindTheMarkOthersInTheOwnHalf) {
  for (const Side& side : kSides) {
    const Placed p = place(side, Foul::PenaltyKick, true);
    const std::string what = name(side) + ", penalty for";
    expect_valid_poses(p, what);
    const Vec2 mark{-p.own * kField.penalty_mark_x_m, 0.0};  // the enemy's penalty mark
    const auto kicker =
        std::min_element(p.robots.begin(), p.robots.end(), [&](const auto& a, const auto& b) {
          return distance(a.pose.position_m, mark) < distance(b.pose.position_m, mark);
        });
    // Behind the ball, a run-up away (PenaltyShot), on a line through the mark into the goal
    // mouth, facing along it (either end: the robot is symmetric); in the enemy half.
    const Vec2 from_mark = kicker->pose.position_m - mark;
    EXPECT_GT(from_mark.x * p.own, 0.0) << what;
    EXPECT_LT(from_mark.norm(), 0.4) << what;
    EXPECT_GE(-kicker->pose.position_m.x * p.own, kRobotHalf) << what << ": not in the enemy half";
    const Vec2 line = (mark - kicker->pose.position_m).normalized();
    const double goal_x = -p.own * kField.half_length_m();
    const double crossing_y = mark.y + line.y * (goal_x - mark.x) / line.x;
    EXPECT_LT(std::abs(crossing_y), kField.goal_width_m / 2 - 0.02) << what << ": misses the goal";
    EXPECT_GT(std::abs(crossing_y), 0.05) << what << ": at the keeper";
    EXPECT_GT(std::abs(Vec2::from_polar(1.0, kicker->pose.heading_rad).dot(line)), 0.99) << what;
    for (const PlacedRobot& r : p.robots) {
      if (&r == &*kicker) continue;
      EXPECT_GE(r.pose.position_m.x * p.own, kRobotHalf) << what << " robot " << r.id;
    }
  }
}

TEST(Placement, GoalKickKeeperInItsAreaNobodyInTheOtherArea) {
  for (const Side& side : kSides) {
    for (const bool ours : {true, false}) {
      const Placed p = place(side, Foul::GoalKick, ours);
      const std::string what = name(side) + (ours ? ", our goal kick" : ", their goal kick");
      expect_valid_poses(p, what);
      const PlacedRobot& k = keeper(p);
      const auto team = [&](Vec2 v) { return p.own > 0 ? -v : v; };
      EXPECT_TRUE(kField.in_own_goal_area(team(k.pose.position_m))) << what;
      for (const PlacedRobot& r : p.robots) {
        EXPECT_FALSE(kField.in_enemy_goal_area(team(r.pose.position_m), kRobotHalf)) << what;
        if (r.id != k.id) {
          EXPECT_FALSE(kField.in_own_goal_area(team(r.pose.position_m), kRobotHalf)) << what;
        }
      }
    }
  }
}

TEST(Placement, MirroredSidesGiveMirroredPoses) {
  for (const Foul f : {Foul::Kickoff, Foul::FreeBall, Foul::PenaltyKick, Foul::GoalKick}) {
    for (const bool ours : {true, false}) {
      const Placed a = place({TeamColor::Yellow, false}, f, ours, Quadrant::Q2);
      const Placed b = place({TeamColor::Yellow, true}, f, ours, Quadrant::Q4);  // Q2 mirrored
      ASSERT_EQ(a.robots.size(), b.robots.size());
      for (std::size_t i = 0; i < a.robots.size(); ++i) {
        EXPECT_EQ(a.robots[i].id, b.robots[i].id);
        EXPECT_NEAR(a.robots[i].pose.position_m.x, -b.robots[i].pose.position_m.x, 1e-12);
        EXPECT_NEAR(a.robots[i].pose.position_m.y, -b.robots[i].pose.position_m.y, 1e-12);
        EXPECT_NEAR(std::cos(a.robots[i].pose.heading_rad), -std::cos(b.robots[i].pose.heading_rad),
                    1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace vsss::testing

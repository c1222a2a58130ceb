// Behaviour-tree statistics on a staged log: the goalkeeper's tree (the shipped one, so node ids
// and names are real) ticked in a known way, and the leaf it executed over time.
#include <gtest/gtest.h>

#include "tests/analysis/staged_log.h"

namespace vsss::analysis::test {
namespace {

using bt::Status;

NodeTick tick_of(std::uint16_t id, Status s, std::uint32_t duration_us) {
  return NodeTick{id, s, duration_us * 1000u};
}

struct Ids {
  std::uint16_t root = 0;
  std::uint16_t a = node_of_type(Role::Goalkeeper, "RobotInGoal");
  std::uint16_t b = node_of_type(Role::Goalkeeper, "GetBackToGoal");
  std::uint16_t c = node_of_type(Role::Goalkeeper, "GoalCatch");
};

// Robot 2 (goalkeeper), six ticks; A, B, C are leaves of its tree.
//   0: root RUNNING 10 us, A SUCCESS 2, B RUNNING 5     -> executing B
//   1: root RUNNING 8, A SUCCESS 1, B RUNNING 4         -> B
//   2: root FAILURE 3, A FAILURE 3                      -> none
//   3: root RUNNING 6, A SUCCESS 1, C RUNNING 2; B halted -> C
//   4: root RUNNING 7, C RUNNING 3, A SUCCESS 1          -> C (RUNNING beats a later SUCCESS)
//   5: root SUCCESS 2, A SUCCESS 1                       -> A (SUCCESS)
void stage_keeper(replay::MatchLogWriter& w) {
  const Ids i;
  const std::vector<std::vector<NodeTick>> ticks = {
      {tick_of(i.root, Status::Running, 10), tick_of(i.a, Status::Success, 2),
       tick_of(i.b, Status::Running, 5)},
      {tick_of(i.root, Status::Running, 8), tick_of(i.a, Status::Success, 1),
       tick_of(i.b, Status::Running, 4)},
      {tick_of(i.root, Status::Failure, 3), tick_of(i.a, Status::Failure, 3)},
      {tick_of(i.root, Status::Running, 6), tick_of(i.a, Status::Success, 1),
       tick_of(i.c, Status::Running, 2)},
      {tick_of(i.root, Status::Running, 7), tick_of(i.c, Status::Running, 3),
       tick_of(i.a, Status::Success, 1)},
      {tick_of(i.root, Status::Success, 2), tick_of(i.a, Status::Success, 1)},
  };
  for (std::int64_t n = 0; n < 6; ++n) {
    w.add_frame(staged_frame(n));
    TickTrace t = staged_trace(n);
    t.robots[2].nodes = ticks[n];
    if (n == 3) t.robots[2].halted = {i.b};
    w.add_trace(TeamColor::Yellow, t);
  }
}

const NodeStats& node(const TreeAnalysis& t, Role role, std::uint16_t id) {
  for (const auto& n : t.nodes)
    if (n.team == TeamColor::Yellow && n.role == role && n.node_id == id) return n;
  throw std::out_of_range("no such node");
}

TEST(AnalysisTrees, CountsEveryNodesResultsAndTime) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_keeper);
  const Ids i;
  const NodeStats& root = node(a.trees, Role::Goalkeeper, i.root);
  EXPECT_EQ(root.ticks, 6);
  EXPECT_EQ(root.running, 4);
  EXPECT_EQ(root.failures, 1);
  EXPECT_EQ(root.successes, 1);
  EXPECT_DOUBLE_EQ(root.total_us, 36.0);
  EXPECT_DOUBLE_EQ(root.worst_us, 10.0);
  EXPECT_EQ(root.path, shipped_tree(Role::Goalkeeper).root().path);
  EXPECT_FALSE(root.leaf);

  const NodeStats& na = node(a.trees, Role::Goalkeeper, i.a);
  EXPECT_EQ(na.ticks, 6);
  EXPECT_EQ(na.successes, 5);
  EXPECT_EQ(na.failures, 1);
  EXPECT_DOUBLE_EQ(na.total_us, 9.0);
  EXPECT_DOUBLE_EQ(na.worst_us, 3.0);
  EXPECT_EQ(na.type, "RobotInGoal");
  EXPECT_TRUE(na.leaf);

  const NodeStats& nb = node(a.trees, Role::Goalkeeper, i.b);
  EXPECT_EQ(nb.ticks, 2);
  EXPECT_EQ(nb.running, 2);
  EXPECT_EQ(nb.halted, 1);
  EXPECT_DOUBLE_EQ(nb.total_us, 9.0);

  // A node never ticked is listed, at zero, so a figure can colour the whole tree.
  const NodeStats& centre =
      node(a.trees, Role::Goalkeeper, node_of_type(Role::Goalkeeper, "GoalCenter"));
  EXPECT_EQ(centre.ticks, 0);
  std::size_t keeper_nodes = 0;
  for (const auto& n : a.trees.nodes)
    if (n.role == Role::Goalkeeper) ++keeper_nodes;
  EXPECT_EQ(keeper_nodes, shipped_tree(Role::Goalkeeper).size());

  const Table t = table_named(tables(a.trees), "tree_nodes");
  const auto row = find_row(t, {{"role", "goalkeeper"}, {"type", "GetBackToGoal"}});
  ASSERT_TRUE(row);
  EXPECT_EQ(cell_text(t.at(*row, "mean_us")), "4.5");
}

TEST(AnalysisTrees, TheLeafEachRobotExecutedOverTime) {
  StagedMatch m;
  const MatchAnalysis a = m.analyse_with(stage_keeper);
  const Ids i;
  std::vector<LeafInterval> keeper;
  for (const auto& l : a.trees.leaves)
    if (l.robot_id == 2) keeper.push_back(l);
  ASSERT_EQ(keeper.size(), 4u);
  EXPECT_EQ(keeper[0].node_id, i.b);
  EXPECT_EQ(keeper[0].name, "GetBackToGoal");
  EXPECT_EQ(keeper[0].status, Status::Running);
  EXPECT_EQ(keeper[0].first_frame, 0);
  EXPECT_EQ(keeper[0].last_frame, 1);
  EXPECT_NEAR(keeper[0].end_s, 2.0 / 60.0, 1e-12);
  EXPECT_EQ(keeper[1].node_id, -1);
  EXPECT_EQ(keeper[1].first_frame, 2);
  EXPECT_EQ(keeper[2].node_id, i.c);
  EXPECT_EQ(keeper[2].first_frame, 3);
  EXPECT_EQ(keeper[2].last_frame, 4);
  EXPECT_EQ(keeper[3].node_id, i.a);
  EXPECT_EQ(keeper[3].status, Status::Success);
  EXPECT_NEAR(keeper[3].end_s, 6.0 / 60.0, 1e-12);
  // Robots 0 and 1 ticked nothing: no leaf the whole time, one interval each.
  EXPECT_EQ(a.trees.leaves.size(), 6u);
}

}  // namespace
}  // namespace vsss::analysis::test

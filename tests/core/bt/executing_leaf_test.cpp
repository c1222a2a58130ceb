// The executing leaf of a recorded tick: the last RUNNING leaf, else the last SUCCESS leaf.
#include <gtest/gtest.h>

#include "core/bt/executing_leaf.h"

namespace vsss::bt {
namespace {

// Selector(0) -> [Condition(1), Sequence(2) -> [Condition(3), Action(4)], Action(5)]
TreeDefinition tree() {
  TreeDefinition t;
  const NodeKind kinds[] = {NodeKind::Composite, NodeKind::Condition, NodeKind::Composite,
                            NodeKind::Condition, NodeKind::Action,    NodeKind::Action};
  for (std::uint16_t i = 0; i < 6; ++i) {
    NodeDefinition n;
    n.id = i;
    n.kind = kinds[i];
    t.nodes.push_back(n);
  }
  return t;
}

NodeTick tick(std::uint16_t id, Status s) {
  return {id, s, 0};
}

TEST(ExecutingLeaf, TheLastRunningLeafWins) {
  const auto t = tree();
  EXPECT_EQ(executing_leaf(
                t, {tick(0, Status::Running), tick(1, Status::Failure), tick(2, Status::Running),
                    tick(3, Status::Success), tick(4, Status::Running)}),
            4);
  // A composite that runs is not a leaf; a success after the running leaf does not count.
  EXPECT_EQ(executing_leaf(
                t, {tick(0, Status::Running), tick(4, Status::Running), tick(5, Status::Success)}),
            4);
}

TEST(ExecutingLeaf, WithoutARunningLeafTheLastSuccess) {
  const auto t = tree();
  EXPECT_EQ(executing_leaf(t, {tick(0, Status::Success), tick(1, Status::Success),
                               tick(3, Status::Success), tick(4, Status::Failure)}),
            3);
}

TEST(ExecutingLeaf, NoneWhenEveryLeafFailedOrNothingRan) {
  const auto t = tree();
  EXPECT_FALSE(executing_leaf(t, {tick(0, Status::Failure), tick(1, Status::Failure)}));
  EXPECT_FALSE(executing_leaf(t, {}));
  EXPECT_FALSE(executing_leaf(t, {tick(99, Status::Running)}));  // not a node of the tree
  EXPECT_FALSE(executing_leaf(t, {tick(2, Status::Running)}));   // a composite only
}

}  // namespace
}  // namespace vsss::bt

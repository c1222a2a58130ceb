// The tick observer records every ticked node in pre-order with status and clock durations, and
// halted nodes; printing as text and DOT.
#include <gtest/gtest.h>

#include "tests/core/bt/scripted_leaf.h"

namespace vsss::bt::testing {
namespace {

const char* kTree = R"(<Selector name="root">
  <Sequence name="attack"><Flag label="ball"/><Scripted label="Shoot" script="R"/></Sequence>
  <Scripted label="Wait" script="R"/>
</Selector>)";

TEST(TickRecorder, RecordsEveryTickedNodeInPreOrderWithDurations) {
  ScriptEnv env;
  const auto factory = make_script_factory();
  Tree tree = build_tree(factory, wrap(kTree), env);
  SteppingClock clock(10);  // each reading advances 10 ns
  TickRecorder rec(clock);
  std::vector<NodeTick> nodes;
  std::vector<std::uint16_t> halted;

  env.flags["ball"] = true;
  rec.begin(&nodes, &halted);
  EXPECT_EQ(tree.tick(&rec), Status::Running);
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(nodes[0].node_id, 0);
  EXPECT_EQ(nodes[1].node_id, 1);
  EXPECT_EQ(nodes[2].node_id, 2);
  EXPECT_EQ(nodes[3].node_id, 3);
  EXPECT_EQ(nodes[2].status, Status::Success);
  EXPECT_EQ(nodes[3].status, Status::Running);
  // Readings: root start, attack start, ball start+end, Shoot start+end, attack end, root end.
  EXPECT_EQ(nodes[2].duration_ns, 10u);
  EXPECT_EQ(nodes[1].duration_ns, 50u);
  EXPECT_EQ(nodes[0].duration_ns, 70u);
  EXPECT_TRUE(halted.empty());

  env.flags["ball"] = false;
  rec.begin(&nodes, &halted);
  EXPECT_EQ(tree.tick(&rec), Status::Running);
  ASSERT_EQ(nodes.size(), 4u);  // root, attack, ball, Wait
  EXPECT_EQ(nodes[3].node_id, 4);
  EXPECT_EQ(nodes[1].status, Status::Failure);
  EXPECT_EQ(halted, (std::vector<std::uint16_t>{3}));  // Shoot no longer ticked
}

TEST(TickRecorder, DurationsNeverChangeResults) {
  const auto factory = make_script_factory();
  std::vector<Status> with_trace, without;
  for (int pass = 0; pass < 2; ++pass) {
    ScriptEnv env;
    Tree tree = build_tree(factory, wrap(kTree), env);
    SteppingClock clock(pass == 0 ? 1 : 1000000);
    TickRecorder rec(clock);
    std::vector<NodeTick> nodes;
    std::vector<std::uint16_t> halted;
    for (int i = 0; i < 6; ++i) {
      env.flags["ball"] = i % 3 == 0;
      rec.begin(&nodes, &halted);
      (pass == 0 ? with_trace : without).push_back(tree.tick(pass == 0 ? &rec : nullptr));
    }
  }
  EXPECT_EQ(with_trace, without);
}

TEST(TreePrinter, TextShowsIdsAndStatusesAndDotIsColoured) {
  const auto factory = make_script_factory();
  const LoadResult r = factory.load_text(wrap(kTree), "t.xml");
  ASSERT_TRUE(r.ok());
  const std::string text = to_text(*r.tree);
  EXPECT_NE(text.find("[0] root (Selector)\n  [1] attack (Sequence)\n    [2] Flag label=ball"),
            std::string::npos)
      << text;
  const std::vector<NodeTick> tick = {{0, Status::Running, 5},
                                      {1, Status::Failure, 3},
                                      {2, Status::Failure, 1},
                                      {4, Status::Running, 1}};
  const std::string with_status = to_text(*r.tree, &tick);
  EXPECT_NE(with_status.find("[3] Scripted label=Shoot script=R  -> not ticked"), std::string::npos)
      << with_status;
  EXPECT_NE(with_status.find("[4] Scripted label=Wait script=R  -> RUNNING 1 ns"),
            std::string::npos);

  const std::string dot = to_dot(*r.tree, &tick);
  EXPECT_NE(dot.find("digraph \"T\""), std::string::npos);
  EXPECT_NE(dot.find("n0 -> n1;"), std::string::npos);
  EXPECT_NE(dot.find("n1 -> n3;"), std::string::npos);
  EXPECT_NE(
      dot.find(
          std::string(
              "n3 [label=\"[3] Scripted\", shape=box, style=\"filled,rounded\", fillcolor=\"") +
          kNotTickedFill),
      std::string::npos)
      << dot;
  EXPECT_NE(dot.find(status_fill_colour(Status::Failure)), std::string::npos);
  // A ticked node's status goes on a second line: DOT's own \n, one backslash.
  EXPECT_NE(dot.find("n4 [label=\"[4] Scripted\\nRUNNING\""), std::string::npos) << dot;
  EXPECT_EQ(dot.find("\\\\n"), std::string::npos) << dot;
}

}  // namespace
}  // namespace vsss::bt::testing

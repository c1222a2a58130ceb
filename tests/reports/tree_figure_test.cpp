// Tree figures: the stats DOT stripes each node by its shares, a node never ticked is grey, a
// frame's tree shows line breaks and not "\n", and Graphviz renders both to PNG, as often as asked
// in one process.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/bt/tree_printer.h"
#include "replay/reexecution.h"
#include "reports/frame_renderer.h"
#include "reports/graphviz_renderer.h"
#include "reports/tree_figure.h"
#include "simulated_log.h"

namespace vsss::reports {
namespace {

using testing::simulated_log;

bt::TreeDefinition two_node_tree() {
  bt::TreeDefinition t;
  t.main_tree = "MainTree";
  bt::NodeDefinition root;
  root.id = 0;
  root.kind = bt::NodeKind::Composite;
  root.type = root.name = "Selector";
  root.children = {1};
  bt::NodeDefinition leaf;
  leaf.id = 1;
  leaf.parent = 0;
  leaf.kind = bt::NodeKind::Action;
  leaf.type = leaf.name = "GoalCenter";
  t.nodes = {root, leaf};
  return t;
}

TEST(TreeFigure, StripesEachNodeByItsShareOfStatuses) {
  analysis::NodeStats s;
  s.node_id = 0;
  s.ticks = 10;
  s.successes = 6;
  s.failures = 3;
  s.running = 1;
  const std::string dot = tree_stats_dot(two_node_tree(), {s}, "title");
  EXPECT_NE(dot.find(fmt::format("fillcolor=\"{};0.600:{};0.300:{};0.100\"",
                                 bt::status_fill_colour(bt::Status::Success),
                                 bt::status_fill_colour(bt::Status::Failure),
                                 bt::status_fill_colour(bt::Status::Running))),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("ticked 10: S 60% F 30% R 10%"), std::string::npos) << dot;
  // Node 1 has no stats: never ticked.
  EXPECT_NE(dot.find(fmt::format("n1 [label=\"[1] GoalCenter\", style=filled, fillcolor=\"{}\"",
                                 bt::kNotTickedFill)),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("n0 -> n1;"), std::string::npos);
}

TEST(TreeFigure, FrameTreeHasLineBreaksNotBackslashes) {
  RobotTrace r;
  r.nodes = {{0, bt::Status::Running, 10}, {1, bt::Status::Running, 5}};
  const std::string dot = tree_at_frame_dot(two_node_tree(), r, "robot 1");
  EXPECT_EQ(dot.find("\\\\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("GoalCenter\\nRUNNING"), std::string::npos) << dot;
}

TEST(TreeFigure, GraphvizRendersARobotsTreeAtAFrame) {
  const auto& log = simulated_log();
  GraphvizRenderer graphviz;
  const std::string png = (testing::test_dir() / "tree.png").string();
  write_tree_at_frame(log, TeamColor::Yellow, 1, 200, graphviz, png);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_GT(img.cols, 100);
  EXPECT_GT(img.rows, 50);
  EXPECT_THROW(write_tree_at_frame(log, TeamColor::Yellow, 9, 200, graphviz, png),
               std::runtime_error);
  EXPECT_THROW(graphviz.render_png("digraph {", png), std::runtime_error);
}

// Renderers made one after another in one process, as by two reports: each used to hold a
// Graphviz context of its own, and the second read memory the first had freed inside Graphviz's
// pango plugin (a heap-use-after-free the sanitizer build reports).
TEST(TreeFigure, RenderersOneAfterAnotherInOneProcessBothDraw) {
  const std::string dot = tree_stats_dot(two_node_tree(), {}, "title");
  for (int i = 0; i < 3; ++i) {
    const std::string png = (testing::test_dir() / fmt::format("again{}.png", i)).string();
    {
      GraphvizRenderer graphviz;
      graphviz.render_png(dot, png);
    }
    const cv::Mat img = cv::imread(png);
    ASSERT_FALSE(img.empty()) << png;
    EXPECT_GT(img.cols, 50);
  }
}

}  // namespace
}  // namespace vsss::reports

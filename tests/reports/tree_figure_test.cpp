// Tree figures: the match's tree stripes each node by its shares, a node never ticked is dashed,
// a frame's tree renders to PNG, and Graphviz lays trees out as often as asked in one process.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <pugixml.hpp>
#include <sstream>

#include "replay/reexecution.h"
#include "reports/frame_renderer.h"
#include "reports/graphviz_renderer.h"
#include "reports/palette.h"
#include "reports/svg_writer.h"
#include "reports/tree_stats_figure.h"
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

// The SVG of a figure, parsed.
pugi::xml_document svg_of(const Canvas& canvas) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(to_svg(canvas.display_list()).c_str()));
  return doc;
}

pugi::xml_node node_group(const pugi::xml_document& doc, std::uint16_t id) {
  return doc.find_node([&](pugi::xml_node n) {
    return std::string(n.name()) == "g" && tree_node_group_id(id) == n.attribute("id").value();
  });
}

// The x extent of an SVG rectangle path "Mx yLx y...".
double path_width(const char* d) {
  std::string s = d;
  for (char& c : s)
    if (c == 'M' || c == 'L' || c == 'Z') c = ' ';
  std::stringstream in(s);
  double x = 0.0, y = 0.0, lo = 1e9, hi = -1e9;
  while (in >> x >> y) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi - lo;
}

TEST(TreeFigure, StripesEachNodeByItsShareOfStatuses) {
  analysis::NodeStats s;
  s.node_id = 0;
  s.ticks = 10;
  s.successes = 6;
  s.failures = 3;
  s.running = 1;
  GraphvizRenderer graphviz;
  const TreeFigure fig = tree_stats_figure(two_node_tree(), {s}, "title", graphviz);
  const pugi::xml_document doc = svg_of(fig.canvas);
  const FigurePalette c = FigurePalette::of(PaletteKind::Default);
  // Node 0: three stripes in the status colours, as wide as their shares; then the outline.
  std::vector<std::pair<std::string, double>> stripes;
  for (pugi::xml_node p : node_group(doc, 0).children("path"))
    if (std::string(p.attribute("fill").value()) != "none")
      stripes.emplace_back(p.attribute("fill").value(), path_width(p.attribute("d").value()));
  ASSERT_EQ(stripes.size(), 3u);
  EXPECT_EQ(stripes[0].first, hex(c.success));
  EXPECT_EQ(stripes[1].first, hex(c.failure));
  EXPECT_EQ(stripes[2].first, hex(c.running));
  const double total = stripes[0].second + stripes[1].second + stripes[2].second;
  EXPECT_NEAR(stripes[0].second / total, 0.6, 0.01);
  EXPECT_NEAR(stripes[1].second / total, 0.3, 0.01);
  EXPECT_NEAR(stripes[2].second / total, 0.1, 0.01);
  std::vector<std::string> texts;
  for (pugi::xml_node t : node_group(doc, 0).children("text")) texts.push_back(t.child_value());
  EXPECT_EQ(texts, (std::vector<std::string>{"[0] Selector", "ticked 10: S 60% F 30% R 10%",
                                             "worst 0 us"}));
  // Node 1, never ticked: the not-ticked fill and a dashed outline.
  const pugi::xml_node leaf = node_group(doc, 1);
  EXPECT_EQ(std::string(leaf.child("path").attribute("fill").value()), hex(c.not_ticked));
  EXPECT_FALSE(leaf.child("path").next_sibling("path").attribute("stroke-dasharray").empty());
  EXPECT_EQ(std::string(leaf.child("text").child_value()), "[1] GoalCenter");
}

TEST(TreeFigure, RendersARobotsTreeAtAFrameAsAPng) {
  const auto& log = simulated_log();
  GraphvizRenderer graphviz;
  const std::string png = (testing::test_dir() / "tree.png").string();
  write_tree_at_frame(log, TeamColor::Yellow, 1, 200, graphviz, png);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_GT(img.cols, 100);
  EXPECT_THROW(write_tree_at_frame(log, TeamColor::Yellow, 9, 200, graphviz, png),
               std::runtime_error);
  EXPECT_THROW(graphviz.layout("digraph {"), std::runtime_error);
}

// Renderers made one after another in one process, as by two reports: each used to hold a
// Graphviz context of its own, and the second read memory the first had freed inside Graphviz's
// pango plugin (a heap-use-after-free the sanitizer build reports).
TEST(TreeFigure, RenderersOneAfterAnotherInOneProcessBothLayOut) {
  for (int i = 0; i < 3; ++i) {
    GraphvizRenderer graphviz;
    const TreeFigure fig = tree_stats_figure(two_node_tree(), {}, "title", graphviz);
    EXPECT_GT(fig.canvas.width(), 50);
  }
}

}  // namespace
}  // namespace vsss::reports

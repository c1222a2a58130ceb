// `vsss figure`'s drawings, read back from what they write: the SVG's robots and ball sit where
// their positions map to and its text is <text>; the RRT tree drawn has the recorded number of
// edges and vertices; a tree figure's statuses are FrameInspection's (what `replay inspect`
// prints); the greyscale palette tells statuses and teams apart in grey on the rendered pixels.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <pugixml.hpp>
#include <sstream>

#include "replay/frame_inspection.h"
#include "reports/field_renderer.h"
#include "reports/figure.h"
#include "reports/svg_writer.h"
#include "simulated_log.h"

namespace vsss::reports {
namespace {

using testing::simulated_log;

// The points of an SVG path's "M x yL x y..." data.
std::vector<PixelPoint> path_points(const std::string& d) {
  std::vector<PixelPoint> out;
  std::string s = d;
  for (char& c : s)
    if (c == 'M' || c == 'L' || c == 'Z') c = ' ';
  std::stringstream in(s);
  PixelPoint p;
  while (in >> p.x >> p.y) out.push_back(p);
  return out;
}

pugi::xml_node group(const pugi::xml_document& doc, const std::string& id) {
  return doc.find_node([&](pugi::xml_node n) {
    return std::string(n.name()) == "g" && id == n.attribute("id").value();
  });
}

// A frame of the simulated match where yellow grew an RRT tree, and the call's robot and index.
struct RrtFrame {
  std::int64_t frame = -1;
  int robot = -1;
  int call = -1;
  RrtCall recorded;
};

RrtFrame frame_with_rrt_tree() {
  RrtFrame out;
  simulated_log().for_each_trace(TeamColor::Yellow, [&](const TickTrace& t) {
    for (const RobotTrace& r : t.robots)
      for (std::size_t k = 0; k < r.rrt_calls.size(); ++k)
        if (out.frame < 0 && r.rrt_calls[k].tree_vertices > 3)
          out = {t.frame_number, r.robot_id, static_cast<int>(k), r.rrt_calls[k]};
  });
  return out;
}

FigureRequest field_request(std::int64_t frame) {
  FigureRequest r;
  r.kind = FigureRequest::Kind::Field;
  r.frame = frame;
  return r;
}

TEST(FieldFigure, SvgPutsRobotsAndBallWhereTheirPositionsMapAndKeepsTextAsText) {
  const auto& log = simulated_log();
  const std::int64_t n = 200;
  const FigureRequest r = field_request(n);
  const SteadyClock clock;
  GraphvizRenderer graphviz;
  const Figure fig = draw_figure(log, r, clock, graphviz);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(to_svg(fig.canvas.display_list()).c_str()));
  const pugi::xml_node svg = doc.child("svg");
  EXPECT_EQ(std::string(svg.attribute("width").value()), "240.9449pt");  // 8.5 cm
  const FieldView view = field_view_of(log.metadata().field, field_figure_settings(r));
  const auto frame = log.frame(n);
  ASSERT_TRUE(frame);
  int robots = 0;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
    for (const RobotObservation& o : frame->team(team)) {
      if (!o.seen) continue;
      const pugi::xml_node g = group(doc, robot_group_id(team, o.id));
      ASSERT_TRUE(g) << robot_group_id(team, o.id);
      // The body is the group's first path: its corners' mean is the robot's centre.
      const std::vector<PixelPoint> body = path_points(g.child("path").attribute("d").value());
      ASSERT_EQ(body.size(), 4u);
      PixelPoint mean;
      for (const PixelPoint& p : body) mean = {mean.x + p.x / 4.0, mean.y + p.y / 4.0};
      const PixelPoint want = view.to_px(o.pose.position_m);
      EXPECT_NEAR(mean.x, want.x, 0.02) << robot_group_id(team, o.id);
      EXPECT_NEAR(mean.y, want.y, 0.02) << robot_group_id(team, o.id);
      ++robots;
    }
  EXPECT_EQ(robots, 6);
  ASSERT_TRUE(frame->ball.seen);
  const pugi::xml_node ball = group(doc, kBallGroupId).child("circle");
  ASSERT_TRUE(ball);
  const PixelPoint want = view.to_px(frame->ball.position_m);
  EXPECT_NEAR(ball.attribute("cx").as_double(), want.x, 0.01);
  EXPECT_NEAR(ball.attribute("cy").as_double(), want.y, 0.01);
  // Text is text: the legend's words are in <text> elements, and no glyph is a <use>.
  bool legend = false;
  for (const pugi::xpath_node& t : doc.select_nodes("//text"))
    legend = legend || std::string(t.node().child_value()) == "yellow robot (id, heading)";
  EXPECT_TRUE(legend);
  EXPECT_TRUE(doc.select_nodes("//use").empty());
  EXPECT_TRUE(doc.select_nodes("//symbol").empty());
}

TEST(FieldFigure, DrawsTheRegeneratedRrtTreeWithTheRecordedSize) {
  const RrtFrame rf = frame_with_rrt_tree();
  ASSERT_GE(rf.frame, 0) << "no RRT tree in the simulated match";
  FigureRequest r = field_request(rf.frame);
  r.team = TeamColor::Yellow;
  r.robot = rf.robot;
  const SteadyClock clock;
  GraphvizRenderer graphviz;
  const Figure fig = draw_figure(simulated_log(), r, clock, graphviz);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(to_svg(fig.canvas.display_list()).c_str()));
  const pugi::xml_node g = group(doc, rrt_group_id(TeamColor::Yellow, rf.robot, rf.call));
  ASSERT_TRUE(g);
  // An edge is a path, a vertex a dot.
  std::size_t edges = 0, vertices = 0;
  for (pugi::xml_node p : g.children("path"))
    edges += path_points(p.attribute("d").value()).size() == 2;
  for (pugi::xml_node c : g.children("circle")) vertices += c ? 1 : 0;
  EXPECT_EQ(static_cast<std::int64_t>(edges), rf.recorded.tree_edges);
  EXPECT_EQ(static_cast<std::int64_t>(vertices), rf.recorded.tree_vertices);
  // --robot: no other robot's planning is drawn.
  for (const pugi::xpath_node& n : doc.select_nodes("//g[starts-with(@id, 'rrt-')]"))
    EXPECT_EQ(std::string(n.node().attribute("id").value())
                  .rfind(fmt::format("rrt-yellow-{}-", rf.robot), 0),
              0u)
        << n.node().attribute("id").value();
}

// The status a node's box is filled with, read back through the palette.
std::string status_of_fill(const FigurePalette& c, const std::string& fill) {
  if (fill == hex(c.success)) return "SUCCESS";
  if (fill == hex(c.failure)) return "FAILURE";
  if (fill == hex(c.running)) return "RUNNING";
  if (fill == hex(c.not_ticked)) return "not ticked";
  return "?" + fill;
}

TEST(TreeFigure, EveryNodeShowsTheStatusTheInspectionGives) {
  const auto& log = simulated_log();
  const replay::FrameInspector inspector(log);
  int checked_frames = 0;
  for (std::int64_t n : {120, 300, 450, 600}) {
    for (int robot = 0; robot < 3; ++robot) {
      FigureRequest r;
      r.kind = FigureRequest::Kind::Tree;
      r.frame = n;
      r.team = TeamColor::Yellow;
      r.robot = robot;
      replay::InspectionRequest q;
      q.teams = {TeamColor::Yellow};
      q.robot = robot;
      const replay::FrameInspection in = inspector.inspect(n, q);
      ASSERT_EQ(in.teams.size(), 1u);
      const replay::RobotInspection& ri = in.teams[0].robots.at(0);
      if (!ri.trace.present) continue;
      const SteadyClock clock;
      GraphvizRenderer graphviz;
      const Figure fig = draw_figure(log, r, clock, graphviz);
      pugi::xml_document doc;
      ASSERT_TRUE(doc.load_string(to_svg(fig.canvas.display_list()).c_str()));
      std::map<std::uint16_t, std::string> want;
      for (std::uint16_t id = 0; id < ri.tree->size(); ++id) want[id] = "not ticked";
      for (const replay::NodeInspection& ni : ri.nodes)
        want[ni.tick.node_id] = std::string(bt::to_string(ni.tick.status));
      const FigurePalette colours = FigurePalette::of(PaletteKind::Default);
      double executing_w = 0.0, other_w = 0.0;
      for (const auto& [id, status] : want) {
        const pugi::xml_node g = group(doc, tree_node_group_id(id));
        ASSERT_TRUE(g) << "node " << id;
        const pugi::xml_node box = g.child("path");
        EXPECT_EQ(status_of_fill(colours, box.attribute("fill").value()), status)
            << "frame " << n << " robot " << robot << " node " << id;
        // Not ticked: dashed; ticked: solid, the executing leaf three times as thick.
        const pugi::xml_node outline = box.next_sibling("path");
        EXPECT_EQ(outline.attribute("stroke-dasharray").empty(), status != "not ticked");
        if (status != "not ticked") {
          const double w = outline.attribute("stroke-width").as_double();
          (ri.executing_leaf_id && *ri.executing_leaf_id == id ? executing_w : other_w) = w;
        }
        // The node's name is text.
        EXPECT_EQ(std::string(g.child("text").child_value()), ri.tree->nodes[id].name);
      }
      if (ri.executing_leaf_id && other_w > 0.0) {
        EXPECT_NEAR(executing_w, 3.0 * other_w, 0.002);
      }
      ++checked_frames;
    }
  }
  EXPECT_GT(checked_frames, 3);
}

// A robot whose tree shows each status once and one node not ticked.
replay::RobotInspection every_status() {
  auto tree = std::make_shared<bt::TreeDefinition>();
  tree->main_tree = "T";
  const char* names[] = {"Root", "Ok", "No", "Going", "Idle"};
  for (std::uint16_t i = 0; i < 5; ++i) {
    bt::NodeDefinition n;
    n.id = i;
    n.name = names[i];
    n.type = i == 0 ? "Sequence" : names[i];
    n.parent = i == 0 ? -1 : 0;
    n.kind = i == 0 ? bt::NodeKind::Composite : bt::NodeKind::Action;
    tree->nodes.push_back(n);
  }
  tree->nodes[0].children = {1, 2, 3, 4};
  replay::RobotInspection r;
  r.tree = tree;
  r.trace.present = true;
  for (auto [id, s] : {std::pair{0, bt::Status::Running}, std::pair{1, bt::Status::Success},
                       std::pair{2, bt::Status::Failure}, std::pair{3, bt::Status::Running}})
    r.nodes.push_back({NodeTick{static_cast<std::uint16_t>(id), s, 0}, ""});
  r.executing_leaf_id = 3;
  return r;
}

TEST(GreyscalePalette, StatusesAreDistinctGreysOnTheRenderedTree) {
  TreeFigureSettings s;
  s.colours = FigurePalette::of(PaletteKind::Greyscale);
  s.layout = TreeLayout::Vertical;
  GraphvizRenderer graphviz;
  const TreeFigure fig = tree_at_frame_figure(every_status(), s, graphviz);
  const RasterImage img = fig.canvas.raster(1.0);
  // Each box's fill, read at a pixel just inside its right edge (away from symbol and text),
  // as the grey a greyscale conversion gives.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(to_svg(fig.canvas.display_list()).c_str()));
  std::vector<double> greys;
  for (std::uint16_t id : {1, 2, 3, 4}) {
    const auto box =
        path_points(group(doc, tree_node_group_id(id)).child("path").attribute("d").value());
    const Rgb c =
        img.at(static_cast<int>(box[1].x - 3.0), static_cast<int>((box[1].y + box[2].y) / 2.0));
    EXPECT_EQ(c.r, c.g);  // grey already
    greys.push_back(grey_level(c));
  }
  for (std::size_t i = 0; i < greys.size(); ++i)
    for (std::size_t j = i + 1; j < greys.size(); ++j)
      EXPECT_GE(std::abs(greys[i] - greys[j]), 30.0) << i << " " << j;
}

TEST(GreyscalePalette, TeamsBallAndFloorAreDistinctGreysOnTheRenderedField) {
  FieldScene scene;
  scene.ball_m = Vec2{-0.4, -0.1};
  scene.robots.push_back({TeamColor::Yellow, 1, Pose{{0.3, 0.2}, 0.0}, 0});
  scene.robots.push_back({TeamColor::Blue, 2, Pose{{-0.2, 0.3}, 0.0}, 0});
  FieldRenderSettings s;
  s.colours = FigurePalette::of(PaletteKind::Greyscale);
  const Canvas canvas = render_field(scene, s);
  const FieldView view = field_view_of(scene.field, s);
  const auto grey_at = [&](Vec2 p) {
    const PixelPoint q = view.to_px(p);
    return grey_level(canvas.pixel(static_cast<int>(q.x), static_cast<int>(q.y)));
  };
  const double yellow = grey_at({0.3 - 0.025, 0.2 - 0.025}),
               blue = grey_at({-0.2 - 0.025, 0.3 - 0.025}), ball = grey_at({-0.4, -0.1}),
               floor = grey_at({0.5, -0.45});
  const std::vector<double> all{yellow, blue, ball, floor};
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j)
      EXPECT_GE(std::abs(all[i] - all[j]), 30.0) << i << " " << j;
}

TEST(FieldLayers, ParsesSubsetsAndNamesTheUnknownPart) {
  const FieldLayers l = parse_field_layers("robots,rrt");
  EXPECT_TRUE(l.robots);
  EXPECT_TRUE(l.rrt);
  EXPECT_FALSE(l.ball);
  EXPECT_FALSE(l.labels);
  try {
    parse_field_layers("robots,trees");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'trees'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsss::reports

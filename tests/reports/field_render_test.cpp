// The field renderer draws what a scene holds where it belongs, a log's frame renders with the
// regenerated RRT trees, and the PNG written decodes at the size asked.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "replay/reexecution.h"
#include "reports/field_renderer.h"
#include "reports/field_scene_builder.h"
#include "reports/frame_renderer.h"
#include "reports/palette.h"
#include "simulated_log.h"

namespace vsss::reports {
namespace {

using testing::simulated_log;

Rgb at(const Canvas& c, PixelPoint p) {
  return c.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
}

TEST(FieldRenderer, DrawsTheBallAndTheRobotsWhereTheyAre) {
  FieldScene scene;
  scene.ball_m = Vec2{-0.4, -0.1};
  scene.robots.push_back({TeamColor::Yellow, 1, Pose{{0.3, 0.2}, 0.0}, 'M'});
  scene.robots.push_back({TeamColor::Blue, 2, Pose{{-0.2, 0.3}, 1.0}, 0});
  const FieldRenderSettings settings;
  const Canvas canvas = render_field(scene, settings);
  ASSERT_EQ(canvas.width(), 700);
  ASSERT_EQ(canvas.height(), 620);
  const FieldView view = field_view_of(scene.field, settings);
  EXPECT_EQ(at(canvas, view.to_px({-0.4, -0.1})), palette::kBall);
  // Near a corner of the body, away from the id and the heading.
  EXPECT_EQ(at(canvas, view.to_px({0.3 - 0.025, 0.2 - 0.025})), team_colour(TeamColor::Yellow));
  EXPECT_EQ(at(canvas, view.to_px(Vec2{-0.2, 0.3} + Vec2::from_polar(0.03, 1.0 + 2.36))),
            team_colour(TeamColor::Blue));
  // An empty spot of the floor.
  EXPECT_EQ(at(canvas, view.to_px({0.5, -0.45})), palette::kFieldFloor);

  scene.ball_m.reset();
  EXPECT_EQ(at(render_field(scene, settings), view.to_px({-0.4, -0.1})), palette::kFieldFloor);
}

TEST(FieldRenderer, DrawsPathsTreesAndTargetsInTeamColours) {
  FieldScene scene;
  PlanMark plan;
  plan.team = TeamColor::Blue;
  plan.chosen = true;
  plan.path_m = {{-0.6, -0.4}, {0.6, -0.4}};
  plan.tree_vertex_m = {{-0.6, 0.4}, {0.6, 0.4}};
  plan.tree_edge = {{0, 1}};
  scene.plans.push_back(plan);
  const FieldRenderSettings settings;
  const Canvas canvas = render_field(scene, settings);
  const FieldView view = field_view_of(scene.field, settings);
  EXPECT_EQ(at(canvas, view.to_px({0.1, -0.4})), team_colour(TeamColor::Blue));
  // The tree is drawn, thinner and dimmer than the path.
  const Rgb tree = at(canvas, view.to_px({0.1, 0.4}));
  EXPECT_NE(tree, palette::kFieldFloor);
  EXPECT_NE(tree, team_colour(TeamColor::Blue));
}

TEST(FieldSceneBuilder, TakesRegeneratedTreesAndMirrorsTheTriangulation) {
  const auto& log = simulated_log();
  // A frame where yellow grew an RRT tree.
  std::int64_t frame = -1;
  std::int32_t vertices = 0;
  log.for_each_trace(TeamColor::Yellow, [&](const TickTrace& t) {
    for (const RobotTrace& r : t.robots)
      for (const RrtCall& c : r.rrt_calls)
        if (frame < 0 && c.tree_vertices > 0) frame = t.frame_number, vertices = c.tree_vertices;
  });
  ASSERT_GE(frame, 0) << "no RRT tree in the simulated match";
  const SteadyClock clock;
  const auto trace = replay::regenerate(log, TeamColor::Yellow, frame, clock);
  ASSERT_TRUE(trace);
  const FieldSceneBuilder builder(log.metadata());
  const auto f = log.frame(frame);
  const Half half = log.referee_at(frame).half;
  const FieldScene scene =
      builder.build(*f, nullptr, {{TeamColor::Yellow, &*trace}}, half, "caption");
  bool found = false;
  for (const PlanMark& p : scene.plans)
    found |= p.team == TeamColor::Yellow &&
             static_cast<std::int32_t>(p.tree_vertex_m.size()) == vertices;
  EXPECT_TRUE(found);
  EXPECT_EQ(scene.caption, "caption");

  // Both teams' triangulations: one team's is the other's rotated by pi (they share samples).
  const FieldScene both = builder.build(
      *f, nullptr, {{TeamColor::Yellow, &*trace}, {TeamColor::Blue, &*trace}}, half, "");
  ASSERT_EQ(both.triangulations.size(), 2u);
  const auto& a = both.triangulations[0].vertex_m;
  const auto& b = both.triangulations[1].vertex_m;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a[0], -b[0]);
}

// The teams change ends at half time (the simulated match's second half begins at 6 s): a
// team's triangulation is drawn on the side it plays the frame's half on.
TEST(FieldSceneBuilder, DrawsTheTriangulationOnTheSideOfTheHalf) {
  const auto& log = simulated_log();
  const std::int64_t frame = 500;
  ASSERT_EQ(log.referee_at(frame).half, Half::Second);
  const auto f = log.frame(frame);
  ASSERT_TRUE(f);
  const auto trace = log.trace(TeamColor::Yellow, frame);
  ASSERT_TRUE(trace);
  const FieldSceneBuilder builder(log.metadata());
  auto yellow_vertices = [&](Half half) {
    const FieldScene scene = builder.build(*f, nullptr, {{TeamColor::Yellow, &*trace}}, half, "");
    for (const TriangulationMark& t : scene.triangulations)
      if (t.team == TeamColor::Yellow) return t.vertex_m;
    ADD_FAILURE() << "no yellow triangulation";
    return std::vector<Vec2>{};
  };
  const std::vector<Vec2> first = yellow_vertices(Half::First);
  const std::vector<Vec2> second = yellow_vertices(Half::Second);
  ASSERT_FALSE(first.empty());
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(second[i], -first[i]) << i;
  // Yellow defends +x in the first half: its samples (own goal at -x in its frame) turned round.
  double mean_x = 0.0;
  for (const Vec2& v : first) mean_x += v.x / static_cast<double>(first.size());
  const auto config = replay::recorded_config(log.metadata(), TeamColor::Yellow);
  double samples_x = 0.0;
  for (const PositioningSample& s : config->assistant_positions->samples())
    samples_x += s.ball_m.x / static_cast<double>(first.size());
  EXPECT_NEAR(mean_x, -samples_x, 1e-9);
}

TEST(FrameRenderer, RendersALogFrameAsAPngOfTheSizeAsked) {
  const auto& log = simulated_log();
  const SteadyClock clock;
  FieldRenderSettings settings;
  settings.width_px = 640;
  settings.height_px = 560;
  const Canvas c = render_log_frame(log, 300, clock, settings);
  const std::string png = (testing::test_dir() / "frame300.png").string();
  c.write_png(png);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 560);
  EXPECT_THROW(render_log_frame(log, log.last_frame() + 10, clock), std::runtime_error);
}

}  // namespace
}  // namespace vsss::reports

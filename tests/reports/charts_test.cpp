// Chart axes: tick values and texts, computed by hand; the quality figure draws its limits.
#include <gtest/gtest.h>

#include "reports/chart.h"
#include "reports/palette.h"
#include "reports/quality_figure.h"

namespace vsss::reports {
namespace {

TEST(ChartAxes, LinearTicksAreRoundMultiples) {
  EXPECT_EQ(axis_ticks(Axis{0.0, 600.0, false, ""}, 7),
            (std::vector<double>{0, 100, 200, 300, 400, 500, 600}));
  EXPECT_EQ(axis_ticks(Axis{0.0, 600.0, false, ""}, 13),
            (std::vector<double>{0, 50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600}));
  EXPECT_EQ(axis_ticks(Axis{-0.3, 0.7, false, ""}, 5),
            (std::vector<double>{-0.2, 0.0, 0.2, 0.4, 0.6}));
}

TEST(ChartAxes, LogTicksAreDecadesWithTwoAndFiveWhenThereIsRoom) {
  EXPECT_EQ(axis_ticks(Axis{0.1, 100.0, true, ""}, 10),
            (std::vector<double>{0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100}));
  EXPECT_EQ(axis_ticks(Axis{0.001, 100.0, true, ""}, 8),
            (std::vector<double>{0.001, 0.01, 0.1, 1, 10, 100}));
  // Eight decades in at most four ticks: every other decade.
  EXPECT_EQ(axis_ticks(Axis{1e-5, 1e3, true, ""}, 4),
            (std::vector<double>{1e-5, 1e-3, 1e-1, 1e1, 1e3}));
}

TEST(ChartAxes, FractionIsLinearOrLogarithmic) {
  EXPECT_DOUBLE_EQ(Axis({0.0, 10.0, false, ""}).fraction(2.5), 0.25);
  EXPECT_DOUBLE_EQ(Axis({1.0, 1000.0, true, ""}).fraction(10.0), 1.0 / 3.0);
}

TEST(ChartAxes, TickTexts) {
  EXPECT_EQ(tick_text(0.0), "0");
  EXPECT_EQ(tick_text(0.5), "0.5");
  EXPECT_EQ(tick_text(100000.0), "100000");
  EXPECT_EQ(tick_text(1e-5), "1e-05");
}

TEST(Palette, SequentialColourRunsFromDarkToBright) {
  EXPECT_EQ(sequential_colour(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(sequential_colour(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(sequential_colour(2.0), sequential_colour(1.0));
  EXPECT_EQ(hex(Rgb{255, 16, 0}), "#ff1000");
}

// The red limit lines (20 reversals a minute, 5 % stuck): one in each panel, where the axes put
// them. A row of pixels just under the plots' top edge crosses both and no bar.
TEST(QualityFigure, DrawsTheLimitInEachPanel) {
  analysis::QualityAnalysis q;
  q.game_on_s = 60.0;
  analysis::RobotQuality r;
  r.team = TeamColor::Yellow;
  r.reversals_per_min = 10.0;
  r.commanded_reversals_per_min = 30.0;
  r.stuck_pct = 2.0;
  r.wall_pct = 1.0;
  q.robots = {r, r};
  const Canvas c = quality_figure(q, analysis::AnalysisOptions{});
  EXPECT_EQ(c.width(), 1200);
  EXPECT_EQ(c.height(), 86 + 2 * 44 + 60);
  std::vector<int> red;  // columns of limit red, one run per line
  for (int x = 0; x < c.width(); ++x) {
    const Rgb p = c.pixel(x, 86 + 3);
    const bool is_red = p.r > 150 && p.g < 60 && p.b < 60;
    if (is_red && (red.empty() || red.back() < x - 1)) red.push_back(x);
    if (is_red) red.back() = x;
  }
  ASSERT_EQ(red.size(), 2u);
  // The reversals panel is the left half, the shares panel the right one.
  EXPECT_LT(red[0], c.width() / 2);
  EXPECT_GT(red[1], c.width() / 2);
}

}  // namespace
}  // namespace vsss::reports

// The sample file: its grammar, `mirror y`, and an error naming file:line for each mistake.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config_error.h"
#include "core/geometry/angle.h"
#include "core/positioning/positioning.h"

namespace vsss {
namespace {

const char* const kStaged =
    "# staged\n"
    "\n"
    "-0.3 0.0   -0.5 0.0   0\n"
    " 0.3 0.0    0.1 0.0   0   # trailing comment\n"
    "\t0.0 0.4   -0.2 0.2   +30\r\n";

// The message of the ConfigError that parsing `text` throws ("" if none).
std::string parse_error(const std::string& text) {
  try {
    DelaunayPositioning::parse(text, "staged.txt");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(PositioningFile, ReadsSamplesCommentsAndBlankLines) {
  const auto p = DelaunayPositioning::parse(kStaged, "staged.txt");
  ASSERT_EQ(p.samples().size(), 3u);
  EXPECT_EQ(p.samples()[0].line, 3);
  EXPECT_EQ(p.samples()[1].line, 4);
  EXPECT_EQ(p.samples()[2].line, 5);
  EXPECT_EQ(p.samples()[2].ball_m, (Vec2{0.0, 0.4}));
  EXPECT_EQ(p.samples()[2].robot.position_m, (Vec2{-0.2, 0.2}));
  EXPECT_DOUBLE_EQ(p.samples()[2].robot.heading_rad, deg_to_rad(30.0));
  EXPECT_EQ(p.source_text(), kStaged);
}

TEST(PositioningFile, HeadingsAreWrapped) {
  const auto p = DelaunayPositioning::parse("0 0 0 0 270\n0.1 0 0 0 -190\n0 0.1 0 0 540\n", "w");
  EXPECT_NEAR(p.samples()[0].robot.heading_rad, deg_to_rad(-90.0), 1e-12);
  EXPECT_NEAR(p.samples()[1].robot.heading_rad, deg_to_rad(170.0), 1e-12);
  EXPECT_NEAR(p.samples()[2].robot.heading_rad, deg_to_rad(180.0), 1e-12);
}

TEST(PositioningFile, MirrorYAddsTheMirroredSamples) {
  const auto p = DelaunayPositioning::parse(
      "mirror y\n"
      "-0.3 0.0  -0.5 0.0  0\n"  // on the axis: not copied
      " 0.3 0.0   0.1 0.0  180\n"
      " 0.1 0.2   0.1 0.05 20\n"  // copied to (0.1, -0.2) -> (0.1, -0.05), -20 degrees
      " 0.0 0.4  -0.2 0.2  30\n",
      "m.txt");
  ASSERT_EQ(p.samples().size(), 6u);
  EXPECT_FALSE(p.samples()[3].mirrored);
  const auto& m1 = p.samples()[4];
  EXPECT_TRUE(m1.mirrored);
  EXPECT_EQ(m1.line, 4);
  EXPECT_EQ(m1.ball_m, (Vec2{0.1, -0.2}));
  EXPECT_EQ(m1.robot.position_m, (Vec2{0.1, -0.05}));
  EXPECT_DOUBLE_EQ(m1.robot.heading_rad, -deg_to_rad(20.0));
  EXPECT_EQ(p.samples()[5].ball_m, (Vec2{0.0, -0.4}));
  // The mirrored half answers the mirror image.
  const Pose top = p.query({0.1, 0.15}), bottom = p.query({0.1, -0.15});
  EXPECT_NEAR(bottom.position_m.x, top.position_m.x, 1e-12);
  EXPECT_NEAR(bottom.position_m.y, -top.position_m.y, 1e-12);
  EXPECT_NEAR(bottom.heading_rad, -top.heading_rad, 1e-12);
  // And a mirror of 180 degrees stays 180 (wrapped), not -180.
  const auto q =
      DelaunayPositioning::parse("mirror y\n0 0 0 0 0\n0.1 0 0 0 0\n0 0.1 0 0 180\n", "q");
  EXPECT_GT(q.samples()[3].robot.heading_rad, 0.0);
}

TEST(PositioningFile, MirrorYTakesTheTopHalfOnly) {
  const std::string e = parse_error(
      "0.0 0.0  0 0 0\n"
      "0.3 -0.2  0 0 0\n"
      "mirror y\n");
  EXPECT_EQ(e,
            "staged.txt:2: ball y -0.2 < 0 with 'mirror y' (line 3): calibrate the top half "
            "(y >= 0), the bottom half is its mirror image");
  // A copy within 1 mm of its original (a ball almost on the axis) is a duplicate.
  const std::string d = parse_error("mirror y\n0 0 0 0 0\n0.3 0.0004 0 0 0\n0.3 0.3 0 0 0\n");
  EXPECT_TRUE(starts_with(d,
                          "staged.txt:3: duplicate ball position (0.3, -0.0004) (the copy made "
                          "by 'mirror y'), first at line 3"))
      << d;
}

TEST(PositioningFile, MirrorYAxisPosesMustBeTheirOwnMirror) {
  const std::string e = parse_error("mirror y\n-0.5 0 0 0.1 0\n0.5 0.0 0 0 0\n0 0.4 0 0 0\n");
  EXPECT_TRUE(starts_with(e,
                          "staged.txt:2: with 'mirror y' a ball on y = 0 needs its robot on "
                          "y = 0, heading 0 or 180 degrees"))
      << e;
  EXPECT_TRUE(starts_with(parse_error("mirror y\n-0.5 0 0 0 0\n0.5 0.0 0 0 90\n0 0.4 0 0 0\n"),
                          "staged.txt:3: with 'mirror y' a ball on y = 0"));
}

TEST(PositioningFile, MirrorYNeedsTheTopHalfToReachTheAxis) {
  const std::string e = parse_error("mirror y\n-0.5 0.1 0 0 0\n0.5 0.0 0 0 0\n0 0.4 0 0 0\n");
  EXPECT_TRUE(starts_with(e, "staged.txt: with 'mirror y' the leftmost and the rightmost samples"))
      << e;
}

// Cocircular cells (a calibration grid) tie the Delaunay diagonals; the mirror must still give
// the mirror image exactly, even where the two diagonals blend differently.
TEST(PositioningFile, MirrorYHalvesAgreeOnAGrid) {
  std::string text = "mirror y\n";
  int n = 0;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 3; ++j) {
      const double bx = -0.6 + 0.3 * i, by = 0.2 * j;
      // A robot position that is not linear in the ball's, so the diagonal matters.
      // (On the axis the pose must be its own mirror image.)
      const double rx = 0.5 * bx + 0.1 * ((i + j) % 2);
      const double ry = j == 0 ? 0.0 : 0.3 * by * by + 0.05 * (i % 2);
      const int heading_deg = j == 0 ? 0 : 10 * i - 7 * j;
      text += std::to_string(bx) + " " + std::to_string(by) + " " + std::to_string(rx) + " " +
              std::to_string(ry) + " " + std::to_string(heading_deg) + "\n";
      ++n;
    }
  const auto p = DelaunayPositioning::parse(text, "grid");
  EXPECT_EQ(p.samples().size(), static_cast<std::size_t>(n + 15));
  for (int i = 0; i <= 120; ++i)
    for (int j = 1; j <= 60; ++j) {
      const Vec2 q{-0.6 + 0.01 * i, 0.01 * j};
      const Pose top = p.query(q), bottom = p.query({q.x, -q.y});
      ASSERT_EQ(bottom.position_m.x, top.position_m.x) << q.x << ", " << q.y;
      ASSERT_EQ(bottom.position_m.y, -top.position_m.y) << q.x << ", " << q.y;
      ASSERT_NEAR(bottom.heading_rad, -top.heading_rad, 1e-12) << q.x << ", " << q.y;
      const auto lt = p.locate(q), lb = p.locate({q.x, -q.y});
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(lt.weight[k], lb.weight[k]);
        const auto &st = p.samples()[lt.sample[k]], &sb = p.samples()[lb.sample[k]];
        ASSERT_EQ(sb.ball_m, (Vec2{st.ball_m.x, -st.ball_m.y}));
      }
    }
  // The drawing shows the faces the queries use: the top half's and their mirror images.
  for (const auto& t : p.triangles()) {
    const auto &a = p.samples()[t[0]].ball_m, &b = p.samples()[t[1]].ball_m,
               &c = p.samples()[t[2]].ball_m;
    EXPECT_GT((b - a).cross(c - a), 0.0);  // counter-clockwise
    EXPECT_TRUE((a.y >= 0 && b.y >= 0 && c.y >= 0) || (a.y <= 0 && b.y <= 0 && c.y <= 0));
  }
  EXPECT_EQ(p.triangles().size(), 2u * 4u * 3u * 2u);
}

TEST(PositioningFile, WrongNumberOfNumbersNamesTheLine) {
  const std::string e = parse_error(std::string(kStaged) + "0.1 0.2 0.3 0.4\n");
  EXPECT_TRUE(starts_with(e, "staged.txt:6: expected 5 numbers")) << e;
  EXPECT_NE(e.find("found 4"), std::string::npos) << e;
  EXPECT_TRUE(starts_with(parse_error("0 0 0 0 0 0\n"), "staged.txt:1: expected 5 numbers"));
}

TEST(PositioningFile, NonNumberNamesTheLineAndTheField) {
  const std::string e = parse_error("0 0 0 0 0\n\n0.1 0.2 abc 0.3 0\n");
  EXPECT_EQ(e, "staged.txt:3: 'abc' is not a number (robot_x_m)");
  EXPECT_TRUE(starts_with(parse_error("0.1, 0.2 0 0 0\n"), "staged.txt:1: '0.1,' is not a number"));
}

TEST(PositioningFile, NanAndInfinityNameTheLine) {
  EXPECT_EQ(parse_error("0 0 0 0 0\n0.1 nan 0 0 0\n"),
            "staged.txt:2: ball_y_m is nan; every value must be finite");
  EXPECT_EQ(parse_error("0 0 0 0 inf\n"),
            "staged.txt:1: robot_heading_deg is inf; every value must be finite");
}

TEST(PositioningFile, OutsideTheFieldNamesTheLine) {
  const std::string ball = parse_error("0 0 0 0 0\n0.80 0.1 0 0 0\n");
  EXPECT_TRUE(starts_with(ball, "staged.txt:2: ball (0.8, 0.1) is outside the field")) << ball;
  const std::string robot = parse_error("0 0 0 0.70 0\n");
  EXPECT_TRUE(starts_with(robot, "staged.txt:1: robot (0, 0.7) is outside the field")) << robot;
  // The corner triangles are not field: (0.75, 0.65) is 5 cm beyond the cut.
  EXPECT_TRUE(starts_with(parse_error("0.75 0.65 0 0 0\n"), "staged.txt:1: ball"));
  // Within the tolerance is accepted.
  EXPECT_EQ(parse_error("0.76 0.0 0 0 0\n0 0 0 0 0\n0 0.66 0 0 0\n"), "");
}

TEST(PositioningFile, DuplicateNamesBothLines) {
  const std::string e =
      parse_error("0 0 0 0 0\n0.2 0.1 0 0 0\n# c\n0.2 0.1 0.3 0 0\n0 0.3 0 0 0\n");
  EXPECT_TRUE(starts_with(e, "staged.txt:4: duplicate ball position (0.2, 0.1), first at line 2"))
      << e;
}

TEST(PositioningFile, BadDirectivesNameTheLine) {
  EXPECT_EQ(parse_error("mirror x\n"),
            "staged.txt:1: unknown directive 'mirror x'; the one directive is 'mirror y'");
  EXPECT_EQ(parse_error("mirror y\nmirror y\n"),
            "staged.txt:2: 'mirror y' repeated (first at line 1)");
}

TEST(PositioningFile, TooFewSamplesNamesTheFile) {
  EXPECT_TRUE(starts_with(parse_error("# nothing\n"), "staged.txt: 0 samples"));
  EXPECT_TRUE(starts_with(parse_error("0 0 0 0 0\n0.1 0.1 0 0 0\n0.2 0.2 0 0 0\n"),
                          "staged.txt: the ball positions of all 3 samples are on one line"));
}

TEST(PositioningFile, LoadNamesThePath) {
  const auto path = std::filesystem::path(testing::TempDir()) / "positioning_bad.txt";
  {
    std::ofstream out(path);
    out << "0 0 0 0 0\n0.1 0 0 0 x\n";
  }
  try {
    DelaunayPositioning::load(path.string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":2: 'x' is not a number (robot_heading_deg)");
  }
  EXPECT_THROW(DelaunayPositioning::load("no/such/file.txt"), ConfigError);
  std::filesystem::remove(path);
}

// The format document's example is a working file.
TEST(PositioningFile, DocumentedExampleParses) {
  std::ifstream in("docs/positioning-format.md");
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto example = doc.find("## Example");
  ASSERT_NE(example, std::string::npos);
  const auto begin = doc.find("```\n", example) + 4, end = doc.find("```", begin);
  const auto p = DelaunayPositioning::parse(doc.substr(begin, end - begin), "example");
  EXPECT_EQ(p.samples().size(), 4u);
  EXPECT_EQ(p.triangles().size(), 2u);
}

}  // namespace
}  // namespace vsss

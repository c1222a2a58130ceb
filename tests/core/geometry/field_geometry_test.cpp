// The field as data: the 3 vs 3 default, the 5 vs 5 field loaded from a file, and bad files.
#include <gtest/gtest.h>

#include "core/config_error.h"
#include "core/geometry/field_geometry.h"

namespace vsss {
namespace {

TEST(FieldGeometry, ShippedFilesMatchTheBuiltInFields) {
  const FieldGeometry b = load_field_geometry("config/fields/division_b.json");
  EXPECT_EQ(field_geometry_to_json(b), field_geometry_to_json(FieldGeometry::division_b()));
  const FieldGeometry a = load_field_geometry("config/fields/division_a.json");
  EXPECT_EQ(field_geometry_to_json(a), field_geometry_to_json(FieldGeometry::division_a()));
  EXPECT_DOUBLE_EQ(a.length_m, 2.20);
  EXPECT_DOUBLE_EQ(a.width_m, 1.80);
}

TEST(FieldGeometry, ContainsHonoursWallsAndCornerTriangles) {
  const FieldGeometry f;
  EXPECT_TRUE(f.contains({0.74, 0.0}));
  EXPECT_FALSE(f.contains({0.76, 0.0}));
  EXPECT_FALSE(f.contains({0.74, 0.64}));  // inside the corner triangle
  EXPECT_TRUE(f.contains({0.70, 0.60}));
  EXPECT_FALSE(f.contains({0.70, 0.60}, 0.04));
  EXPECT_TRUE(f.in_own_goal_area({-0.70, 0.30}));
  EXPECT_FALSE(f.in_own_goal_area({-0.55, 0.0}));
  EXPECT_EQ(FieldGeometry::quadrant_of({0.1, 0.1}), Quadrant::Q1);
  EXPECT_EQ(FieldGeometry::quadrant_of({-0.1, -0.1}), Quadrant::Q3);
  EXPECT_EQ(f.free_ball_mark(Quadrant::Q2), (Vec2{-0.375, 0.25}));
}

TEST(FieldGeometry, BadFilesAreErrorsNamingTheFile) {
  EXPECT_THROW(field_geometry_from_json("{\"length_m\": -1}", "f.json"), ConfigError);
  // A field kilometres wide (a damaged or hostile log) would size grids and images past memory.
  try {
    field_geometry_from_json("{\"width_m\": 3000}", "f.json");
    ADD_FAILURE() << "a 3 km field accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "f.json: field key 'width_m' must be a number from 0 to 10 m");
  }
  EXPECT_EQ(field_geometry_from_json("{\"length_m\": 10, \"width_m\": 1.3}", "f.json").length_m,
            10.0);
  try {
    field_geometry_from_json("{\"lenght_m\": 2.2}", "f.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "f.json: unknown field key 'lenght_m'");
  }
  EXPECT_THROW(field_geometry_from_json("not json", "f.json"), ConfigError);
  EXPECT_THROW(load_field_geometry("/nonexistent.json"), ConfigError);
}

}  // namespace
}  // namespace vsss

// The Foxglove and vsss messages against their embedded JSON schemas: every key a schema requires
// is there, with the type it names, all the way down; and the values are where they belong.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "export/json_schemas.h"
#include "export/json_text.h"
#include "export/match_messages.h"
#include "export/scene_messages.h"

namespace vsss::mcap {
namespace {

using nlohmann::json;

// The subset of JSON Schema the schemas use: type, properties, required, items, oneOf of consts.
void expect_conforms(const json& value, const json& schema, const std::string& where) {
  if (schema.contains("type")) {
    const std::string type = schema["type"];
    if (type == "object") {
      ASSERT_TRUE(value.is_object()) << where;
    } else if (type == "array") {
      ASSERT_TRUE(value.is_array()) << where;
    } else if (type == "string") {
      ASSERT_TRUE(value.is_string()) << where;
    } else if (type == "integer") {
      ASSERT_TRUE(value.is_number_integer()) << where;
    } else if (type == "number") {
      ASSERT_TRUE(value.is_number()) << where;
    } else if (type == "boolean") {
      ASSERT_TRUE(value.is_boolean()) << where;
    }
  }
  if (schema.contains("oneOf")) {
    bool any = false;
    for (const json& option : schema["oneOf"])
      if (option.contains("const") && option["const"] == value) any = true;
    EXPECT_TRUE(any) << where << " = " << value.dump();
  }
  if (schema.contains("required")) {
    for (const json& key : schema["required"])
      EXPECT_TRUE(value.contains(key.get<std::string>())) << where << "." << key;
  }
  if (schema.contains("properties") && value.is_object())
    for (const auto& [key, sub] : schema["properties"].items())
      if (value.contains(key)) expect_conforms(value[key], sub, where + "." + key);
  if (schema.contains("items") && value.is_array())
    for (std::size_t i = 0; i < value.size(); ++i)
      expect_conforms(value[i], schema["items"], where + "[" + std::to_string(i) + "]");
}

void expect_conforms(const std::string& message, const std::string& schema_name) {
  expect_conforms(json::parse(message), json::parse(json_schema(schema_name)), schema_name);
}

TEST(JsonSchemas, FoxglovesAndOursAreEmbeddedUnderTheirNames) {
  EXPECT_EQ(json::parse(json_schema(kSceneUpdateSchema))["title"], "foxglove.SceneUpdate");
  EXPECT_EQ(json::parse(json_schema(kLogSchema))["title"], "foxglove.Log");
  for (const std::string& name : json_schema_names())
    EXPECT_EQ(json::parse(json_schema(name))["title"], name);
  EXPECT_THROW(json_schema("foxglove.Nothing"), std::out_of_range);
}

TEST(SceneMessages, RobotsAndBallAreWhereTheFrameHasThem) {
  const FieldGeometry field;
  const std::vector<RobotMarker> robots{
      {TeamColor::Yellow, 1, {{0.3, -0.2}, 1.0}, "Y1 main", "main"},
      {TeamColor::Blue, 0, {{-0.6, 0.1}, 0.0}, "B0", ""}};
  const std::string text = robots_scene(field, robots, Vec2{0.12, 0.34}, 1'500'000'000);
  expect_conforms(text, kSceneUpdateSchema);
  const json m = json::parse(text);
  ASSERT_EQ(m["entities"].size(), 3u);
  EXPECT_EQ(m["deletions"][0]["type"], 1);
  const json& y1 = m["entities"][0];
  EXPECT_EQ(y1["id"], "yellow/1");
  EXPECT_EQ(y1["timestamp"]["sec"], 1);
  EXPECT_EQ(y1["timestamp"]["nsec"], 500'000'000);
  EXPECT_DOUBLE_EQ(y1["cubes"][0]["pose"]["position"]["x"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(y1["cubes"][0]["pose"]["position"]["y"].get<double>(), -0.2);
  EXPECT_NEAR(y1["cubes"][0]["pose"]["orientation"]["z"].get<double>(), std::sin(0.5), 1e-5);
  EXPECT_EQ(y1["texts"][0]["text"], "Y1 main");
  const json& ball = m["entities"][2];
  EXPECT_EQ(ball["id"], "ball");
  EXPECT_DOUBLE_EQ(ball["spheres"][0]["pose"]["position"]["x"].get<double>(), 0.12);
  EXPECT_DOUBLE_EQ(ball["spheres"][0]["pose"]["position"]["y"].get<double>(), 0.34);
}

TEST(SceneMessages, EveryKindConformsToItsSchema) {
  expect_conforms(field_scene(FieldGeometry{}, 0), kSceneUpdateSchema);
  expect_conforms(plans_scene({{TeamColor::Blue, 2, {{0, 0}, {0.1, 0.1}, {0.2, 0}}, true}},
                              {{TeamColor::Blue, 2, {0.2, 0.0}}}, 17),
                  kSceneUpdateSchema);
  expect_conforms(
      rrt_trees_scene({{TeamColor::Yellow, 0, 0, {{0, 0}, {0.1, 0}}, {{0, 1}, {0, 9}}}}, 17),
      kSceneUpdateSchema);
  expect_conforms(
      triangulation_scene({{TeamColor::Yellow, {{0, 0}, {1, 0}, {0, 1}}, {{0, 1, 2}}, 0}}, 17),
      kSceneUpdateSchema);
  expect_conforms(log_message(LogLevel::Info, "coach.yellow", "robot 1: assistant -> main", 17),
                  kLogSchema);
}

TEST(MatchMessages, EveryKindConformsToItsSchema) {
  RefereeCommand referee;
  referee.foul = Foul::FreeBall;
  referee.quadrant = Quadrant::Q2;
  const json r = json::parse(referee_message(12, referee));
  expect_conforms(r, json::parse(json_schema(kRefereeSchema)), "referee");
  EXPECT_EQ(r["foul"], "FREE_BALL");
  EXPECT_EQ(r["quadrant"], 2);

  TickTrace trace;
  trace.frame_number = 12;
  trace.total_ns = 12'500'000;
  RobotTrace robot;
  robot.robot_id = 1;
  robot.role = Role::Main;
  robot.nodes = {{0, bt::Status::Running, 1000}};
  robot.tree_ns = 2'000'000;
  trace.robots = {robot};
  trace.switches = {{1, Role::Assistant, Role::Main, "closer to the ball", {}}};
  expect_conforms(team_roles_message(trace), kTeamRolesSchema);
  expect_conforms(robot_behaviour_message(12, robot, nullptr), kRobotBehaviourSchema);
  const json timing = json::parse(tick_timing_message(trace, 10'000'000));
  expect_conforms(timing, json::parse(json_schema(kTickTimingSchema)), "timing");
  EXPECT_DOUBLE_EQ(timing["total_ms"].get<double>(), 12.5);
  EXPECT_TRUE(timing["over_budget"].get<bool>());
  EXPECT_DOUBLE_EQ(timing["robots"][0]["tree_ms"].get<double>(), 2.0);
}

}  // namespace
}  // namespace vsss::mcap

namespace vsss::mcap {
namespace {

TEST(JsonText, WritesWhatNlohmannReadsBack) {
  JsonText j;
  j.begin_object()
      .field("s", "a \"quoted\" \\ line\n\x01")
      .field("d", 0.1)
      .field("n", std::numeric_limits<double>::quiet_NaN())
      .field("i", -3)
      .field("u", std::uint64_t{18446744073709551615u})
      .field("b", true)
      .key("a")
      .begin_array()
      .value(1)
      .begin_object()
      .end_object()
      .end_array()
      .end_object();
  const json r = json::parse(j.text());
  EXPECT_EQ(r["s"], "a \"quoted\" \\ line\n\x01");
  EXPECT_EQ(r["d"].get<double>(), 0.1);
  EXPECT_TRUE(r["n"].is_null());
  EXPECT_EQ(r["i"], -3);
  EXPECT_EQ(r["u"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(r["a"].size(), 2u);
  EXPECT_NE(j.text().find("\"d\":0.1,"), std::string::npos);
}

// JsonText writes the doubles the messages hold (rounded to at most six decimals) by a fast path
// of its own: its text must be std::to_chars's, byte for byte, and read back the same double.
TEST(JsonText, FastDoublesAreToCharsText) {
  std::mt19937_64 rng(7);
  std::vector<double> values{0.001,   -0.001,  0.0015,       0.005,    0.01,   0.1,      0.5,
                             1.0,     -1.0,    1.5,          2.0,      10.0,   100.0,    1000.0,
                             10000.0, 12000.0, 99999.999999, 0.000999, 0.0001, 100000.0, 1e-7,
                             123.456, 0.075,   0.0375,       0.999999};
  std::uniform_real_distribution<double> magnitude(-4.0, 5.5);
  for (int i = 0; i < 200000; ++i) {
    const double v = std::pow(10.0, magnitude(rng)) * (rng() % 2 ? 1.0 : -1.0);
    const double step = std::pow(10.0, -static_cast<int>(rng() % 8));  // 1 .. 1e-7
    values.push_back(v);
    values.push_back(std::round(v / step) * step);  // as the messages round
    values.push_back(std::round(v / step) / (1.0 / step));
  }
  for (const double v : values) {
    JsonText j;
    j.value(v);
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    ASSERT_EQ(j.text(), std::string(buf, r.ptr)) << v;
  }
}

}  // namespace
}  // namespace vsss::mcap

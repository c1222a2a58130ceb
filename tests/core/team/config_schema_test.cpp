// strategy.json's schema (core/team/config_schema.h): every key the shipped file writes is in it
// and every key of it is in the shipped file; defaults and shipped values are valid; and the
// nonsense a user can write (a zero wheel, a 10 m obstacle, an iteration cap beyond int, three
// goalkeepers) is refused with the key, the valid range and the value named.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <string>

#include "core/config_error.h"
#include "core/team/config_schema.h"
#include "core/team/team_config.h"
#include "tests/support/config_overrides.h"

namespace vsss {
namespace {

using test::config_error_of;
using test::shipped_config_files;

TEST(ConfigSchema, EveryKeyIsInTheShippedFileAndValid) {
  const ConfigFiles files = shipped_config_files();
  const StrategyValues values = strategy_values(files.at(kStrategyFile), "config");
  const StrategyValues defaults;
  int keys = 0;
  for (const ConfigKey& k : config_schema()) {
    if (k.obsolete) continue;
    ++keys;
    // The shipped file writes every key out, so each one is found in its section.
    const std::string quoted = fmt::format("\"{}\"", k.key);
    EXPECT_NE(files.at(kStrategyFile).find(quoted), std::string::npos) << k.path();
    EXPECT_EQ(k.check(k.get(values)), "") << k.path();
    if (k.type != ConfigKey::Type::FileName) {
      EXPECT_EQ(k.check(k.get(defaults)), "") << k.path();
    }
    EXPECT_FALSE(k.meaning.empty()) << k.path();
  }
  EXPECT_GE(keys, 60);
}

TEST(ConfigSchema, EveryKeyOfTheShippedFileIsInTheSchema) {
  // An extra key in any section is refused (below), so the shipped file loading proves it; this
  // checks the other way too: a key of the schema the loader would not set is caught here.
  StrategyValues v;
  for (const ConfigKey& k : config_schema()) {
    ASSERT_TRUE(k.get && k.set) << k.path();
    const ConfigValue before = k.get(v);
    k.set(v, before);
    EXPECT_EQ(k.get(v), before) << k.path();
  }
  EXPECT_EQ(config_error_of({}), "");
}

TEST(ConfigSchema, NonsenseIsRefusedWithKeyRangeAndValue) {
  const std::string e = config_error_of({
      "control.wheel_radius_m=0",
      "planning.max_iterations=4294967297",
      "behaviour.obstacle_radius_m=10",
      "behaviour.robot_clearance_m=-0.04",
      "control.heading_gain=-8",
      "behaviour.stuck_driving_share=2",
      "coach.cruise_speed_mps=0",
      "control.align_tolerance_rad=7",
  });
  for (const char* expected : {
           "test/strategy.json: control.wheel_radius_m must be a number > 0 and <= 0.1 m (is 0)",
           "planning.max_iterations must be an integer from 1 to 1000000 (is 4294967297)",
           "behaviour.obstacle_radius_m must be a number from 0 to 0.2 m (is 10)",
           "behaviour.robot_clearance_m must be a number from 0 to 0.2 m (is -0.04)",
           "control.heading_gain must be a number > 0 and <= 100 1/s (is -8)",
           "behaviour.stuck_driving_share must be a number from 0 to 1 (is 2)",
           "coach.cruise_speed_mps must be a number > 0 and <= 5 m/s (is 0)",
           "control.align_tolerance_rad must be a number > 0 and <= 3.14159",
       })
    EXPECT_NE(e.find(expected), std::string::npos) << expected << "\nin:\n" << e;
  // A whole number beyond 64 bits saturates and is refused; it never wraps round to a valid one.
  EXPECT_NE(config_error_of({"planning.max_iterations=18446744073709551615"})
                .find("(is 9223372036854775807)"),
            std::string::npos);
  EXPECT_NE(config_error_of({"planning.max_iterations=400.5"}).find("expected an integer"),
            std::string::npos);
}

TEST(ConfigSchema, FormationsATeamCannotField) {
  const char* rule = "must be a list of 1 to 3 roles";
  EXPECT_NE(
      config_error_of({R"(coach.formation=["goalkeeper","goalkeeper","goalkeeper"])"}).find(rule),
      std::string::npos);
  EXPECT_NE(config_error_of({R"(coach.formation=["goalkeeper","main","assistant","main","main"])"})
                .find(rule),
            std::string::npos);
  EXPECT_NE(config_error_of({R"(coach.formation=[])"}).find(rule), std::string::npos);
  EXPECT_NE(
      config_error_of({R"(coach.formation=["goalie","main"])"}).find("unknown role \"goalie\""),
      std::string::npos);
  EXPECT_NE(config_error_of({R"(coach.formation="main")"}).find("expected a list of role names"),
            std::string::npos);
  EXPECT_EQ(config_error_of({R"(coach.formation=["main","main","main"])"}), "");
  EXPECT_EQ(config_error_of({R"(coach.formation=["goalkeeper","main"])"}), "");
}

TEST(ConfigSchema, UnknownKeysAndSectionsNameTheNearest) {
  const std::string e = config_error_of({"control.wheel_radius=0.02", "behavior.recovery_s=0.5"});
  EXPECT_NE(e.find("unknown key \"control.wheel_radius\" (did you mean wheel_radius_m"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("unknown section \"behavior\" (did you mean behaviour"), std::string::npos) << e;
  EXPECT_NE(config_error_of({"planning.algorithm=\"PRM\""})
                .find("planning.algorithm must be one of \"RRT\", \"RRTConnect\" (is \"PRM\")"),
            std::string::npos);
  EXPECT_NE(
      config_error_of({"planning.shortcut=1"}).find("planning.shortcut must be true or false"),
      std::string::npos);
}

TEST(ConfigSchema, FileNamesStayInTheConfigurationDirectory) {
  for (const char* name : {"\"../../etc/passwd\"", "\"/etc/passwd\"", "\"\""}) {
    const std::string e = config_error_of({std::string("trees.main=") + name});
    EXPECT_NE(e.find("trees.main must be a file name in the configuration directory"),
              std::string::npos)
        << name << ": " << e;
  }
}

TEST(ConfigSchema, ANumberTooLargeForADoubleNamesItsKey) {
  ConfigFiles files = shipped_config_files();
  std::string& text = files.at(kStrategyFile);
  const auto at = text.find("\"switch_margin_s\": 0.25");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("\"switch_margin_s\": 0.25").size(), "\"switch_margin_s\": 1e999");
  try {
    team_config_from_files(files, "test");
    FAIL() << "1e999 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test/strategy.json: coach.switch_margin_s: "),
              std::string::npos)
        << e.what();
  }
}

TEST(ConfigSchema, TheReferenceListsEveryKeyWithItsRange) {
  const StrategyValues v = strategy_values(shipped_config_files().at(kStrategyFile), "config");
  const std::string md = config_reference(v, true);
  EXPECT_NE(md.find("## `control`"), std::string::npos);
  EXPECT_NE(md.find("| `wheel_radius_m` | `0.02` | `0.02` | a number > 0 and <= 0.1 m |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `max_iterations` | `1500` | `400` |"), std::string::npos);
  EXPECT_EQ(md.find("velocity_smoothing"), std::string::npos);  // obsolete: not documented
  const std::string text = config_reference(v, false);
  EXPECT_NE(text.find("planning.max_iterations = 400 (default 1500): an integer from 1 to 1000000"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace vsss

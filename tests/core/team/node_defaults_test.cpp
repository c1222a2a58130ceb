// strategy.json's "nodes" section: every leaf and parameter named there must exist; a misspelt
// one is an error naming the file, the key and the nearest valid names (it used to be ignored,
// so the leaf silently kept its other value).
#include <gtest/gtest.h>

#include <string>

#include "core/config_error.h"
#include "core/team/team_config.h"

namespace vsss {
namespace {

std::string error_of(const std::string& assignment) {
  ConfigFiles files = load_team_config("config").files;
  apply_override(files, assignment);
  try {
    team_config_from_files(files, "test", {}, ObsoleteNodeKeys::Refused);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(NodeDefaults, TheShippedOnesAllExist) {
  EXPECT_EQ(error_of("nodes.GoalSpin.spin_radps=25"), "");
}

TEST(NodeDefaults, AnUnknownLeafIsNamedWithTheNearestOnes) {
  const std::string e = error_of("nodes.GoalSpn.spin_radps=25");
  EXPECT_NE(e.find("strategy.json: nodes.GoalSpn: unknown leaf"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean GoalSpin"), std::string::npos) << e;
}

// A configuration recorded in a log may hold parameters removed since: it still loads.
TEST(NodeDefaults, ARecordedConfigurationMayHoldRemovedParameters) {
  ConfigFiles files = load_team_config("config").files;
  apply_override(files, "nodes.GoalCatch.round_distance_m=0.1");  // a parameter of release 1.0
  EXPECT_NO_THROW(team_config_from_files(files, "a log"));
  EXPECT_THROW(team_config_from_files(files, "a directory", {}, ObsoleteNodeKeys::Refused),
               ConfigError);
}

TEST(NodeDefaults, AnUnknownParameterIsNamedWithItsLeafsNearestOnes) {
  const std::string e = error_of("nodes.SpinPrincipal.spin_distanc_m=0.1");
  EXPECT_NE(e.find("nodes.SpinPrincipal.spin_distanc_m: unknown parameter of SpinPrincipal"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("did you mean spin_distance_m"), std::string::npos) << e;
}

}  // namespace
}  // namespace vsss

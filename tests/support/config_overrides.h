// The shipped configuration's files, and the error a set of `section.key=value` overrides of its
// strategy.json gives (empty when it loads): for the tests of the configuration's checks.
#pragma once
#include <string>
#include <vector>

#include "core/config_error.h"
#include "core/team/team_config.h"

namespace vsss::test {

inline ConfigFiles shipped_config_files() {
  return load_team_config("config").files;
}

// Loads the shipped files with `assignments` applied, under the origin "test".
inline std::string config_error_of(const std::vector<std::string>& assignments) {
  ConfigFiles files = shipped_config_files();
  for (const std::string& a : assignments) apply_override(files, a);
  try {
    team_config_from_files(files, "test");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vsss::test

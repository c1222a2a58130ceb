// Fuzz target: a strategy.json text through team_config_from_files, the loader `vsss` uses for a
// configuration directory (load_team_config reads the files and calls it, refusing obsolete leaf
// keys) and for the copy a match log keeps: the JSON syntax, every section of the schema
// (core/team/config_schema.h), "placement", "nodes" and the files it names. Bad input is a
// ConfigError; anything else escaping is a finding.
//
// The files it may name are small stand-ins under the shipped names, so each input costs
// microseconds, not the milliseconds of the shipped trees and triangulations (which the
// tree_xml and positioning_file targets fuzz on their own): every tree name is the shipped
// assistant tree, every positioning name a four-sample file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config_error.h"
#include "core/team/team_config.h"
#include "fuzz/shipped_config.h"

namespace {

vsss::ConfigFiles companion_files() {
  const std::string tree = vsss::fuzz::shipped_config_text("trees/assistant.xml");
  const std::string samples =
      "# four samples: a triangulation of two triangles\n"
      "-0.5 -0.4  -0.6 -0.1  0\n"
      " 0.5 -0.4   0.1 -0.1  30\n"
      " 0.5  0.4   0.1  0.1  -30\n"
      "-0.5  0.4  -0.6  0.1  0\n";
  vsss::ConfigFiles files;
  for (const char* name : {"trees/goalkeeper.xml", "trees/main.xml", "trees/assistant.xml"})
    files[name] = tree;
  for (const char* name : {"positioning/assistant.txt", "positioning/main_wait.txt"})
    files[name] = samples;
  return files;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vsss::ConfigFiles companions = companion_files();
  vsss::ConfigFiles files = companions;
  files[vsss::kStrategyFile].assign(reinterpret_cast<const char*>(data), size);
  try {
    vsss::team_config_from_files(files, "fuzz", {}, vsss::ObsoleteNodeKeys::Refused);
  } catch (const vsss::ConfigError&) {
  }
  return 0;
}

// Fuzz target: a behaviour-tree file's text (BehaviorTree.CPP v4 XML) through the loader with the
// strategy's vocabulary, the two ways the program loads one: as the team configuration does
// (factory.load_text with the shipped strategy.json's leaf defaults, every parameter required,
// core/team/team_config.cpp) and as `vsss tree validate` does without a configuration (no
// defaults, none required, cli/tree_command.cpp). The loader reports bad input in
// LoadResult::errors and never throws: any exception is a finding. An accepted tree is printed
// as `vsss tree show` prints it (text and DOT).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/behaviours/behaviours.h"
#include "core/bt/tree_printer.h"
#include "core/team/team_config.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/shipped_config.h"

namespace {

void check(const vsss::bt::LoadResult& r) {
  vsss::fuzz::require(r.ok() == (r.tree != nullptr),
                      "a tree is given exactly when there is no error");
  if (!r.ok()) {
    vsss::fuzz::require(!r.error_text().empty(), "a refused tree says why");
    return;
  }
  vsss::fuzz::require(!r.tree->nodes.empty(), "an accepted tree has a root");
  vsss::bt::to_text(*r.tree);
  vsss::bt::to_dot(*r.tree);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto factory = vsss::make_strategy_factory();
  static const vsss::bt::ParamDefaults defaults =
      vsss::node_defaults(vsss::fuzz::shipped_config_text("strategy.json"), "strategy.json");
  const std::string xml(reinterpret_cast<const char*>(data), size);
  check(factory.load_text(xml, "fuzz/tree.xml", defaults));
  check(factory.load_text(xml, "fuzz/tree.xml", {}, false));
  return 0;
}

// The `vsss` command: wires the modules together.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{"vsss: the VSSS strategy workbench (simulate, record, replay, report, play live)"};
  app.set_version_flag("--version", [] {
    return fmt::format("vsss {} (commit {})", vsss::software_version(), vsss::software_commit());
  });
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}

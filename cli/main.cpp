// The `vsss` command: wires the modules together.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{"vsss: the VSSS strategy workbench (simulate, record, replay, report, play live)"};
  app.set_version_flag("--version", [] {
    return fmt::format("vsss {} (commit {})", vsss::software_version(), vsss::software_commit());
  });
  app.require_subcommand(1);
  vsss::cli::Runner run;
  vsss::cli::add_tree_command(app, run);
  vsss::cli::add_config_command(app, run);
  vsss::cli::add_bench_command(app, run);
  vsss::cli::add_simulate_command(app, run);
  vsss::cli::add_physics_command(app, run);
  CLI::App& replay = vsss::cli::add_replay_command(app, run);
  CLI::App& batch = vsss::cli::add_batch_command(app, run);
  vsss::cli::add_drawing_commands(app, replay, batch, run, argc, argv);
  vsss::cli::add_export_command(app, run);
  vsss::cli::add_live_command(app, run);
  vsss::cli::add_view_command(app, run);
  return vsss::cli::run_app(app, run, argc, argv);
}

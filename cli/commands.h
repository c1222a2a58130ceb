// The subcommands of `vsss`, one file each; each adds itself to the CLI11 app and sets `run`
// to the function that carries it out (its return value is the exit code).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace vsss::cli {

using Runner = std::function<int()>;

void add_tree_command(CLI::App& app, Runner& run);
void add_bench_command(CLI::App& app, Runner& run);
void add_simulate_command(CLI::App& app, Runner& run);
// Adds `info`, `inspect`, ... to `vsss replay`; returns that subcommand for others to extend.
CLI::App& add_replay_command(CLI::App& app, Runner& run);
// cli/report_command.cpp: `vsss report`.
void add_report_command(CLI::App& app, Runner& run);
// cli/render_command.cpp: `vsss replay render` and `vsss replay video`.
void add_render_commands(CLI::App& replay, Runner& run);
// cli/live_command.cpp: `vsss live`.
void add_live_command(CLI::App& app, Runner& run);

}  // namespace vsss::cli

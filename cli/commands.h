// The subcommands of `vsss`, one file each; each adds itself to the CLI11 app and sets `run`
// to the function that carries it out (its return value is the exit code).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace vsss::cli {

using Runner = std::function<int()>;

void add_tree_command(CLI::App& app, Runner& run);
// cli/config_command.cpp: `vsss config keys|check`.
void add_config_command(CLI::App& app, Runner& run);
void add_bench_command(CLI::App& app, Runner& run);
void add_simulate_command(CLI::App& app, Runner& run);
// cli/physics_command.cpp: `vsss physics compare`.
void add_physics_command(CLI::App& app, Runner& run);
// Adds `info`, `inspect`, ... to `vsss replay`; returns that subcommand for others to extend.
CLI::App& add_replay_command(CLI::App& app, Runner& run);
// cli/report_command.cpp: `report` (in vsss-report).
void add_report_command(CLI::App& app, Runner& run);
// cli/render_command.cpp: `replay render` (in vsss-report).
void add_render_command(CLI::App& replay, Runner& run);
// cli/video_command.cpp: `replay video` (in vsss-video).
void add_video_command(CLI::App& replay, Runner& run);
// vsss figure (vsss-report).
void add_figure_command(CLI::App& app, Runner& run);
// cli/drawing_commands.cpp: `vsss report`, `vsss replay render|video`, `vsss batch merge`,
// handed over to vsss-report with the command line `argv`.
void add_drawing_commands(CLI::App& app, CLI::App& replay, CLI::App& batch, Runner& run, int argc,
                          char** argv);
// cli/run_app.cpp: parses the command line and runs the chosen command; its exit code (2 for a
// command's error, which is printed).
int run_app(CLI::App& app, Runner& run, int argc, char** argv);
// cli/batch_command.cpp: `vsss batch plan|run|status|slurm`; returns `batch` for `merge`.
CLI::App& add_batch_command(CLI::App& app, Runner& run);
// cli/batch_merge_command.cpp: `batch merge` (in vsss-report).
void add_batch_merge_command(CLI::App& batch, Runner& run);
// cli/export_command.cpp: `vsss export LOG --mcap OUT.mcap`.
void add_export_command(CLI::App& app, Runner& run);
// cli/live_command.cpp: `vsss live`.
void add_live_command(CLI::App& app, Runner& run);
// cli/view_command.cpp: `vsss view LOG`.
void add_view_command(CLI::App& app, Runner& run);

}  // namespace vsss::cli

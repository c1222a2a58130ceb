// `vsss-report`: the commands that draw (`report`, `figure`, `replay render`, `batch merge`), in a
// program of their own because cairo and Graphviz bring some 30 shared libraries that the other
// commands do not need; `replay video` is in vsss-video (cli/video_main.cpp), which alone loads
// OpenCV's 240-odd. `vsss` hands these commands over to this program (cli/drawing_commands.cpp),
// so users only ever type `vsss`.
#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  // Named vsss: its usage lines are the ones users type.
  CLI::App app{"vsss-report: the drawing commands of vsss (run them as `vsss report ...`)", "vsss"};
  app.require_subcommand(1);
  vsss::cli::Runner run;
  vsss::cli::add_report_command(app, run);
  vsss::cli::add_figure_command(app, run);
  CLI::App* replay = app.add_subcommand("replay", "Draw from a match log");
  replay->require_subcommand(1);
  vsss::cli::add_render_command(*replay, run);
  CLI::App* batch = app.add_subcommand("batch", "Many matches as one experiment");
  batch->require_subcommand(1);
  vsss::cli::add_batch_merge_command(*batch, run);
  return vsss::cli::run_app(app, run, argc, argv);
}

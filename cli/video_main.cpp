// `vsss-video`: `vsss replay video`, in a program of its own because OpenCV's video I/O brings
// about 240 shared libraries, which the dynamic loader takes about 0.25 s to map on every start:
// the other drawing commands (vsss-report) and the rest (vsss) would pay that for nothing.
// `vsss` hands the command over to this program (cli/drawing_commands.cpp).
#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  // Named vsss: its usage lines are the ones users type.
  CLI::App app{"vsss-video: the video command of vsss (run it as `vsss replay video ...`)", "vsss"};
  app.require_subcommand(1);
  vsss::cli::Runner run;
  CLI::App* replay = app.add_subcommand("replay", "Draw from a match log");
  replay->require_subcommand(1);
  vsss::cli::add_video_command(*replay, run);
  return vsss::cli::run_app(app, run, argc, argv);
}

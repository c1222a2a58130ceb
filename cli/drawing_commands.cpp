// `vsss report`, `vsss figure`, `vsss replay render` and `vsss batch merge` run in vsss-report, the
// program beside this one that links cairo and Graphviz, and `vsss replay video` in vsss-video,
// which links OpenCV (cli/report_main.cpp and cli/video_main.cpp say why). Here they are listed for
// --help and handed over with the command line as it was typed.
#include <fmt/core.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace vsss::cli {

namespace {

int hand_over(const char* program_name, int argc, char** argv) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    fmt::print(stderr, "vsss: cannot find this program's own path: {}\n", ec.message());
    return 2;
  }
  const std::string program = (self.parent_path() / program_name).string();
  std::vector<char*> args(argv, argv + argc);
  args[0] = const_cast<char*>(program.c_str());
  args.push_back(nullptr);
  ::execv(program.c_str(), args.data());
  fmt::print(stderr, "vsss: cannot run {}: {}\n", program, std::strerror(errno));
  return 2;
}

void add(CLI::App& parent, const char* name, const char* what, Runner& run, int argc, char** argv,
         const char* program = "vsss-report") {
  CLI::App* c = parent.add_subcommand(name, what);
  // Everything after the name goes to the program, which checks it and answers --help.
  c->prefix_command();
  c->set_help_flag();
  c->callback([&run, argc, argv, program] {
    run = [argc, argv, program] { return hand_over(program, argc, argv); };
  });
}

}  // namespace

void add_drawing_commands(CLI::App& app, CLI::App& replay, CLI::App& batch, Runner& run, int argc,
                          char** argv) {
  add(app, "report", "A match's report: CSV tables, PNG figures and index.html (docs/reports.md)",
      run, argc, argv);
  add(app, "figure",
      "A figure for a paper: the field, a robot's tree or a role timeline as PDF, SVG or PNG "
      "(docs/figures.md)",
      run, argc, argv);
  add(replay, "render",
      "One frame as a PNG, SVG or PDF: the field with RRT trees and paths, or a robot's tree", run,
      argc, argv);
  add(replay, "video", "The match as an MJPEG AVI with the field overlays", run, argc, argv,
      "vsss-video");
  add(batch, "merge",
      "One report over a batch's matches: results with intervals, figures, significance (CSV, "
      "PNG, index.html)",
      run, argc, argv);
}

}  // namespace vsss::cli

#include <fmt/core.h>

#include <exception>

#include "cli/commands.h"

namespace vsss::cli {

int run_app(CLI::App& app, Runner& run, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and succeed; every bad command line exits 2, as bad input
    // anywhere else does (CLI11's own codes, 105 and the like, are not what scripts check).
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run ? run() : 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vsss: {}\n", e.what());
    return 2;
  }
}

}  // namespace vsss::cli

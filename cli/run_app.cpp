#include <fmt/core.h>

#include <exception>

#include "cli/commands.h"

namespace vsss::cli {

int run_app(CLI::App& app, Runner& run, int argc, char** argv) {
  CLI11_PARSE(app, argc, argv);
  try {
    return run ? run() : 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vsss: {}\n", e.what());
    return 2;
  }
}

}  // namespace vsss::cli

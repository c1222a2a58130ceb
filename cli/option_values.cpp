#include "cli/option_values.h"

#include <stdexcept>

namespace vsss::cli {

TeamColor parse_team_color(const std::string& value, const std::string& option) {
  if (const auto c = team_color_from_string(value)) return *c;
  throw std::runtime_error(option + ": expected yellow or blue, got '" + value + "'");
}

TeamKind parse_team_kind(const std::string& value, const std::string& option) {
  const auto kind = TeamKind::parse(value);
  for (const TeamKind::Entry& e : TeamKind::registry())
    if (kind && e.id == kind->id() && e.simulated) return *kind;
  throw std::runtime_error(option + ": expected " + TeamKind::names() + ", got '" + value + "'");
}

CLI::Option* add_force_flag(CLI::App& cmd, bool& force, const std::string& replaced) {
  return cmd.add_flag("--force", force,
                      "Replace " + replaced +
                          " (only ever a regular file: a directory, device, FIFO or symbolic "
                          "link is refused even so)");
}

}  // namespace vsss::cli

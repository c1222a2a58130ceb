#include "cli/option_values.h"

#include <fmt/core.h>

#include <cmath>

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

CLI::Validator finite_in(double lo, double hi, const std::string& unit) {
  const std::string range =
      fmt::format("a finite number in [{:g}, {:g}]{}", lo, hi, unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || used == 0 || !std::isfinite(v) || v < lo || v > hi)
          return "'" + text + "' is not " + range;
        return "";
      },
      range);
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        bool fits = digits;
        if (digits) {
          try {
            std::stoull(text);
          } catch (const std::exception&) {
            fits = false;
          }
        }
        return fits ? "" : "'" + text + "' is not a whole number from 0 to 18446744073709551615";
      },
      "a whole number from 0 to 2^64-1");
}

CLI::Validator whole_number_in(std::int64_t lo, std::int64_t hi) {
  const std::string range =
      "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::size_t first = !text.empty() && text[0] == '-' && lo < 0 ? 1 : 0;
        const bool digits =
            text.size() > first && text.find_first_not_of("0123456789", first) == std::string::npos;
        if (digits) {
          try {
            const long long v = std::stoll(text);
            if (v >= lo && v <= hi) return "";
          } catch (const std::exception&) {  // out of long long's range: refused below
          }
        }
        return "'" + text + "' is not " + range;
      },
      range);
}

CLI::Option* add_force_flag(CLI::App& cmd, bool& force, const std::string& replaced) {
  return cmd.add_flag("--force", force,
                      "Replace " + replaced +
                          " (only ever a regular file: a directory, device, FIFO or symbolic "
                          "link is refused even so)");
}

}  // namespace vsss::cli

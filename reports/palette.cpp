#include "reports/palette.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace vsss::reports {

Rgb team_colour(TeamColor team) {
  switch (team) {
    case TeamColor::Yellow: return {255, 214, 10};
    case TeamColor::Blue: return {60, 150, 255};
    case TeamColor::None: break;
  }
  return {200, 200, 200};
}

Rgb team_colour_on_white(TeamColor team) {
  switch (team) {
    case TeamColor::Yellow: return {204, 153, 0};
    case TeamColor::Blue: return {0, 90, 200};
    case TeamColor::None: break;
  }
  return {120, 120, 120};
}

Rgb role_colour(Role role) {
  switch (role) {
    case Role::Goalkeeper: return palette::kGreen;
    case Role::Main: return palette::kVermillion;
    case Role::Assistant: return palette::kSkyBlue;
  }
  return palette::kFoul;
}

Rgb mix(Rgb a, Rgb b, double t) {
  const auto c = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (static_cast<double>(y) - x) * t));
  };
  return {c(a.r, b.r), c(a.g, b.g), c(a.b, b.b)};
}

Rgb sequential_colour(double t) {
  // Viridis sampled at nine evenly spaced points, linearly interpolated.
  static constexpr std::array<Rgb, 9> kStops{{{68, 1, 84},
                                              {71, 44, 122},
                                              {59, 81, 139},
                                              {44, 113, 142},
                                              {33, 144, 141},
                                              {39, 173, 129},
                                              {92, 200, 99},
                                              {170, 220, 50},
                                              {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double s = t * (kStops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(s), kStops.size() - 2);
  return mix(kStops[i], kStops[i + 1], s - static_cast<double>(i));
}

std::string hex(Rgb c) {
  return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b);
}

}  // namespace vsss::reports

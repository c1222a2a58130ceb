// Fuzz target: a positioning sample file's text (docs/positioning-format.md) through
// DelaunayPositioning::parse, as the team configuration loads config/positioning/*.txt (the
// samples parsed, checked and triangulated), then queried as the assistant queries it, at ball
// positions on and off the field. Bad input is a ConfigError (the documented clear error);
// anything else escaping is a finding, and so is a non-finite pose for a finite ball.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config_error.h"
#include "core/positioning/positioning.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vsss::DelaunayPositioning positioning =
        vsss::DelaunayPositioning::parse(text, "fuzz/positioning.txt");
    // The centre, a corner, a goal mouth, far outside, and each sample's own ball position
    // (where the answer is the sample's pose, bit for bit).
    const vsss::Vec2 balls_m[] = {{0.0, 0.0}, {0.7, 0.6}, {-0.8, 0.1}, {5.0, -5.0}};
    for (const vsss::Vec2 ball_m : balls_m) {
      const vsss::Pose p = positioning.query(ball_m);
      vsss::fuzz::require(std::isfinite(p.position_m.x) && std::isfinite(p.position_m.y) &&
                              std::isfinite(p.heading_rad),
                          "a finite ball gives a finite pose");
    }
    for (const vsss::PositioningSample& s : positioning.samples()) {
      const vsss::Pose p = positioning.query(s.ball_m);
      vsss::fuzz::require(p.position_m == s.robot.position_m,
                          "at a sample's ball position the answer is the sample's robot position");
    }
    positioning.triangles();
  } catch (const vsss::ConfigError&) {
  }
  return 0;
}

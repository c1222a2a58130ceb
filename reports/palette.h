// The colours of every figure, chosen once so that a team, a role or a status looks the same in
// the field frames, the charts and the tree figures. Roles and chart series use the Okabe-Ito
// palette, which stays distinguishable with the common colour-vision deficiencies.
#pragma once
#include <string>

#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "reports/canvas.h"

namespace vsss::reports {

namespace palette {

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kText{30, 30, 30};
inline constexpr Rgb kGrid{225, 225, 225};
inline constexpr Rgb kAxis{90, 90, 90};

// The field: dark as the league's black floor, with white lines.
inline constexpr Rgb kFieldFloor{28, 36, 32};
inline constexpr Rgb kFieldLine{235, 235, 235};
inline constexpr Rgb kFieldSurround{60, 66, 62};
inline constexpr Rgb kBall{255, 140, 0};

// Okabe-Ito.
inline constexpr Rgb kOrange{230, 159, 0};
inline constexpr Rgb kSkyBlue{86, 180, 233};
inline constexpr Rgb kGreen{0, 158, 115};
inline constexpr Rgb kYellow{240, 228, 66};
inline constexpr Rgb kBlue{0, 114, 178};
inline constexpr Rgb kVermillion{213, 94, 0};
inline constexpr Rgb kPurple{204, 121, 167};

// Markers of the timeline and the histogram.
inline constexpr Rgb kBudget{200, 0, 0};
inline constexpr Rgb kFoul{120, 120, 120};

}  // namespace palette

// A team's colour: on the dark field (robots, paths) and on white (charts, where a bright
// yellow would not read).
Rgb team_colour(TeamColor team);
Rgb team_colour_on_white(TeamColor team);
Rgb role_colour(Role role);
// Blends two colours: t = 0 gives a, 1 gives b.
Rgb mix(Rgb a, Rgb b, double t);
// A perceptually ordered map (viridis) for t in [0, 1]; clamped outside.
Rgb sequential_colour(double t);
// A "#rrggbb" text, for Graphviz and HTML.
std::string hex(Rgb c);

}  // namespace vsss::reports

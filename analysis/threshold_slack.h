// Measured values are compared with configured thresholds (distances, durations, fractions): one
// exactly at a threshold, give or take the rounding of the arithmetic that produced it, counts as
// at it, whichever side the rounding fell.
#pragma once

namespace vsss::analysis {

inline constexpr double kThresholdSlack = 1e-9;

}  // namespace vsss::analysis

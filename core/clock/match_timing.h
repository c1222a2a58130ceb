// The two times every part of the workbench agrees on, defined once (docs/architecture.md,
// "Budget"; docs/vsss-rules.md): the camera's rate, and the budget of one team tick, which is
// what a 60 Hz camera frame leaves after the vision processing.
#pragma once
#include <cstdint>

#include "core/clock/clock.h"

namespace vsss {

inline constexpr double kCameraRateHz = 60.0;
inline constexpr double kCameraPeriodS = 1.0 / kCameraRateHz;

inline constexpr std::int64_t kTickBudgetNs = 10'000'000;
inline constexpr double kTickBudgetMs = ns_to_ms(kTickBudgetNs);
inline constexpr double kTickBudgetUs = static_cast<double>(kTickBudgetNs) / 1e3;

}  // namespace vsss

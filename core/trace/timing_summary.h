// Median, p90, p99 and max of a set of durations: the figures every timing-budget audit quotes.
#pragma once
#include <cstddef>
#include <vector>

namespace vsss {

struct TimingSummary {
  std::size_t count = 0;
  double median = 0, p90 = 0, p99 = 0, max = 0, mean = 0;
};

// Nearest-rank percentiles over `values` (any unit; the result is in the same unit).
TimingSummary summarise(std::vector<double> values);

}  // namespace vsss

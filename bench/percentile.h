// The q-quantile (0 to 1) of the samples a benchmark measured by hand, reported as a counter; the
// nearest rank below, as Google Benchmark's own aggregates do not give percentiles.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace vsss::bench {

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace vsss::bench

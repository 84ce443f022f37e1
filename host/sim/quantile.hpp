#pragma once
/// The q-quantile of a sample (nearest rank): the run's cycle and step times.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace rtplan::sim {

/// The q-quantile (0: min, 0.5: median, 1: max) of `v`, nearest rank; 0 for an empty `v`.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace rtplan::sim

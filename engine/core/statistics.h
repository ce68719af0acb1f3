// The statistics the programs report: percentiles of timings (nearest rank).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace facestyler {

// The value at fraction p (0 = the least, 1 = the largest); 0 for no values.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(std::lround(std::clamp(p, 0.0, 1.0) * double(v.size() - 1))));
  return v[i];
}

inline double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

}  // namespace facestyler

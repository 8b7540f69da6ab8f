#include "solver/drivers/measures.h"

#include <algorithm>
#include <cmath>

namespace psm::solver {

FieldDifference component_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     int component) {
  double max_b = 0.0, max_d = 0.0, sum2 = 0.0;
  const size_t n = b.size() / 2;
  for (size_t i = 0; i < n; ++i) {
    const double d = a[2 * i + component] - b[2 * i + component];
    max_b = std::max(max_b, std::abs(b[2 * i + component]));
    max_d = std::max(max_d, std::abs(d));
    sum2 += d * d;
  }
  FieldDifference f;
  if (max_b > 0.0) {
    f.max_relative = max_d / max_b;
    f.rms_relative = std::sqrt(sum2 / static_cast<double>(n)) / max_b;
  }
  return f;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double max_b = 0.0, max_d = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    max_b = std::max(max_b, std::abs(b[i]));
    max_d = std::max(max_d, std::abs(a[i] - b[i]));
  }
  return max_b > 0.0 ? max_d / max_b : max_d;
}

} // namespace psm::solver

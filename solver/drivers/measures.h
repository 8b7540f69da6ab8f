#pragma once
// Differences of two displacement fields (outputs.cst_comparison; the apparent moduli are
// common/measure's, both solvers measure with them).
#include <vector>

namespace psm::solver {

struct FieldDifference {
  double max_relative = 0.0; ///< max |a - b| / max |b| over the component
  double rms_relative = 0.0; ///< rms(a - b) / max |b|
};
/// Difference of one component (0 = x, 1 = y) of two interleaved fields, relative to max |b|.
FieldDifference component_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     int component);
/// max |a - b| / max |b| over all dofs.
double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b);

} // namespace psm::solver

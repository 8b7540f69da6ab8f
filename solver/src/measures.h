#pragma once
// Quantities measured on a displacement field, as the catalogue defines them (cases.md).
#include <vector>

#include "common/case/case_spec.h"
#include "common/mesh/mesh.h"

namespace psm::spring {

struct ApparentModuli {
  double e2 = 0.0, nu2 = 0.0;              ///< measured
  double e2_exact = 0.0, nu2_exact = 0.0;  ///< Eq. 17
  double e2_error = 0.0, nu2_error = 0.0;  ///< |sim - exact| / exact
};

/// cases.md §2: E2 = sigma_c / (v_t / H), nu2 = |(u_r - u_l) / W| / |v_t / H| with v_t the mean
/// vertical displacement of the top particles, u_r and u_l the mean horizontal displacements of
/// the right and left side particles, W and H the bounding box (the printed Eq. 34 drops W, H).
/// sigma_c is the magnitude of the vertical traction on the top side.
ApparentModuli apparent_moduli(const cases::CaseSpec& spec, const mesh::Mesh& mesh,
                               const std::vector<double>& u);

struct FieldDifference {
  double max_relative = 0.0;  ///< max |a - b| / max |b| over the component
  double rms_relative = 0.0;  ///< rms(a - b) / max |b|
};
/// Difference of one component (0 = x, 1 = y) of two interleaved fields, relative to max |b|.
FieldDifference component_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     int component);
/// max |a - b| / max |b| over all dofs.
double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace psm::spring

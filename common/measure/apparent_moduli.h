#pragma once
// The apparent moduli of a specimen under a top traction, measured on a displacement field the
// same way by both solvers (outputs.apparent_moduli; the five-distributions case).
#include "common/cases/case_spec.h"
#include "common/mesh/mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace psm::measure {

/// docs/cases.md, "The apparent moduli": E2 = sigma_c / (|v_t| / H), nu2 = |(u_r - u_l) / W| / |v_t
/// / H| with v_t the mean vertical displacement of the top particles, u_r and u_l the mean
/// horizontal displacements of the right and left side particles, W and H the bounding box (the
/// printed Eq. 34 drops W, H) and sigma_c the magnitude of the vertical traction on the top side.
/// u: 2 per particle. Both solvers measure with this one function.
struct ApparentModuli {
  double e2 = 0.0, nu2 = 0.0;             ///< measured
  double e2_exact = 0.0, nu2_exact = 0.0; ///< Eq. 17
  double e2_error = 0.0, nu2_error = 0.0; ///< |sim - exact| / exact (homogeneous material)
  /// Lower bound of e2 (Reuss, area-weighted compliance of the triangles' materials): exact
  /// for one material, a bound with inclusions.
  double e2_reuss = 0.0;
  double inclusion_area_fraction = 0.0; ///< area of the inclusions' triangles / total
};
ApparentModuli apparent_moduli(const cases::CaseSpec& spec, const mesh::Mesh& mesh,
                               const std::vector<double>& u);
/// The summary quantities of a measurement, the same for both solvers: E2, nu2, their exact
/// values and errors (one material), or E2, nu2, the Reuss bound, E2 / bound and the inclusions'
/// area fraction (with inclusions, where the one-material values mean nothing).
std::vector<std::pair<std::string, double>> apparent_moduli_quantities(const cases::CaseSpec& spec,
                                                                       const ApparentModuli& a);

} // namespace psm::measure

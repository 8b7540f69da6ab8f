#pragma once
// Isotropic linear elasticity in the plane: the 3x3 matrix D (Voigt, engineering shear).
#include "common/model/material.h"

namespace psm::solver {

/// D = [[d11, d12, 0], [d12, d11, 0], [0, 0, d33]] for an isotropic material.
struct Elasticity {
  double d11 = 0.0;
  double d12 = 0.0;
  double d33 = 0.0;
};

/// Plane stress: D11 = E/(1-nu^2), D12 = nu E/(1-nu^2), D33 = E/(2(1+nu)).
/// Plane strain through Eq. 17 (E2 = E/(1-nu^2), nu2 = nu/(1-nu) in the plane-stress form),
/// which equals D11 = E(1-nu)/((1+nu)(1-2nu)), D12 = E nu/((1+nu)(1-2nu)), D33 = E/(2(1+nu)).
Elasticity make_elasticity(double youngs_modulus, double poissons_ratio, model::PlaneState state);
Elasticity make_elasticity(const model::Material& m);

} // namespace psm::solver

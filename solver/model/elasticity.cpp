#include "solver/model/elasticity.h"

namespace psm::solver {

Elasticity make_elasticity(double e, double nu, model::PlaneState state) {
  if (state == model::PlaneState::plane_strain) {
    const double e2 = e / (1.0 - nu * nu); // Eq. 17
    const double nu2 = nu / (1.0 - nu);    // Eq. 17
    e = e2;
    nu = nu2;
  }
  Elasticity d;
  d.d11 = e / (1.0 - nu * nu);
  d.d12 = nu * e / (1.0 - nu * nu);
  d.d33 = e / (2.0 * (1.0 + nu));
  return d;
}

Elasticity make_elasticity(const model::Material& m) {
  return make_elasticity(m.youngs_modulus, m.poissons_ratio, m.plane_state);
}

} // namespace psm::solver

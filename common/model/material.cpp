#include "common/model/material.h"

namespace psm::model {

double apparent_youngs_modulus(const Material& m) {
  const double nu = m.poissons_ratio;
  return m.plane_state == PlaneState::plane_strain ? m.youngs_modulus / (1.0 - nu * nu) // Eq. 17
                                                   : m.youngs_modulus;
}

double apparent_poissons_ratio(const Material& m) {
  const double nu = m.poissons_ratio;
  return m.plane_state == PlaneState::plane_strain ? nu / (1.0 - nu) : nu; // Eq. 17
}

std::string to_string(PlaneState s) {
  return std::string(name_of(s));
}

} // namespace psm::model

#pragma once
// The linear elastic material and strength constants both solvers take (a case's `material:`
// section and each region's; docs/cases.md).
#include "common/model/names.h"

#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace psm::model {

enum class PlaneState { plane_stress, plane_strain };
constexpr std::array<std::pair<PlaneState, std::string_view>, 2> names_of(PlaneState) {
  return {{{PlaneState::plane_strain, "plane-strain"}, {PlaneState::plane_stress, "plane-stress"}}};
}

/// The FEM plasticity's flow rule: dilation angle = friction angle, or dilation_angle.
enum class FlowRule { associated, non_associated };
constexpr std::array<std::pair<FlowRule, std::string_view>, 2> names_of(FlowRule) {
  return {{{FlowRule::associated, "associated"}, {FlowRule::non_associated, "non-associated"}}};
}

struct Material {
  double density = 2500.0;      ///< rho [kg/m^3]
  double youngs_modulus = 38e9; ///< E [Pa]
  double poissons_ratio = 0.23; ///< nu [-]
  PlaneState plane_state = PlaneState::plane_strain;
  // Strength (read where model.features is failure; defaults: rock-38, docs/cases.md).
  double tensile_strength = 3e6;             ///< sigma_t [Pa]
  double cohesion = 3e6;                     ///< c [Pa]
  double friction_angle = 30.0;              ///< phi [degrees], static / internal friction
  FlowRule flow_rule = FlowRule::associated; ///< FEM plasticity
  double dilation_angle = 30.0;              ///< [degrees], non-associated flow only
  double sliding_friction_angle = 30.0;      ///< psi [degrees], sliding after failure (Eq. 33)
  double tensile_fracture_energy = 0.0;      ///< G_ft [J/m^2]
  double shear_fracture_energy = 0.0;        ///< G_fc [J/m^2]

  bool operator==(const Material&) const = default;
};

double apparent_youngs_modulus(const Material& m); ///< E2 = E/(1-nu^2) plane strain, else E
double apparent_poissons_ratio(const Material& m); ///< nu2 = nu/(1-nu) plane strain, else nu
std::string to_string(PlaneState s);

} // namespace psm::model

#pragma once
// The model's and the drivers' choices a case makes (model:, loading:, solver:, fem:), each an
// enumeration with its name table (names.h): the names the case files and the results use.
#include "common/model/names.h"

#include <array>
#include <string_view>
#include <utility>

namespace psm::model {

/// model.features: which physics (contact follows failure).
enum class Features { elastic, failure };
constexpr std::array<std::pair<Features, std::string_view>, 2> names_of(Features) {
  return {{{Features::elastic, "elastic"}, {Features::failure, "failure"}}};
}

/// model.criterion: the failure criterion of a particle pair.
enum class Criterion {
  conventional,   ///< Eq. 18 on the conventional spring forces, contact area A_c
  particle_stress ///< Eq. 28-32: the mean stress of the pair's two particles
};
constexpr std::array<std::pair<Criterion, std::string_view>, 2> names_of(Criterion) {
  return {
      {{Criterion::particle_stress, "particle-stress"}, {Criterion::conventional, "conventional"}}};
}

/// model.particle_stress: the stress a pair's particle-stress criterion reads (docs/failure.md).
enum class ParticleStress {
  cst_average,    ///< area-weighted mean of the stresses of all the triangles around a particle
                  ///< (a damaged triangle: the virial of what it still carries)
  intact_average, ///< the same over the particle's intact triangles only (all damaged: as
                  ///< cst_average)
  element,        ///< per edge: the stresses of its intact triangles (the FEM's measure), the
                  ///< most critical; an edge with no intact triangle reads its damaged ones
  eq28            ///< Eq. 28 with the sign fixed (tension positive), bond forces at the midpoints
};
constexpr std::array<std::pair<ParticleStress, std::string_view>, 4> names_of(ParticleStress) {
  return {{{ParticleStress::cst_average, "cst-average"},
           {ParticleStress::intact_average, "intact-average"},
           {ParticleStress::element, "element"},
           {ParticleStress::eq28, "eq28"}}};
}

/// solver.explicit.damping.
enum class Damping {
  none,
  local,  ///< Cundall's non-viscous local damping: F - alpha |F| sign(v), per dof
  viscous ///< mass-proportional, c = 2 xi omega, omega from the Rayleigh quotient of u
          ///< (Underwood's adaptive dynamic relaxation)
};
constexpr std::array<std::pair<Damping, std::string_view>, 3> names_of(Damping) {
  return {{{Damping::local, "local"}, {Damping::viscous, "viscous"}, {Damping::none, "none"}}};
}

/// loading.rate_control of the explicit driver (docs/failure.md, "Rate control").
enum class RateControl { fixed, servo };
constexpr std::array<std::pair<RateControl, std::string_view>, 2> names_of(RateControl) {
  return {{{RateControl::fixed, "fixed"}, {RateControl::servo, "servo"}}};
}

/// loading.cascade of the explicit driver (docs/failure.md, "Cascade"): simultaneous (every edge
/// that fails in a step breaks in it, the paper's rule) or sequential (one edge at a time, the
/// most critical, each break followed by a hold to equilibrium before the next check).
enum class Cascade { simultaneous, sequential };
constexpr std::array<std::pair<Cascade, std::string_view>, 2> names_of(Cascade) {
  return {{{Cascade::simultaneous, "simultaneous"}, {Cascade::sequential, "sequential"}}};
}

/// solver.method (static_ and explicit_: the keywords' names).
enum class SolverMethod { automatic, static_, explicit_, event_driven };
constexpr std::array<std::pair<SolverMethod, std::string_view>, 4> names_of(SolverMethod) {
  return {{{SolverMethod::automatic, "auto"},
           {SolverMethod::static_, "static"},
           {SolverMethod::explicit_, "explicit"},
           {SolverMethod::event_driven, "event-driven"}}};
}

/// fem.failure_model: the FEM's failure law (automatic: none for an elastic scene, else
/// mohr-coulomb).
enum class FailureLaw { automatic, none, mohr_coulomb, rankine };
constexpr std::array<std::pair<FailureLaw, std::string_view>, 4> names_of(FailureLaw) {
  return {{{FailureLaw::automatic, "auto"},
           {FailureLaw::none, "none"},
           {FailureLaw::mohr_coulomb, "mohr-coulomb"},
           {FailureLaw::rankine, "rankine"}}};
}

/// fem.linear_solver.
enum class LinearSolver { automatic, direct, cg_amg };
constexpr std::array<std::pair<LinearSolver, std::string_view>, 3> names_of(LinearSolver) {
  return {{{LinearSolver::automatic, "auto"},
           {LinearSolver::direct, "direct"},
           {LinearSolver::cg_amg, "cg-amg"}}};
}

} // namespace psm::model

#pragma once
// What a failure scene is configured with (model.criterion, model.particle_stress, the
// strengths, the pair law; docs/failure.md): read by every part of the FailureModel.
#include "solver/src/failure_criteria.h"

#include <string>
#include <string_view>
#include <vector>

namespace psm::spring {

/// The stress a pair's criterion reads (model.particle_stress; docs/failure.md).
enum class ParticleStressKind {
  cst_average,    ///< area-weighted mean of the stresses of all the triangles around a particle
                  ///< (a damaged triangle: the virial of what it still carries)
  intact_average, ///< the same over the particle's intact triangles only (all damaged: as
                  ///< cst_average)
  element,        ///< per edge: the stresses of its intact triangles (the FEM's measure), the
                  ///< most critical; an edge with no intact triangle reads its damaged ones
  eq28            ///< Eq. 28 with the sign fixed (tension positive), bond forces at the midpoints
};
struct ParticleStressInfo {
  ParticleStressKind id;
  std::string_view name;
  std::string_view help;
};
const std::vector<ParticleStressInfo>& particle_stress_registry();
std::vector<std::string> particle_stress_names();
ParticleStressKind parse_particle_stress(const std::string& name);

/// How a broken pair follows Eq. 33: incrementally along the time steps of an explicit run
/// (Eq. 19), or in total form for the event-driven driver (coulomb_total).
enum class PairLaw { incremental, total };

struct FailureSettings {
  bool enabled = true; ///< false: an elastic scene under displacement control (no breakage)
  Criterion criterion = Criterion::particle_stress;
  ParticleStressKind particle_stress = ParticleStressKind::cst_average;
  Strength strength;
  PairLaw pair_law = PairLaw::incremental;
  /// The fused failure step (docs/failure.md): the explicit integrator sums the corner forces in
  /// its update loop and the failure check reads the stresses of the last force pass. false: the
  /// unfused reference (a separate gather, the check recomputes every stress); the same bits.
  bool fused = true;
  /// The fused check screens the particles of the triangles near their criterion only while
  /// these are at most this fraction of all triangles, else every particle (the same bits;
  /// 0: always every particle, the reference of the tests and benchmarks).
  double sparse_screen_limit = 0.125;
};

} // namespace psm::spring

#pragma once
// What a failure scene is configured with (model.criterion, model.particle_stress, the
// strengths, the pair law; docs/failure.md): read by every part of the FailureModel.
#include "solver/failure/failure_criteria.h"

#include <string>
#include <string_view>
#include <vector>

namespace psm::solver {

/// The stress a pair's criterion reads (model.particle_stress; docs/failure.md).

/// How a broken pair follows Eq. 33: incrementally along the time steps of an explicit run
/// (Eq. 19), or in total form for the event-driven driver (coulomb_total).
enum class PairLaw { incremental, total };

struct FailureSettings {
  bool enabled = true; ///< false: an elastic scene under displacement control (no breakage)
  model::Criterion criterion = model::Criterion::particle_stress;
  model::ParticleStress particle_stress = model::ParticleStress::cst_average;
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

} // namespace psm::solver

#pragma once
// The stresses the particle-stress criterion reads (Eq. 28-29; docs/failure.md): per triangle
// (the CST stress D B u of an intact exact triangle; the virial of what a damaged triangle still
// carries), their area-weighted means around a particle (all triangles, or the intact ones), or
// Eq. 28 with its sign fixed. All tension positive; 3 values (sxx, syy, sxy) per triangle or
// particle.
#include "solver/failure/breakage_state.h"
#include "solver/failure/coulomb_pairs.h"
#include "solver/failure/edge_topology.h"
#include "solver/failure/failure_settings.h"
#include "solver/model/elasticity.h"

#include <vector>

namespace psm::solver {

class StressRecovery {
public:
  /// cst_exact: the calibration equals the CST (exact), so an intact triangle's stress is D B u.
  StressRecovery(const EdgeTopology& topology, const BreakageState& state,
                 const CoulombPairs& pairs, const Elasticity& elasticity, bool cst_exact,
                 const FailureSettings& settings);

  bool cst_exact() const { return cst_exact_; }
  /// Stress of triangle t (tension positive): D B u while intact with a CST-exact calibration,
  /// else the virial of its current springs and of the closed broken pairs on its edges.
  void triangle_stress(int t, const double* u, double& sxx, double& syy, double& sxy) const;
  /// triangle_stress of a damaged triangle t from the forces K u of its springs that the last
  /// force pass kept (keep_damaged_forces): the same bits, without the 6x6 product again.
  void damaged_stress_after_forces(int t, const double* u, double& sxx, double& syy,
                                   double& sxy) const;
  /// The force pass's K u of damaged triangle t (from the thread that owns t's block; the slots
  /// of different triangles are apart). Needs room for every damaged triangle (resize_damaged).
  void keep_damaged_forces(int t, const Vector6& k_u) const {
    double* f = &damaged_forces_[6 * static_cast<size_t>(state_.damaged_index(t))];
    for (int i = 0; i < 6; ++i)
      f[i] = k_u[i];
  }
  /// Room for the kept forces of n_damaged triangles.
  void resize_damaged(int n_damaged) { damaged_forces_.resize(6 * static_cast<size_t>(n_damaged)); }
  /// Per triangle stress (sxx, syy, sxy) at u.
  void triangle_stresses(const double* u, std::vector<double>& ts) const;
  /// Area-weighted particle means of the triangle stresses ts; intact_only leaves damaged
  /// triangles out where a particle has an intact one.
  void average_to_particles(const std::vector<double>& ts, bool intact_only,
                            std::vector<double>& s) const;
  /// Per particle stress by the chosen kind (element: the cst-average, for output).
  void particle_stresses(const double* u, std::vector<double>& s) const;
  /// What the particle-stress criterion reads at u: the triangle stresses ts (not for eq28) and
  /// the particle stresses s (not for element).
  void criterion_stresses(const double* u, std::vector<double>& ts, std::vector<double>& s) const;

private:
  void triangle_strain(int t, const double* u, double& exx, double& eyy, double& gxy) const;
  void particle_stresses_eq28(const double* u, std::vector<double>& s) const;
  /// The virial stress of the springs' forces f = K u of triangle t, and, damaged, of the closed
  /// broken pairs on its edges.
  /// advanced: the pairs' forces are those of their advance in the force pass at this u (the
  /// incremental law's, which forces() at that u gives bit for bit).
  void virial_stress(int t, const double* u, const double* f, bool advanced, double& sxx,
                     double& syy, double& sxy) const;

  const EdgeTopology& topology_;
  const BreakageState& state_;
  const CoulombPairs& pairs_;
  const Elasticity& elasticity_;
  bool cst_exact_;
  const FailureSettings& settings_;
  mutable std::vector<double> damaged_forces_; ///< K u of each damaged triangle, 6 a triangle
};

} // namespace psm::solver

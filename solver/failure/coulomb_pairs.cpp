#include "solver/failure/coulomb_pairs.h"

namespace psm::solver {

CoulombPairs::CoulombPairs(const EdgeTopology& topology, const FailureSettings& settings)
    : topology_(topology), settings_(settings), pair_index_(topology.n_edges(), -1) {}

void CoulombPairs::add(int e, double kn, double ks) {
  pair_index_[e] = static_cast<int>(pairs_.size());
  pairs_.push_back({e, kn, ks, {}, {}});
}

CoulombForces CoulombPairs::forces(int k, const double* u) const {
  const Pair& bp = pairs_[k];
  double dn, ds;
  relative_displacement(topology_.edge(bp.edge), u, dn, ds);
  if (settings_.pair_law == PairLaw::total) {
    bool slid = bp.state.has_slid; // the driver settles has_slid; here it is only read
    return coulomb_total(dn, ds, bp.kn, bp.ks, settings_.strength, slid).forces;
  }
  CoulombForces c;
  if (dn >= 0.0) return c; // open
  c.fn = -bp.kn * dn, c.fs = bp.state.fs;
  return c;
}

CoulombForces CoulombPairs::advance(int k, const double* u) {
  Pair& bp = pairs_[k];
  double dn, ds;
  relative_displacement(topology_.edge(bp.edge), u, dn, ds);
  bp.advanced = coulomb_update(dn, ds, bp.kn, bp.ks, settings_.strength, bp.state); // Eq. 33
  return bp.advanced;
}

} // namespace psm::solver

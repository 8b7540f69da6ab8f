#pragma once
// The broken pairs of a failure scene (paper Eq. 33): a broken edge keeps a no-tension Coulomb
// pair with kn = D11 A_c / d, ks = D33 A_c / d, static phi and sliding psi, for good. Its law is
// incremental along the time steps of an explicit run (Eq. 19, the state advanced by the force
// pass) or in total form for the event-driven driver (FailureSettings::pair_law).
#include "solver/failure/edge_topology.h"
#include "solver/failure/failure_settings.h"

#include <vector>

namespace psm::solver {

class CoulombPairs {
public:
  /// No pair; settings (the strength and the pair law) is read at every evaluation.
  CoulombPairs(const EdgeTopology& topology, const FailureSettings& settings);

  /// What view(k) shows of a broken pair.
  struct PairView {
    int edge;
    double kn, ks; ///< [N/m]
    bool has_slid; ///< the cap is fn tan(psi) for good
  };
  /// k = 0 ... size() - 1 in the order their edges broke.
  int size() const { return static_cast<int>(pairs_.size()); }
  PairView view(int k) const {
    const Pair& p = pairs_[k];
    return {p.edge, p.kn, p.ks, p.state.has_slid};
  }
  int of_edge(int e) const { return pair_index_[e]; } ///< -1 for an intact edge
  void set_has_slid(int k, bool slid) { pairs_[k].state.has_slid = slid; }

  /// Broken edge e becomes a pair with stiffnesses kn, ks [N/m].
  void add(int e, double kn, double ks);
  /// Forces (fn >= 0 compressive, fs) of pair k at u by the pair law.
  CoulombForces forces(int k, const double* u) const;
  /// The incremental law's step (Eq. 19, Eq. 33): advances pair k's state to u, returns its forces.
  CoulombForces advance(int k, const double* u);
  /// What the last advance of pair k returned: forces(k, u) at that u under the incremental law
  /// (fn from the same dn, fs the state's), without evaluating it again.
  const CoulombForces& advanced(int k) const { return pairs_[k].advanced; }

private:
  const EdgeTopology& topology_;
  const FailureSettings& settings_;
  struct Pair {
    int edge;
    double kn, ks;
    CoulombState state;
    CoulombForces advanced; ///< the last advance's forces
  };
  std::vector<Pair> pairs_;
  std::vector<int> pair_index_; ///< per edge: index into pairs_, or -1
};

} // namespace psm::solver

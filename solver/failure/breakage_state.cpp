#include "solver/failure/breakage_state.h"

#include <algorithm>

namespace psm::solver {

BreakageState::BreakageState(const EdgeTopology& topology, const SpringModel& elastic)
    : topology_(topology) {
  const int n_tri = topology.n_triangles(), n_edges = topology.n_edges();
  springs0_.resize(n_tri);
  for (int t = 0; t < n_tri; ++t)
    springs0_[t] = elastic.springs(t);
  broken_.assign(n_edges, 0);
  mode_.assign(n_edges, FailureMode::none);
  damaged_index_.assign(n_tri, -1);
  intact_edges_.assign(topology.n_particles(), 0);
  for (const Edge& e : topology.edges())
    ++intact_edges_[e.a], ++intact_edges_[e.b];
}

TriangleSprings BreakageState::current_springs(int t) const {
  if (!is_damaged(t)) return springs0_[t];
  TriangleSprings s = springs0_[t];
  for (int i = 0; i < 3; ++i) {
    SpringPair& p = s.pair[i];
    p.kp = p.ksh = 0.0; // Fig. 7: the unconventional springs are removed
    if (broken_[topology_.triangle_edges(t)[i]]) {
      p.kn = p.ks = 0.0; // the broken pair follows Eq. 33 instead
    } else {
      p.kn = std::max(p.kn, 0.0);
      p.ks = std::max(p.ks, 0.0);
    }
  }
  return s;
}

bool BreakageState::mark_broken(int e, FailureMode m) {
  if (broken_[e]) return false; // never heals, never breaks twice
  broken_[e] = 1;
  mode_[e] = m;
  breaks_.push_back({e, m});
  return true;
}

bool BreakageState::damage_triangle(int t) {
  const bool was_intact = damaged_index_[t] < 0;
  if (was_intact) {
    damaged_index_[t] = static_cast<int>(damaged_.size());
    damaged_.push_back({t, Matrix6::Zero()});
  }
  damaged_[damaged_index_[t]].k = stiffness(current_springs(t)); // recomputed element data
  return was_intact;
}

} // namespace psm::solver

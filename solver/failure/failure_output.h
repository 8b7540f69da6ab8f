#pragma once
// What a failure run writes of its breakage (docs/failure.md): the breaks with where the loading
// was (broken_springs.csv, both drivers) and the per-particle fields of particles.csv / VTK.
#include "solver/failure/breakage_state.h"
#include "solver/failure/edge_topology.h"
#include "solver/failure/failure_criteria.h"

#include <vector>

namespace psm::solver {

/// A break with where the loading was when it happened (broken_springs.csv; both drivers).
struct BreakEvent {
  long step = 0;             ///< explicit: the time step; event-driven: the event (from 1)
  double time = 0.0;         ///< loading time [s] (event-driven: load factor x duration)
  double load_factor = 0.0;  ///< event-driven: the event's load factor; explicit: time / duration
  double displacement = 0.0; ///< the curve's displacement [m] and force [N] then
  double force = 0.0;
  int edge = -1;
  FailureMode mode = FailureMode::none;
};

/// Broken edges / all edges of each particle.
std::vector<double> particle_damage(const EdgeTopology& topology, const BreakageState& state);
/// Eq. 36: (1 / N_c) sum over the particle's pairs of |u_s| / R.
std::vector<double> equivalent_shear_strain(const EdgeTopology& topology, const double* u);

} // namespace psm::solver

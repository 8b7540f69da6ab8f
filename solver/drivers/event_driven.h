#pragma once
// The event-driven (sequentially linear) driver of the particle-spring model with failure
// (solver.method: event-driven; docs/failure.md): the rate-free reference of a
// displacement-controlled failure scene. Each event solves the current, damaged spring system
// statically for the reference loading (the prescribed displacements at the end of
// loading.duration, and the loads), finds the load factor at which each intact edge meets its
// criterion (every quantity scales with the load), breaks the critical edge (ties: the lowest
// edge index within 1e-9, common/model/events.h) and records the event's displacement and
// force. The curve is the saw-tooth envelope through the peak, snap-back included.
//
// Broken pairs follow Eq. 33 in total form (coulomb_total: open, stick or slip), which keeps the
// system positively homogeneous, so scaling the reference state by the load factor stays exact:
// at each event the pairs' states are settled by an active-set iteration (a pair that opens,
// closes, sticks or slips changes the stiffness by a rank-one or rank-two update; a sliding pair
// carries its friction as the secant tangential spring fn tan(psi) / |ds|, iterated to a fixed
// point: symmetric, and it opposes the sliding it measures). Breaking an edge changes
// one or two triangles: rank updates of a CHOLMOD factorization (updatable_cholesky.h), a fresh
// factorization every `refactor_interval` events. Every free dof is tied to the ground by
// 1e-12 of its intact diagonal stiffness, so that a freed particle or a detached fragment
// (which carries no load) does not make the system singular.
#include "common/model/boundary.h"
#include "solver/drivers/quasi_static.h"
#include "solver/failure/failure_model.h"

#include <string>
#include <vector>

namespace psm::solver {

struct EventDrivenOptions {
  double duration = 0.0;        ///< [s]: load factor 1 = the prescribed velocities times this
  double stop_after_drop = 0.0; ///< stop once the force after the peak is below this x peak
  long max_events = 100000;
  long refactor_interval = 500; ///< a fresh factorization every this many events
  double pair_tolerance = 1e-8; ///< fixed point of the sliding pairs: max |du| / max |u|
  long max_pair_iterations = 200;
  std::vector<int> curve_dofs; ///< the curve side's dofs in the loading direction
  /// Each constrained selector's dofs: every point's reactions, the reference state's
  /// sum of f_int - f_ext over each, scaled by the load factor.
  std::vector<std::vector<int>> reaction_dofs;
};

struct EventDrivenResult {
  std::vector<double> u;             ///< at the last event's load factor (before its break)
  std::vector<io::CurvePoint> curve; ///< the origin, one point per event, the end of loading
  std::vector<BreakEvent> events;    ///< one per event: the break, its load factor and point
  /// The first peak (io::FirstPeak: the largest force up to the first drop), its event 1-based;
  /// 0 before any event.
  double peak_force = 0.0, peak_displacement = 0.0;
  long peak_event = 0;
  std::string stop_reason; ///< drop | end-of-loading | no-more-events | max-events | collapse
  long n_factorizations = 0, n_rank_one = 0;
  long n_refactor_fallbacks = 0; ///< downdates that failed and were replaced by a factorization
  long max_pair_iterations = 0;  ///< most solves one event needed to settle its pairs
  double seconds = 0.0, time_to_peak_seconds = 0.0;
};

/// Throws std::invalid_argument for options or a scene it cannot drive (no displacement
/// control, prescribed values that do not start at 0, no curve dofs, a model that already has
/// broken edges) and std::runtime_error when the system is not positive definite or the pairs
/// do not settle.
EventDrivenResult run_event_driven(FailureModel& model, const model::Constraints& constraints,
                                   const std::vector<double>& f_ext,
                                   const EventDrivenOptions& options);

} // namespace psm::solver

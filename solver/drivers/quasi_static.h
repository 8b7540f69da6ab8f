#pragma once
// Quasi-static displacement control with the explicit solver: the prescribed dofs move at their
// constant velocities (Constraints::velocities, u = v t), the motion is damped, failure is checked
// after every step (FailureModel::update_failure), and the force on the curve side is recorded
// against its displacement. The run stops at the loading duration or once the force fell below
// a fraction of its peak after failure began.
#include "common/io/curve.h"
#include "solver/failure/failure_model.h"
#include "solver/integrators/explicit_solver.h"

#include <vector>

namespace psm::solver {

struct QuasiStaticOptions {
  model::Damping damping = model::Damping::local;
  double damping_coefficient = 0.7;
  double time_step = 0.0; ///< 0: safety * critical step (/ sqrt(1 + alpha) with local damping)
  double time_step_safety = 0.9;
  long max_steps = 2000000;
  long check_interval = 100; ///< stability guard interval
  double growth_limit = 100.0;
  double duration = 0.0;        ///< [s]
  double stop_after_drop = 0.0; ///< 0: run the whole duration
  long curve_points = 200;
  /// > 0: after a step in which springs broke, the prescribed dofs stay where they are until the
  /// unbalanced-force ratio |f_ext - f| / max(|f_ext|, |f|) over the free dofs is below this value
  /// (the crack runs at fixed displacement, so the peak does not depend on the loading rate).
  double hold_tolerance = 0.0;
  long max_hold_steps = 200000; ///< a hold ends after this many steps at the latest
  /// The force measure (force_window.h): the mean reaction over this long a trailing window,
  /// rounded to steps (0: the per-step reaction). The case sets loading.force_window round trips.
  double force_window_seconds = 0.0;
  /// One wave round trip 2 L / c_p [s]: the window of peak_force_window (0: none).
  double round_trip_seconds = 0.0;
  /// Rate control (docs/failure.md, "Rate control"): fixed (the prescribed velocities all the
  /// way) or servo: the velocities are scaled by a factor in [0, 1] that halves whenever the
  /// unbalanced-force ratio is above servo_tolerance, grows by 1.25 while it is below a quarter of
  /// it, and is 0 (a hold) from a break until the ratio is below servo_tolerance again.
  model::RateControl rate_control = model::RateControl::fixed;
  double servo_tolerance = 3e-3;
  long servo_interval = 10; ///< steps between the servo's evaluations of the ratio
  /// simultaneous: every edge that fails in a step breaks in it; sequential (servo only): the most
  /// critical one breaks, the loading holds, and no edge is checked until the unbalanced-force
  /// ratio is below servo_tolerance, so that every break happens at an equilibrium state.
  model::Cascade cascade = model::Cascade::simultaneous;
  /// In [0, 1): start at the static equilibrium of the intact model at this fraction of the
  /// first-failure time, moving at the quasi-static velocity (elastic_start.h); 0: from rest.
  double elastic_start = 0.0;
  std::vector<int> curve_dofs; ///< the side's dofs in the curve's direction
  /// Each constrained selector's dofs: every sample's reactions, sum of f_int - f_ext over each.
  std::vector<std::vector<int>> reaction_dofs;
};

struct QuasiStaticResult {
  std::vector<double> u;
  std::vector<io::CurvePoint> curve;
  std::vector<BreakEvent> breaks; ///< every break, in order, with the step it happened in
  double peak_force = 0.0;        ///< the largest measured force (the stopping rule's reference)
  double peak_force_raw = 0.0;    ///< the largest per-step reaction (the dynamic spike)
  double peak_force_window = 0.0; ///< the largest mean reaction over one round trip
  double peak_lag_bound = 0.0;    ///< half a round trip x the mean slope dF/dt before that peak
  double peak_displacement = 0.0;
  long steps = 0;
  double time_step = 0.0;
  double critical_time_step = 0.0;
  double seconds = 0.0;
  double time_to_peak_seconds = 0.0; ///< wall time until the step of the first peak (io::FirstPeak)
  bool stopped_after_drop = false;
  double boundary_work = 0.0;      ///< work done by the prescribed displacements [J]
  long hold_steps = 0;             ///< steps with the loading paused (hold_tolerance, servo)
  double start_time = 0.0;         ///< the loading time the explicit steps began at (elastic start)
  double first_failure_time = 0.0; ///< elastic start: t1 of the intact model's static path [s]
  double loading_time = 0.0;       ///< the prescribed dofs' time moved [s] (<= duration)
  double min_speed = 1.0;          ///< servo: the smallest non-zero speed factor used
  long force_window_steps = 1;
  /// Largest (kinetic + strain energy) / (work put in) at the guard's checks: how far the run
  /// stayed from the guard's growth_limit (a snap-back turns strain into kinetic energy, but
  /// never creates energy).
  double max_energy_ratio = 0.0;
};

/// Loading time: the prescribed dofs move only on steps that are not held, so `duration` is the
/// loading time (u = v t, t the time moved), not the simulated time.
/// Throws StabilityError (energy beyond growth_limit x (initial + boundary + load work), or a
/// non-finite value) and std::invalid_argument (bad options).
QuasiStaticResult run_quasi_static(FailureModel& model, const model::Constraints& constraints,
                                   const std::vector<double>& f_ext,
                                   const QuasiStaticOptions& options);

} // namespace psm::solver

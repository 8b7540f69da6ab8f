#pragma once
// The elastic start of the quasi-static explicit driver (loading.elastic_start; docs/failure.md,
// "Elastic start"). Until the first spring breaks the particle-spring system is linear, so the
// quasi-static path of a displacement-controlled scene without loads is u(t) = t u1, u1 the
// static solution for the prescribed velocities (K u1 = 0 on the free dofs, u1 = v on the
// prescribed ones). The first edge meets its criterion at t1 = lambda1 T, lambda1 the smallest
// load factor of FailureCheck::edge_factors at the end of loading u(T) (every stress scales with
// t). The explicit run may start at t0 = fraction x t1 from u(t0) = t0 u1 moving at v = u1: the
// state of an infinitely slow run there (its inertial force M dv/dt is 0, the local damping
// force, proportional to the unbalanced force, too), so the steps before t0 are not needed.
#include "common/io/curve.h"
#include "common/model/boundary.h"
#include "solver/failure/failure_model.h"

#include <vector>

namespace psm::solver {

struct ElasticStart {
  double first_failure_time = 0.0; ///< t1 = lambda1 T [s], or T if nothing fails by then
  double time = 0.0;               ///< t0: the loading time the explicit run starts at [s]
  std::vector<double> u;           ///< u(t0) = t0 u1, all dofs
  std::vector<double> v;           ///< u1: the quasi-static velocity, all dofs
  double boundary_work = 0.0;      ///< the prescribed displacements' work from 0 to t0 [J]
  /// The curve from 0 to t0 at the sample times of `curve_points` over the duration (linear:
  /// exact), in the explicit driver's units, step 0.
  std::vector<io::CurvePoint> curve;
};

/// What the static part needs of the driver's curve: the curve dofs, their loading direction and
/// the reaction groups.
struct ElasticStartInput {
  double fraction = 0.0;  ///< in [0, 1)
  double duration = 0.0;  ///< T [s]
  double time_step = 0.0; ///< t0 is rounded down to a multiple of it
  long curve_points = 200;
  std::vector<int> curve_dofs;
  double curve_sign = 1.0; ///< +1 or -1: the curve's loading direction
  std::vector<std::vector<int>> reaction_dofs;
};

/// Throws std::invalid_argument when the scene has loads (f_ext != 0), a prescribed dof that does
/// not start at 0, a model with broken edges, or a fraction outside [0, 1); std::runtime_error
/// when the static system is singular (static_solver.h).
ElasticStart elastic_start(const FailureModel& model, const model::Constraints& constraints,
                           const std::vector<double>& f_ext, const ElasticStartInput& input);

} // namespace psm::solver

#include "solver/drivers/elastic_start.h"

#include "solver/integrators/static_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace psm::solver {

namespace {

void check_scene(const FailureModel& model, const model::Constraints& c,
                 const std::vector<double>& f_ext, const ElasticStartInput& in) {
  if (!(in.fraction >= 0.0 && in.fraction < 1.0))
    throw std::invalid_argument("loading.elastic_start = " + std::to_string(in.fraction) +
                                " is outside [0, 1)");
  if (!(in.duration > 0.0) || !(in.time_step > 0.0))
    throw std::invalid_argument("elastic start: needs a duration and a time step > 0");
  if (model.state().n_broken() > 0)
    throw std::invalid_argument("elastic start: the model already has broken edges");
  for (double f : f_ext)
    if (f != 0.0)
      throw std::invalid_argument(
          "loading.elastic_start needs a scene without loads (the static part scales the "
          "prescribed displacements only); set it to 0 for a scene with loads");
  for (double value : c.values)
    if (value != 0.0)
      throw std::invalid_argument("loading.elastic_start needs prescribed displacements that "
                                  "start at 0 (ux/uy = 0, or vx/vy)");
}

} // namespace

ElasticStart elastic_start(const FailureModel& model, const model::Constraints& c,
                           const std::vector<double>& f_ext, const ElasticStartInput& in) {
  check_scene(model, c, f_ext, in);
  ElasticStart s;
  // u1: the static solution for the prescribed velocities (a displacement per second of loading).
  model::Constraints unit = c;
  for (size_t k = 0; k < unit.dofs.size(); ++k)
    unit.values[k] = k < c.velocities.size() ? c.velocities[k] : 0.0;
  const StaticResult rate = solve_static(model.elastic(), unit, f_ext);
  // lambda1 at the end of loading u(T) = T u1: the first edge fails at t1 = lambda1 T.
  std::vector<double> u_end(rate.u);
  for (double& x : u_end)
    x *= in.duration;
  const std::vector<CriticalFactor> factors = model.check().edge_factors(u_end.data());
  const std::size_t first = critical_edge(factors);
  const double lambda1 = first == factors.size() ? 1.0 : std::min(1.0, factors[first].factor);
  s.first_failure_time = lambda1 * in.duration;
  // t0 on the step grid (the fixed rate counts its steps), below t1.
  s.time = std::floor(in.fraction * s.first_failure_time / in.time_step) * in.time_step;
  s.u = rate.u;
  for (double& x : s.u)
    x *= s.time;
  s.v = rate.u;
  // The work of the prescribed displacements, linear in t: int_0^t0 t R1 . v dt = t0^2/2 R1 . v.
  double power = 0.0; // R1 . v: reactions per second of loading times the velocities
  for (size_t k = 0; k < c.dofs.size(); ++k)
    power += rate.reactions[c.dofs[k]] * (k < c.velocities.size() ? c.velocities[k] : 0.0);
  s.boundary_work = 0.5 * s.time * s.time * power;
  // The curve of the static part: displacement, force and reactions all linear in t.
  double d1 = 0.0, f1 = 0.0;
  for (int d : in.curve_dofs)
    d1 += rate.u[d], f1 += rate.reactions[d] + f_ext[d];
  d1 *= in.curve_sign / static_cast<double>(std::max<size_t>(1, in.curve_dofs.size()));
  f1 *= in.curve_sign;
  std::vector<double> r1;
  for (const std::vector<int>& group : in.reaction_dofs) {
    double r = 0.0;
    for (int d : group)
      r += rate.reactions[d];
    r1.push_back(r);
  }
  const double sample_time = in.duration / static_cast<double>(std::max(1L, in.curve_points));
  for (long k = 0; k * sample_time <= s.time; ++k) {
    const double t = static_cast<double>(k) * sample_time;
    io::CurvePoint p{0, t, t * d1, t * f1, 0, r1};
    for (double& r : p.reactions)
      r *= t;
    s.curve.push_back(p);
  }
  return s;
}

} // namespace psm::solver

#include "solver/failure/failure_output.h"

#include <cmath>

namespace psm::solver {

std::vector<double> particle_damage(const EdgeTopology& topology, const BreakageState& state) {
  const size_t n = topology.x0().size();
  std::vector<double> total(n, 0.0), broken(n, 0.0);
  for (int e = 0; e < topology.n_edges(); ++e) {
    const Edge& ed = topology.edge(e);
    total[ed.a] += 1.0, total[ed.b] += 1.0;
    if (state.is_broken(e)) broken[ed.a] += 1.0, broken[ed.b] += 1.0;
  }
  for (size_t p = 0; p < total.size(); ++p)
    broken[p] = total[p] > 0 ? broken[p] / total[p] : 0.0;
  return broken;
}

std::vector<double> equivalent_shear_strain(const EdgeTopology& topology, const double* u) {
  const size_t n = topology.x0().size();
  std::vector<double> sum(n, 0.0), count(n, 0.0);
  for (const Edge& e : topology.edges()) {
    const double dux = u[2 * e.b] - u[2 * e.a], duy = u[2 * e.b + 1] - u[2 * e.a + 1];
    const double us = std::abs(-dux * e.ey + duy * e.ex); // shear displacement of the pair
    sum[e.a] += us / topology.radius(e.a), sum[e.b] += us / topology.radius(e.b); // Eq. 36
    count[e.a] += 1.0, count[e.b] += 1.0;
  }
  for (size_t p = 0; p < sum.size(); ++p)
    sum[p] = count[p] > 0 ? sum[p] / count[p] : 0.0; // Eq. 36
  return sum;
}

} // namespace psm::solver

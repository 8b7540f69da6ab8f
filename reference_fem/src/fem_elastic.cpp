// The elastic run: one linear solve, and the apparent moduli of five-distributions.
#include "reference_fem/src/fem_problem_impl.h"
#include "common/measure/apparent_moduli.h"

#include <algorithm>
#include <cmath>

namespace psm::fem {

// ---- the elastic run --------------------------------------------------------------------------

void FemProblem::Impl::run_elastic() {
  const std::vector<Vec4> zero(cells.size(), Vec4{});
  assemble_system(cell_d, zero);
  system_rhs = f_ext; // K u = f_ext (f_int of u = 0 is 0)
  solve(prescribed_at(spec.loading.duration), solution);
  cell_stress.assign(cells.size(), Vec4{});
  for (std::size_t c = 0; c < cells.size(); ++c)
    cell_stress[c] = stress_of(cell_d[c], cell_strain(cells[c], solution));
  cell_state.assign(cells.size(), 0.0);
  nodal_from(solution);
  dealii::Vector<double> f_int;
  internal_forces(cell_stress, f_int);
  std::vector<double> f_nodes(u_node.size());
  for (std::size_t i = 0; i < u_node.size(); ++i)
    f_nodes[i] = f_int[node_dof[i]];
  finish_elastic(f_nodes);
}

void FemProblem::Impl::finish_elastic(const std::vector<double>& f_int) {
  f_int_node = f_int;
  std::vector<bool> constrained(f_int_node.size(), false);
  for (int d : constraints.dofs)
    constrained[d] = true;
  double r2 = 0.0, f2 = 0.0;
  for (std::size_t i = 0; i < f_int_node.size(); ++i) {
    f2 += f_int_node[i] * f_int_node[i];
    if (!constrained[i]) r2 += (f_int_node[i] - f_node[i]) * (f_int_node[i] - f_node[i]);
  }
  summary.set("method", std::string("static"));
  summary.set("static_relative_residual", f2 > 0 ? std::sqrt(r2 / f2) : 0.0);
  if (!curve_nodes().empty())
    curve = {curve_point_nodal(1, spec.loading.duration, u_node, f_int_node)};
  record_peak();
  if (spec.outputs.apparent_moduli) {
    const measure::ApparentModuli a = measure::apparent_moduli(spec, mesh, u_node);  // Eq. 34 (docs/cases.md)
    for (const auto& [key, value] : measure::apparent_moduli_quantities(spec, a))
      summary.set(key, value);
  }
  for (const auto& [key, value] : cases::probe_quantities(spec, mesh, u_node)) summary.set(key, value);
}

} // namespace psm::fem

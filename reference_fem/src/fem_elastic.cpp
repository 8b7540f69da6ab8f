// The elastic run: one linear solve, and the apparent moduli of five-distributions.
#include "common/measure/apparent_moduli.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>

namespace psm::reference_fem {

// ---- the elastic run --------------------------------------------------------------------------

void FemProblem::Impl::run_elastic() {
  const std::vector<Vec4> zero(disc.cells.size(), Vec4{});
  assemble_system(mat.cell_d, zero);
  sys.rhs = sys.f_ext; // K u = f_ext (f_int of u = 0 is 0)
  solve(prescribed_at(input.spec.loading.duration), sys.solution);
  out.cell_stress.assign(disc.cells.size(), Vec4{});
  for (std::size_t c = 0; c < disc.cells.size(); ++c)
    out.cell_stress[c] = stress_of(mat.cell_d[c], cell_strain(disc.cells[c], sys.solution));
  out.cell_state.assign(disc.cells.size(), 0.0);
  nodal_from(sys.solution);
  dealii::Vector<double> f_int;
  internal_forces(out.cell_stress, f_int);
  std::vector<double> f_nodes(out.u_node.size());
  for (std::size_t i = 0; i < out.u_node.size(); ++i)
    f_nodes[i] = f_int[disc.node_dof[i]];
  finish_elastic(f_nodes);
}

void FemProblem::Impl::finish_elastic(const std::vector<double>& f_int) {
  out.f_int_node = f_int;
  std::vector<bool> constrained(out.f_int_node.size(), false);
  for (int d : disc.constraints.dofs)
    constrained[d] = true;
  double r2 = 0.0, f2 = 0.0;
  for (std::size_t i = 0; i < out.f_int_node.size(); ++i) {
    f2 += out.f_int_node[i] * out.f_int_node[i];
    if (!constrained[i])
      r2 += (out.f_int_node[i] - disc.f_node[i]) * (out.f_int_node[i] - disc.f_node[i]);
  }
  out.summary.set("method", std::string("static"));
  out.summary.set("static_relative_residual", f2 > 0 ? std::sqrt(r2 / f2) : 0.0);
  if (!curve_nodes().empty())
    out.curve = {curve_point_nodal(1, input.spec.loading.duration, out.u_node, out.f_int_node)};
  record_peak();
  record_field_measures();
}

void FemProblem::Impl::record_field_measures() {
  if (input.spec.outputs.apparent_moduli) {
    const measure::ApparentModuli a =
        measure::apparent_moduli(input.spec, disc.mesh, out.u_node); // Eq. 34 (docs/cases.md)
    for (const auto& [key, value] : measure::apparent_moduli_quantities(input.spec, a))
      out.summary.set(key, value);
  }
  for (const auto& [key, value] : cases::probe_quantities(input.spec, disc.mesh, out.u_node))
    out.summary.set(key, value);
}

} // namespace psm::reference_fem

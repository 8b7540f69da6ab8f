// The elastic run: one linear solve, and the apparent moduli of five-distributions.
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>

namespace psm::fem {

using dealii::types::global_dof_index;

// ---- the elastic run --------------------------------------------------------------------------

void FemProblem::Impl::run_elastic() {
  const std::vector<Mat4> d(cells.size(), elastic_d);
  const std::vector<Vec4> zero(cells.size(), Vec4{});
  assemble_system(d, zero);
  system_rhs = f_ext; // K u = f_ext (f_int of u = 0 is 0)
  const double end = spec.loading.duration;
  solve(prescribed_at(end), solution);
  cell_stress.assign(cells.size(), Vec4{});
  for (std::size_t c = 0; c < cells.size(); ++c)
    cell_stress[c] = stress_of(elastic_d, cell_strain(cells[c], solution));
  cell_state.assign(cells.size(), 0.0);
  nodal_from(solution);
  dealii::Vector<double> f_int;
  internal_forces(cell_stress, f_int);
  double r2 = 0.0, f2 = 0.0;
  for (std::size_t i = 0; i < f_int.size(); ++i) {
    f2 += f_int[i] * f_int[i];
    if (!prescribed.count(i)) r2 += (f_int[i] - f_ext[i]) * (f_int[i] - f_ext[i]);
  }
  summary.set("method", std::string("static"));
  summary.set("static_relative_residual", f2 > 0 ? std::sqrt(r2 / f2) : 0.0);
  if (!curve_dofs().empty()) curve = {curve_point(1, end, solution, f_int)};
  record_peak();
  if (spec.outputs.apparent_moduli) {
    const auto side = [&](const char* where) {
      return cases::select_nodes(mesh, {where}, spec.file, "outputs");
    };
    const auto mean = [&](const std::vector<int>& nodes, int comp) {
      double s = 0.0;
      for (int n : nodes)
        s += u_node[2 * n + comp];
      return s / static_cast<double>(nodes.size());
    };
    double sigma_c = 0.0;
    for (const cases::Load& l : spec.loads)
      if (l.on.where == "top") sigma_c = std::abs(l.traction_y);
    if (sigma_c == 0.0)
      throw cases::CaseError(spec.file, "outputs.apparent_moduli", "true",
                             "needs a vertical traction on the top side (loads: on: top)");
    double x0 = mesh.points[0].x, x1 = x0, y0 = mesh.points[0].y, y1 = y0;
    for (const mesh::Point& q : mesh.points)
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
      y1 = std::max(y1, q.y);
    const double v_top = mean(side("top"), 1);
    const double spread = mean(side("right"), 0) - mean(side("left"), 0);
    const double e2 = sigma_c / std::abs(v_top / (y1 - y0)); // cases.md section 2
    const double nu2 = std::abs(spread / (x1 - x0)) / std::abs(v_top / (y1 - y0));
    const double e2x = cases::apparent_youngs_modulus(spec.material);
    const double nu2x = cases::apparent_poissons_ratio(spec.material);
    summary.set("E2", e2);
    summary.set("E2_exact", e2x);
    summary.set("E2_error", std::abs(e2 - e2x) / e2x);
    summary.set("nu2", nu2);
    summary.set("nu2_exact", nu2x);
    summary.set("nu2_error", std::abs(nu2 - nu2x) / nu2x);
  }
}

} // namespace psm::fem

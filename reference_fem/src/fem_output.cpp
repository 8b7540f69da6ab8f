// The results: the force-displacement curve and its peak, nodal displacements, and the files
// (params.yaml, summary.json, field.csv, mesh.vtu through DataOut, curve.csv).
#include "common/io/atomic_file.h"
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>
#include <deal.II/numerics/data_out.h>
#include <filesystem>

namespace psm::fem {

using dealii::types::global_dof_index;

// ---- helpers ----------------------------------------------------------------------------------

std::map<global_dof_index, double> FemProblem::Impl::prescribed_at(double t) const {
  std::map<global_dof_index, double> v = prescribed;
  for (const auto& [d, vel] : velocity)
    v[d] += vel * t;
  return v;
}

std::vector<int> FemProblem::Impl::curve_nodes() const {
  const cases::CurveSide side = cases::curve_side(spec, mesh);
  std::vector<int> at;
  for (int n : side.nodes) at.push_back(2 * n + side.component);
  return at;
}

std::vector<global_dof_index> FemProblem::Impl::curve_dofs() const {
  std::vector<global_dof_index> dofs;
  for (int k : curve_nodes()) dofs.push_back(node_dof[k]);
  return dofs;
}

namespace {
// The mean displacement and the summed internal force at the entries `at` of u and f, tension
// (or the loading direction) positive: `sign` is that of the prescribed velocity there.
template <class Index, class U, class F>
CurvePoint sample(long step, double time, const std::vector<Index>& at, double sign, const U& u,
                  const F& f, long broken) {
  CurvePoint p;
  p.step = step;
  p.time = time;
  p.broken = broken;
  for (Index d : at) {
    p.displacement += sign * u[d] / static_cast<double>(at.size());
    p.force += sign * f[d];
  }
  return p;
}
} // namespace

double FemProblem::Impl::curve_sign() const {
  const std::vector<int> at = curve_nodes();
  double v_sum = 0.0; // the loading direction: the sign of the curve entries' velocity
  for (std::size_t k = 0; k < constraints.dofs.size() && k < constraints.velocities.size(); ++k)
    if (std::find(at.begin(), at.end(), constraints.dofs[k]) != at.end())
      v_sum += constraints.velocities[k];
  return v_sum < 0.0 ? -1.0 : 1.0;
}

CurvePoint FemProblem::Impl::curve_point(long step, double time, const dealii::Vector<double>& u,
                                         const dealii::Vector<double>& f_int, long broken) const {
  return sample(step, time, curve_dofs(), curve_sign(), u, f_int, broken);
}

CurvePoint FemProblem::Impl::curve_point_nodal(long step, double time, const std::vector<double>& u,
                                               const std::vector<double>& f_int) const {
  return sample(step, time, curve_nodes(), curve_sign(), u, f_int, 0L);
}

void FemProblem::Impl::record_peak() {
  if (curve.empty()) return;
  const io::CurveStats c = io::curve_stats(curve);  // one definition for both solvers
  summary.set("curve_points", static_cast<long>(curve.size()));
  summary.set("peak_force", c.peak_force);
  summary.set("displacement_at_peak", c.displacement_at_peak);
  const double length = cases::curve_side(spec, mesh).length;
  if (length > 0.0) summary.set("peak_stress", c.peak_force / (length * spec.geometry.thickness));
  summary.set("peak_step", curve[c.peak_index].step);
  summary.set("elastic_stiffness", c.elastic_stiffness);
  summary.set("snap_back_ratio", c.snap_back_ratio);
  summary.set("final_force_ratio", c.final_force_ratio);
  summary.set("final_displacement_ratio", c.final_displacement_ratio);
}

void FemProblem::Impl::nodal_from(const dealii::Vector<double>& u) {
  u_node.assign(2 * mesh.points.size(), 0.0);
  for (std::size_t i = 0; i < u_node.size(); ++i)
    u_node[i] = u[node_dof[i]];
}

// ---- output_results ---------------------------------------------------------------------------

void FemProblem::Impl::output_results() {
  summary.set("threads", 1L);
  if (out_dir.empty()) return;
  std::filesystem::create_directories(out_dir);
  if (distributed) {
    if (spec.outputs.fields) mpi::collectively([&] { write_vtu_distributed(); });
    mpi::collectively([&] {
      if (mpi::rank() == 0) write_files();
    });
  } else {
    write_files();
  }
}

void FemProblem::Impl::write_files() {
  io::write_file_atomic(out_dir + "/params.yaml", spec.effective_yaml);
  if (spec.outputs.fields) {
    io::AtomicFile csv(out_dir + "/field.csv");
    csv.stream() << "particle,x,y,ux,uy\n";
    for (int i = 0; i < mesh.n_points(); ++i)
      csv.stream() << i << ',' << mesh.points[i].x << ',' << mesh.points[i].y << ','
                   << u_node[2 * i] << ',' << u_node[2 * i + 1] << '\n';
    csv.commit();
    if (!distributed) write_vtu();
  }
  if (!curve.empty()) io::write_curve(out_dir + "/curve.csv", curve);
  summary.set("wall_seconds", seconds_since(started)); // the whole run, its files included
  io::write_file_atomic(out_dir + "/summary.json", summary.to_json());
}

void FemProblem::Impl::write_vtu() const {
  dealii::DataOut<2> data_out;
  data_out.attach_dof_handler(dof_handler);
  add_displacement(data_out, solution);
  const std::size_t n_cells = triangulation.n_active_cells(); // P2 fills no `cells`
  dealii::Vector<double> state(n_cells), syy(n_cells);
  for (std::size_t c = 0; c < n_cells; ++c) {
    state[c] = c < cell_state.size() ? cell_state[c] : 0.0;
    syy[c] = c < cell_stress.size() ? cell_stress[c][1] : 0.0;
  }
  data_out.add_data_vector(state, "failed", dealii::DataOut<2>::type_cell_data);
  data_out.add_data_vector(syy, "stress_yy", dealii::DataOut<2>::type_cell_data);
  data_out.build_patches(mapping);
  io::AtomicFile vtu(out_dir + "/mesh.vtu");
  data_out.write_vtu(vtu.stream());
  vtu.commit();
}

} // namespace psm::fem

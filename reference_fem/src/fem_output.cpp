// The results: the force-displacement curve and its peak, nodal displacements, and the files
// (params.yaml, summary.json, field.csv, triangles.csv, mesh.vtu, curve.csv).
#include "common/case/results_vtu.h"
#include "common/io/atomic_file.h"
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>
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
  const model::CurveSide side = cases::curve_side(spec, mesh);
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
  CurvePoint p = sample(step, time, curve_dofs(), curve_sign(), u, f_int, broken);
  // The reactions: the loads grow with time like the displacements (load factor t / duration).
  const double lf = spec.loading.duration > 0.0 ? time / spec.loading.duration : 1.0;
  for (const cases::ReactionGroup& g : reaction_groups) {
    double r = 0.0;
    for (int d : g.dofs) r += f_int[node_dof[d]] - lf * f_node[d]; // f_int = f_ext + r
    p.reactions.push_back(r);
  }
  return p;
}

CurvePoint FemProblem::Impl::curve_point_nodal(long step, double time, const std::vector<double>& u,
                                               const std::vector<double>& f_int) const {
  CurvePoint p = sample(step, time, curve_nodes(), curve_sign(), u, f_int, 0L);
  const double lf = spec.loading.duration > 0.0 ? time / spec.loading.duration : 1.0;
  p.reactions = cases::reactions(reaction_groups, f_int, f_node, lf);
  return p;
}

void FemProblem::Impl::record_peak() {
  for (const auto& [key, value] : cases::curve_quantities(spec, mesh, curve))
    summary.set(key, value); // one definition and one set of keys for both solvers
}

void FemProblem::Impl::record_reactions() {
  // Degree > 1: sum of K u - f over each condition's dofs (finish_high_order). Not on another
  // rank of a distributed run or for a given scene (whose constraints are not the case's).
  if (!high_order_reactions.empty()) {
    for (std::size_t g = 0; g < reaction_groups.size(); ++g)
      summary.set(reaction_groups[g].key, high_order_reactions[g]);
    return;
  }
  if (u_node.empty() || fe_high || own || given_scene) return;
  if (f_int_node.empty() && !cells.empty()) { // a failure run: f_int of its final stresses
    dealii::Vector<double> f;
    internal_forces(cell_stress, f);
    f_int_node.resize(u_node.size());
    for (std::size_t i = 0; i < f_int_node.size(); ++i)
      f_int_node[i] = f[node_dof[i]];
  }
  if (f_int_node.empty()) return;
  for (const auto& [key, value] : cases::reaction_quantities(spec, mesh, f_int_node, f_node))
    summary.set(key, value);
}

std::vector<cases::StressState> FemProblem::Impl::triangle_stresses() const {
  if (cell_stress.size() != mesh.triangles.size()) // rank 0 of a distributed run: P1, exact
    return cases::cst_stresses(spec, mesh, u_node);
  std::vector<cases::StressState> ts(cell_stress.size());
  for (std::size_t c = 0; c < ts.size(); ++c) { // Vec4: xx, yy, zz, xy
    const Vec4& q = cell_stress[c];
    ts[c] = cases::stress_state(q[0], q[1], q[3], q[2]);
  }
  return ts;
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
    const std::vector<cases::StressState> ts = triangle_stresses();
    const std::vector<cases::StressState> ps = cases::particle_average(mesh, ts);
    cases::write_field_csv(out_dir + "/field.csv", mesh, u_node, ps);
    cases::write_triangles_csv(out_dir + "/triangles.csv", mesh, ts);
    write_vtu(ts, ps);
  }
  if (!curve.empty())
    io::write_curve(out_dir + "/curve.csv", curve, cases::reaction_keys(reaction_groups));
  summary.set("wall_seconds", seconds_since(started)); // the whole run, its files included
  io::write_file_atomic(out_dir + "/summary.json", summary.to_json());
}

void FemProblem::Impl::write_vtu(const std::vector<cases::StressState>& triangle,
                                  const std::vector<cases::StressState>& particle) const {
  std::vector<double> failed(mesh.triangles.size(), 0.0); // cell k is triangle k
  for (std::size_t c = 0; c < failed.size() && c < cell_state.size(); ++c) failed[c] = cell_state[c];
  std::vector<mesh::Field> cell_fields = {{"failed", 1, std::move(failed)}};
  if (!cell_rank.empty()) cell_fields.push_back({"rank", 1, cell_rank});
  cases::write_results_vtu(out_dir + "/mesh.vtu", mesh, {{"displacement", 2, u_node}},
                           std::move(cell_fields), triangle, particle);
}

} // namespace psm::fem

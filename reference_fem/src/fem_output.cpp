// The results: the force-displacement curve and its peak, nodal displacements, and the files
// (params.yaml, summary.json, field.csv, triangles.csv, mesh.vtu, curve.csv).
#include "common/cases/results_vtu.h"
#include "common/io/atomic_file.h"
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

// ---- helpers ----------------------------------------------------------------------------------

std::map<global_dof_index, double> FemProblem::Impl::prescribed_at(double t) const {
  std::map<global_dof_index, double> v = disc.prescribed;
  for (const auto& [d, vel] : disc.velocity)
    v[d] += vel * t;
  return v;
}

std::vector<int> FemProblem::Impl::curve_nodes() const {
  const model::CurveSide side = cases::curve_side(input.spec, disc.mesh);
  std::vector<int> at;
  for (int n : side.nodes)
    at.push_back(2 * n + side.component);
  return at;
}

std::vector<global_dof_index> FemProblem::Impl::curve_dofs() const {
  std::vector<global_dof_index> dofs;
  for (int k : curve_nodes())
    dofs.push_back(disc.node_dof[k]);
  return dofs;
}

namespace {
// The mean displacement and the summed internal force at the entries `at` of u and f, tension
// (or the loading direction) positive: `sign` is that of the prescribed velocity there.
template <class Index, class U, class F>
io::CurvePoint sample(long step, double time, const std::vector<Index>& at, double sign, const U& u,
                      const F& f, long broken) {
  io::CurvePoint p;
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
  for (std::size_t k = 0;
       k < disc.constraints.dofs.size() && k < disc.constraints.velocities.size(); ++k)
    if (std::find(at.begin(), at.end(), disc.constraints.dofs[k]) != at.end())
      v_sum += disc.constraints.velocities[k];
  return v_sum < 0.0 ? -1.0 : 1.0;
}

io::CurvePoint FemProblem::Impl::curve_point(long step, double time,
                                             const dealii::Vector<double>& u,
                                             const dealii::Vector<double>& f_int,
                                             long broken) const {
  io::CurvePoint p = sample(step, time, curve_dofs(), curve_sign(), u, f_int, broken);
  // The reactions: the loads grow with time like the displacements (load factor t / duration).
  const double lf = input.spec.loading.duration > 0.0 ? time / input.spec.loading.duration : 1.0;
  for (const cases::ReactionGroup& g : disc.reaction_groups) {
    double r = 0.0;
    for (int d : g.dofs)
      r += f_int[disc.node_dof[d]] - lf * disc.f_node[d]; // f_int = f_ext + r
    p.reactions.push_back(r);
  }
  return p;
}

io::CurvePoint FemProblem::Impl::curve_point_nodal(long step, double time,
                                                   const std::vector<double>& u,
                                                   const std::vector<double>& f_int) const {
  io::CurvePoint p = sample(step, time, curve_nodes(), curve_sign(), u, f_int, 0L);
  const double lf = input.spec.loading.duration > 0.0 ? time / input.spec.loading.duration : 1.0;
  p.reactions = cases::reactions(disc.reaction_groups, f_int, disc.f_node, lf);
  return p;
}

bool FemProblem::Impl::add_curve_point(io::CurvePoint p, double& peak) {
  out.curve.push_back(std::move(p));
  const double f = std::abs(out.curve.back().force);
  peak = std::max(peak, f);
  const double drop = input.spec.loading.stop_after_drop;
  return drop > 0.0 && f < drop * peak;
}

void FemProblem::Impl::record_peak() {
  for (const auto& [key, value] : cases::curve_quantities(input.spec, disc.mesh, out.curve))
    out.summary.set(key, value); // one definition and one set of keys for both solvers
}

void FemProblem::Impl::record_reactions() {
  // Degree > 1: sum of K u - f over each condition's dofs (finish_high_order). Not on another
  // rank of a distributed run or for a MeshWithLoads (whose constraints are not the case's).
  if (!out.high_order_reactions.empty()) {
    for (std::size_t g = 0; g < disc.reaction_groups.size(); ++g)
      out.summary.set(disc.reaction_groups[g].key, out.high_order_reactions[g]);
    return;
  }
  if (out.u_node.empty() || disc.fe_high || disc.own || input.given_mesh) return;
  if (out.f_int_node.empty() && !disc.cells.empty()) { // a failure run: f_int of its final stresses
    dealii::Vector<double> f;
    internal_forces(out.cell_stress, f);
    out.f_int_node.resize(out.u_node.size());
    for (std::size_t i = 0; i < out.f_int_node.size(); ++i)
      out.f_int_node[i] = f[disc.node_dof[i]];
  }
  if (out.f_int_node.empty()) return;
  for (const auto& [key, value] :
       cases::reaction_quantities(input.spec, disc.mesh, out.f_int_node, disc.f_node))
    out.summary.set(key, value);
}

std::vector<cases::StressState> FemProblem::Impl::triangle_stresses() const {
  if (out.cell_stress.size() !=
      disc.mesh.triangles.size()) // rank 0 of a distributed run: P1, exact
    return cases::cst_stresses(input.spec, disc.mesh, out.u_node);
  std::vector<cases::StressState> ts(out.cell_stress.size());
  for (std::size_t c = 0; c < ts.size(); ++c) { // Vec4: xx, yy, zz, xy
    const Vec4& q = out.cell_stress[c];
    ts[c] = cases::stress_state(q[0], q[1], q[3], q[2]);
  }
  return ts;
}

void FemProblem::Impl::nodal_from(const dealii::Vector<double>& u) {
  out.u_node.assign(2 * disc.mesh.points.size(), 0.0);
  for (std::size_t i = 0; i < out.u_node.size(); ++i)
    out.u_node[i] = u[disc.node_dof[i]];
}

// ---- output_results ---------------------------------------------------------------------------

void FemProblem::Impl::output_results() {
  out.summary.set("threads", 1L);
  if (input.out_dir.empty()) return;
  std::filesystem::create_directories(input.out_dir);
  if (input.distributed) {
    mpi::collectively([&] {
      if (mpi::rank() == 0) write_files();
    });
  } else {
    write_files();
  }
}

void FemProblem::Impl::write_files() {
  io::write_file_atomic(input.out_dir + "/params.yaml", input.spec.effective_yaml);
  if (input.spec.outputs.fields) {
    const std::vector<cases::StressState> ts = triangle_stresses();
    const std::vector<cases::StressState> ps = cases::particle_average(disc.mesh, ts);
    cases::write_field_csv(input.out_dir + "/field.csv", disc.mesh, out.u_node, ps);
    cases::write_triangles_csv(input.out_dir + "/triangles.csv", disc.mesh, ts);
    write_vtu(ts, ps);
  }
  if (!out.curve.empty())
    io::write_curve(input.out_dir + "/curve.csv", out.curve,
                    cases::reaction_keys(disc.reaction_groups));
  out.summary.set("wall_seconds",
                  seconds_since(input.started)); // the whole run, its files included
  io::write_file_atomic(input.out_dir + "/summary.json", out.summary.to_json());
}

void FemProblem::Impl::write_vtu(const std::vector<cases::StressState>& triangle,
                                 const std::vector<cases::StressState>& particle) const {
  std::vector<double> failed(disc.mesh.triangles.size(), 0.0); // cell k is triangle k
  for (std::size_t c = 0; c < failed.size() && c < out.cell_state.size(); ++c)
    failed[c] = out.cell_state[c];
  std::vector<mesh::Field> cell_fields = {{"failed", 1, std::move(failed)}};
  if (!out.cell_rank.empty()) cell_fields.push_back({"rank", 1, out.cell_rank});
  cases::write_results_vtu(input.out_dir + "/mesh.vtu", disc.mesh,
                           {{"displacement", 2, out.u_node}}, std::move(cell_fields), triangle,
                           particle);
}

} // namespace psm::reference_fem

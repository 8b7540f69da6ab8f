// The elastic run at fem.degree 2 on deal.II's FE_SimplexP<2>(2)^2 (degree 3, and 2 on request:
// our own element, fem_elastic_lagrange.cpp), on the mesh's own triangles (affine cells, so the
// chords of an arc stay chords, as for the particles). The loads are the case's, integrated
// against the element's shape functions (cases::load_samples); a prescribed displacement holds
// at every support point of a boundary edge whose two particles its condition selects,
// evaluated there when it is an expression; the error norms use the same common/norms code as
// every other run, on the degree-k field (docs/verification.md). The part both elements share,
// from the solve to the reactions, is finish_high_order.
#include "common/cases/case_expressions.h"
#include "common/cases/exact.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <deal.II/fe/fe_values.h>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

namespace {

/// The affine map of a cell, x = v0 + J xi with the columns of J v1 - v0 and v2 - v0 (deal.II's
/// reference triangle (0,0), (1,0), (0,1)), and its inverse.
struct CellMap {
  double x0 = 0, y0 = 0;
  double inv[2][2]{}; ///< J^-1
  explicit CellMap(const dealii::TriaIterator<dealii::CellAccessor<2>>& cell) {
    const dealii::Point<2> v0 = cell->vertex(0), v1 = cell->vertex(1), v2 = cell->vertex(2);
    const double a = v1[0] - v0[0], b = v2[0] - v0[0], c = v1[1] - v0[1], d = v2[1] - v0[1];
    const double det = a * d - b * c;
    x0 = v0[0], y0 = v0[1];
    inv[0][0] = d / det, inv[0][1] = -b / det, inv[1][0] = -c / det, inv[1][1] = a / det;
  }
  dealii::Point<2> reference(double x, double y) const {
    const double dx = x - x0, dy = y - y0;
    return {inv[0][0] * dx + inv[0][1] * dy, inv[1][0] * dx + inv[1][1] * dy};
  }
  /// grad_x = J^-T grad_xi
  dealii::Tensor<1, 2> physical(const dealii::Tensor<1, 2>& g) const {
    dealii::Tensor<1, 2> out;
    out[0] = inv[0][0] * g[0] + inv[1][0] * g[1];
    out[1] = inv[0][1] * g[0] + inv[1][1] * g[1];
    return out;
  }
};

std::vector<CellMap> cell_maps(const dealii::DoFHandler<2>& dofs) {
  std::vector<CellMap> maps;
  for (const auto& cell : dofs.get_triangulation().active_cell_iterators())
    maps.emplace_back(cell);
  return maps;
}

/// The degree-k field on the mesh's triangles (cell t is triangle t, checked in setup_system),
/// for common/norms: displacement and strain at barycentric coordinates of the mesh triangle.
class FemSolution : public norms::DiscreteSolution {
public:
  FemSolution(const mesh::Mesh& mesh, const dealii::DoFHandler<2>& dofs,
              const dealii::FESystem<2>& fe, const dealii::Vector<double>& u)
      : mesh_(mesh), fe_(fe), maps_(cell_maps(dofs)) {
    std::vector<global_dof_index> local(fe.n_dofs_per_cell());
    values_.resize(mesh.triangles.size());
    for (const auto& cell : dofs.active_cell_iterators()) {
      cell->get_dof_indices(local);
      std::vector<double>& v = values_[cell->active_cell_index()];
      for (global_dof_index d : local)
        v.push_back(u[d]);
    }
  }
  Eigen::Vector2d displacement(int t, const std::array<double, 3>& bary) const override {
    const dealii::Point<2> xi = reference(t, bary);
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (unsigned int i = 0; i < fe_.n_dofs_per_cell(); ++i) {
      const unsigned int c = fe_.system_to_component_index(i).first;
      u[c] += values_[t][i] * fe_.shape_value_component(i, xi, c);
    }
    return u;
  }
  Eigen::Vector3d strain(int t, const std::array<double, 3>& bary) const override {
    const dealii::Point<2> xi = reference(t, bary);
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    for (unsigned int i = 0; i < fe_.n_dofs_per_cell(); ++i) {
      const unsigned int c = fe_.system_to_component_index(i).first;
      const dealii::Tensor<1, 2> g = maps_[t].physical(fe_.shape_grad_component(i, xi, c));
      // Eq. eps_xx = du_x/dx, eps_yy = du_y/dy, gamma_xy = du_x/dy + du_y/dx
      if (c == 0)
        e[0] += values_[t][i] * g[0], e[2] += values_[t][i] * g[1];
      else
        e[1] += values_[t][i] * g[1], e[2] += values_[t][i] * g[0];
    }
    return e;
  }
  int degree() const override { return static_cast<int>(fe_.degree); }

private:
  dealii::Point<2> reference(int t, const std::array<double, 3>& bary) const {
    double x = 0.0, y = 0.0;
    for (int i = 0; i < 3; ++i)
      x += bary[i] * mesh_.points[mesh_.triangles[t][i]].x,
          y += bary[i] * mesh_.points[mesh_.triangles[t][i]].y;
    return maps_[t].reference(x, y);
  }
  const mesh::Mesh& mesh_;
  const dealii::FESystem<2>& fe_;
  std::vector<CellMap> maps_;
  std::vector<std::vector<double>> values_; ///< the cell's dof values, local order
};

} // namespace

void FemProblem::Impl::setup_high_order() {
  const dealii::FESystem<2>& e = *disc.fe_high;
  const unsigned int n = e.n_dofs_per_cell();
  const std::vector<CellMap> maps = cell_maps(disc.dof_handler);
  std::vector<std::vector<global_dof_index>> cell_dofs(disc.triangulation.n_active_cells(),
                                                       std::vector<global_dof_index>(n));
  for (const auto& cell : disc.dof_handler.active_cell_iterators()) {
    std::vector<global_dof_index>& local = cell_dofs[cell->active_cell_index()];
    cell->get_dof_indices(local);
    for (unsigned int i = 0; i < n; ++i) {
      const auto [comp, base] = e.system_to_component_index(i);
      if (base < 3) disc.node_dof[2 * cell->vertex_index(base) + comp] = local[i]; // vertex dofs
    }
  }

  // f_i = sum over the load samples of f . phi_i(x): tractions by 6 Gauss points per edge (exact
  // to degree 11: a cubic shape function times a traction of degree up to 8), body forces by a
  // rule of degree 2 k + 4.
  sys.f_ext = 0.0;
  const int k = static_cast<int>(input.spec.fem.degree);
  for (const model::LoadSample& s : cases::load_samples(input.spec, disc.mesh, 6, 2 * k + 4)) {
    const dealii::Point<2> xi = maps[s.triangle].reference(s.x, s.y);
    const std::vector<global_dof_index>& local = cell_dofs[s.triangle];
    for (unsigned int i = 0; i < n; ++i) {
      const unsigned int c = e.system_to_component_index(i).first;
      sys.f_ext[local[i]] += (c == 0 ? s.fx : s.fy) * e.shape_value_component(i, xi, c);
    }
  }

  // The particles' own conditions (conflicts checked by build_constraints), then every other
  // support point of a boundary edge whose two particles one condition selects.
  prescribe_particles(disc.dof_handler.n_dofs());
  const std::vector<dealii::Point<2>>& unit = e.get_unit_support_points();
  for_each_condition([&](std::size_t b, const std::vector<char>& selected,
                         const cases::SpatialValue& ux, const cases::SpatialValue& uy) {
    for (const auto& cell : disc.dof_handler.active_cell_iterators())
      for (unsigned int f = 0; f < cell->n_faces(); ++f) {
        if (!cell->face(f)->at_boundary()) continue;
        const unsigned int a = cell->face(f)->vertex_index(0), z = cell->face(f)->vertex_index(1);
        if (!selected[a] || !selected[z]) continue;
        const dealii::Point<2> pa = cell->face(f)->vertex(0), pz = cell->face(f)->vertex(1);
        const double len = pa.distance(pz);
        const std::vector<global_dof_index>& local = cell_dofs[cell->active_cell_index()];
        for (unsigned int i = 0; i < n; ++i) {
          const auto [comp, base] = e.system_to_component_index(i);
          if (base < 3) continue; // the particles': above
          // The support point in x, y (the cell is affine); on the edge a-z or not.
          const dealii::Point<2>& r = unit[i];
          const dealii::Point<2> x = cell->vertex(0) + r[0] * (cell->vertex(1) - cell->vertex(0)) +
                                     r[1] * (cell->vertex(2) - cell->vertex(0));
          if (std::abs(x.distance(pa) + x.distance(pz) - len) > 1e-9 * len) continue;
          prescribe_edge_dof(b, local[i], static_cast<int>(comp), x[0], x[1], ux, uy);
        }
      }
  });
}

void FemProblem::Impl::for_each_condition(
    const std::function<void(std::size_t b, const std::vector<char>& selected,
                             const cases::SpatialValue& ux, const cases::SpatialValue& uy)>& body)
    const {
  for (std::size_t b = 0; b < input.spec.boundary_conditions.size(); ++b) {
    const cases::BoundaryCondition& bc = input.spec.boundary_conditions[b];
    const std::string key = "boundary_conditions." + std::to_string(b);
    std::vector<char> selected(disc.mesh.points.size(), 0);
    for (int node : cases::select_nodes(disc.mesh, bc.on, input.spec.file, key))
      selected[node] = 1;
    const cases::SpatialValue ux(input.spec, bc.ux, bc.ux_expression, key + ".ux");
    const cases::SpatialValue uy(input.spec, bc.uy, bc.uy_expression, key + ".uy");
    body(b, selected, ux, uy);
  }
}

void FemProblem::Impl::run_elastic_high_order() {
  const auto t0 = std::chrono::steady_clock::now();
  const dealii::FESystem<2>& e = *disc.fe_high;
  const unsigned int n = e.n_dofs_per_cell();
  // K = sum_cells int B^T D B t dA, exact for the affine cells with QGaussSimplex(k + 1).
  const dealii::QGaussSimplex<2> q(static_cast<unsigned int>(input.spec.fem.degree) + 1);
  dealii::FEValues<2> fv(disc.mapping, e, q, dealii::update_gradients | dealii::update_JxW_values);
  dealii::FullMatrix<double> k(n, n);
  std::vector<global_dof_index> local(n);
  std::vector<std::array<double, 3>> b(n); // the strain of each shape function (Voigt)
  const double thickness = input.spec.geometry.thickness;
  sys.matrix = 0.0;
  for (const auto& cell : disc.dof_handler.active_cell_iterators()) {
    fv.reinit(cell);
    cell->get_dof_indices(local);
    const Mat4& d = mat.cell_d[cell->active_cell_index()];
    k = 0.0;
    for (unsigned int p = 0; p < q.size(); ++p) {
      for (unsigned int i = 0; i < n; ++i) {
        const unsigned int c = e.system_to_component_index(i).first;
        const dealii::Tensor<1, 2> g = fv.shape_grad_component(i, p, c);
        b[i] = c == 0 ? std::array<double, 3>{g[0], 0.0, g[1]}
                      : std::array<double, 3>{0.0, g[1], g[0]};
      }
      add_btdb(b, d, fv.JxW(p) * thickness, k);
    }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        sys.matrix.add(local[i], local[j], k(i, j));
  }
  sys.timings.assemble += seconds_since(t0);
  dealii::SparseMatrix<double> stiffness(sys.sparsity); // K before the boundary values change it
  stiffness.copy_from(sys.matrix);
  sys.rhs = sys.f_ext;
  const double end = input.spec.loading.duration;
  const std::map<global_dof_index, double> values = prescribed_at(end);
  solve(values, sys.solution);

  finish_high_order(stiffness, values, FemSolution(disc.mesh, disc.dof_handler, e, sys.solution));
}

void add_btdb(const std::vector<std::array<double, 3>>& b, const Mat4& d, double w,
              dealii::FullMatrix<double>& k) {
  constexpr int r[3] = {0, 1, 3}; // Voigt rows of eps_xx, eps_yy, gamma_xy in Mat4
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::array<double, 3> db{}; // D B_i
    for (int a = 0; a < 3; ++a)
      db[a] = d[r[a]][0] * b[i][0] + d[r[a]][1] * b[i][1] + d[r[a]][3] * b[i][2];
    for (std::size_t j = 0; j < b.size(); ++j) // Eq. K_e = int B^T D B t dA
      k(j, i) += (b[j][0] * db[0] + b[j][1] * db[1] + b[j][2] * db[2]) * w;
  }
}

void FemProblem::Impl::prescribe_particles(std::size_t n_dofs) {
  disc.prescribed.clear();
  disc.velocity.clear();
  for (std::size_t j = 0; j < disc.constraints.dofs.size(); ++j) {
    const global_dof_index d = disc.node_dof[disc.constraints.dofs[j]];
    disc.prescribed[d] = disc.constraints.values[j];
    if (disc.constraints.velocities.size() > j && disc.constraints.velocities[j] != 0.0)
      disc.velocity[d] = disc.constraints.velocities[j];
  }
  disc.dof_group.assign(n_dofs, -1);
  for (std::size_t g = 0; g < disc.reaction_groups.size(); ++g)
    for (int d : disc.reaction_groups[g].dofs)
      disc.dof_group[disc.node_dof[d]] = static_cast<int>(g);
}

void FemProblem::Impl::prescribe_edge_dof(std::size_t condition, global_dof_index d, int comp,
                                          double x, double y, const cases::SpatialValue& ux,
                                          const cases::SpatialValue& uy) {
  if (disc.prescribed.count(d)) return; // the first condition's (the particles' included)
  const cases::BoundaryCondition& bc = input.spec.boundary_conditions[condition];
  if (comp == 0 && bc.has_ux) disc.prescribed[d] = ux(x, y);
  if (comp == 1 && bc.has_uy) disc.prescribed[d] = uy(x, y);
  if (comp == 0 && bc.has_vx) disc.prescribed[d] = 0.0, disc.velocity[d] = bc.vx;
  if (comp == 1 && bc.has_vy) disc.prescribed[d] = 0.0, disc.velocity[d] = bc.vy;
  if (disc.prescribed.count(d)) disc.dof_group[d] = reaction_group_of(condition, comp);
}

int FemProblem::Impl::reaction_group_of(std::size_t condition, int component) const {
  const cases::BoundaryCondition& bc = input.spec.boundary_conditions[condition];
  const std::string name =
      bc.on.where == "point" ? "point-" + std::to_string(condition) : bc.on.where;
  const std::string key = "reaction_" + name + (component == 0 ? "_x" : "_y"); // as reaction_groups
  for (std::size_t g = 0; g < disc.reaction_groups.size(); ++g)
    if (disc.reaction_groups[g].key == key) return static_cast<int>(g);
  return -1;
}

void FemProblem::Impl::finish_high_order(const dealii::SparseMatrix<double>& stiffness,
                                         const std::map<global_dof_index, double>& values,
                                         const norms::DiscreteSolution& field) {
  // The residual K u - f on the free dofs against |K u| (the reactions included).
  dealii::Vector<double> ku(sys.solution.size());
  stiffness.vmult(ku, sys.solution);
  double r2 = 0.0, f2 = 0.0;
  out.high_order_reactions.assign(disc.reaction_groups.size(), 0.0);
  for (std::size_t i = 0; i < ku.size(); ++i) {
    f2 += ku[i] * ku[i];
    if (!values.count(i))
      r2 += (ku[i] - sys.f_ext[i]) * (ku[i] - sys.f_ext[i]);
    else if (disc.dof_group[i] >= 0)
      out.high_order_reactions[disc.dof_group[i]] += ku[i] - sys.f_ext[i]; // f_int = f_ext + r
  }
  out.summary.set("method", std::string("static"));
  out.summary.set("static_relative_residual", f2 > 0 ? std::sqrt(r2 / f2) : 0.0);

  out.cell_stress.assign(disc.mesh.triangles.size(), Vec4{});
  for (std::size_t c = 0; c < out.cell_stress.size(); ++c) { // at the centroid
    const Eigen::Vector3d eps = field.strain(static_cast<int>(c), {1.0 / 3, 1.0 / 3, 1.0 / 3});
    out.cell_stress[c] = stress_of(mat.cell_d[c], Vec4{eps[0], eps[1], 0.0, eps[2]});
  }
  out.cell_state.assign(out.cell_stress.size(), 0.0);
  nodal_from(sys.solution);
  record_field_measures();
}

std::vector<std::pair<std::string, double>> FemProblem::Impl::high_order_norms() const {
  return cases::norm_quantities(
      input.spec, disc.mesh, FemSolution(disc.mesh, disc.dof_handler, *disc.fe_high, sys.solution));
}

} // namespace psm::reference_fem

// The elastic run on our own Lagrange triangle (lagrange_triangle.h): fem.degree 3, and 2 after
// FemProblem::use_own_element (checked equal to deal.II's FE_SimplexP<2>(2), test_high_order.cpp).
// As fem_elastic_high.cpp does for deal.II's element: the loads of cases::load_samples against
// the shape functions, the prescribed values at the nodes of every boundary edge whose two
// particles a condition selects (the first condition's), K = sum int B^T D B t dA, deal.II's
// sparse matrix and solve(), and finish_high_order for the residual, the reactions and the
// stresses. Dof 2 node + component; deal.II's dof_handler is not used.
#include "common/cases/case_expressions.h"
#include "common/cases/exact.h"
#include "common/norms/quadrature.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <chrono>
#include <cmath>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

namespace {

lagrange::AffineMap map_of(const mesh::Mesh& m, std::size_t t) {
  const std::array<int, 3>& n = m.triangles[t];
  return lagrange::AffineMap(m.points[n[0]], m.points[n[1]], m.points[n[2]]);
}

/// The degree-k field for common/norms: the barycentric coordinates of the norms are those of
/// the mesh's triangle, which are the element's own (its vertices in the mesh's order).
class LagrangeSolution : public norms::DiscreteSolution {
public:
  LagrangeSolution(const mesh::Mesh& mesh, const lagrange::LagrangeTriangle& e,
                   const lagrange::Numbering& nodes, const dealii::Vector<double>& u)
      : e_(e), nodes_(nodes), u_(u) {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      maps_.push_back(map_of(mesh, t));
  }
  Eigen::Vector2d displacement(int t, const std::array<double, 3>& bary) const override {
    const std::vector<double> v = e_.values(bary);
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (int i = 0; i < e_.n_nodes(); ++i) {
      const long n = nodes_.cell_nodes[t][i];
      u[0] += u_[2 * n] * v[i], u[1] += u_[2 * n + 1] * v[i]; // u_h = sum_i u_i phi_i
    }
    return u;
  }
  Eigen::Vector3d strain(int t, const std::array<double, 3>& bary) const override {
    const std::vector<std::array<double, 2>> g = e_.gradients(bary);
    Eigen::Vector3d eps = Eigen::Vector3d::Zero();
    for (int i = 0; i < e_.n_nodes(); ++i) {
      const long n = nodes_.cell_nodes[t][i];
      const std::array<double, 2> gx = maps_[t].physical(g[i]);
      const double ux = u_[2 * n], uy = u_[2 * n + 1];
      // Eq. eps_xx = du_x/dx, eps_yy = du_y/dy, gamma_xy = du_x/dy + du_y/dx
      eps[0] += ux * gx[0], eps[1] += uy * gx[1], eps[2] += ux * gx[1] + uy * gx[0];
    }
    return eps;
  }
  int degree() const override { return e_.degree(); }

private:
  const lagrange::LagrangeTriangle& e_;
  const lagrange::Numbering& nodes_;
  const dealii::Vector<double>& u_;
  std::vector<lagrange::AffineMap> maps_;
};

} // namespace

void FemProblem::Impl::setup_lagrange() {
  disc.own.emplace(static_cast<int>(input.spec.fem.degree));
  const lagrange::LagrangeTriangle& e = *disc.own;
  disc.own_nodes = lagrange::number_nodes(disc.mesh, e);
  const std::size_t n_dofs = 2 * static_cast<std::size_t>(disc.own_nodes.n_nodes);
  disc.node_dof.resize(2 * disc.mesh.points.size());
  for (std::size_t i = 0; i < disc.node_dof.size(); ++i)
    disc.node_dof[i] = i; // particles first
  dealii::DynamicSparsityPattern dsp(n_dofs);
  for (const std::vector<long>& cell : disc.own_nodes.cell_nodes)
    for (long a : cell)
      for (long b : cell)
        for (int ca = 0; ca < 2; ++ca)
          for (int cb = 0; cb < 2; ++cb)
            dsp.add(2 * a + ca, 2 * b + cb);
  sys.sparsity.copy_from(dsp);
  sys.matrix.reinit(sys.sparsity);
  sys.solution.reinit(n_dofs);
  sys.rhs.reinit(n_dofs);
  sys.f_ext.reinit(n_dofs);

  // f_i = sum over the load samples of f . phi_i(x), the same samples as fem_elastic_high.cpp.
  const int k = e.degree();
  for (const model::LoadSample& s : cases::load_samples(input.spec, disc.mesh, 6, 2 * k + 4)) {
    const std::vector<double> v =
        e.values(map_of(disc.mesh, static_cast<std::size_t>(s.triangle)).barycentric(s.x, s.y));
    const std::vector<long>& cell = disc.own_nodes.cell_nodes[s.triangle];
    for (int i = 0; i < e.n_nodes(); ++i)
      sys.f_ext[2 * cell[i]] += s.fx * v[i], sys.f_ext[2 * cell[i] + 1] += s.fy * v[i];
  }

  // The particles' own conditions (conflicts checked by build_constraints), then the nodes of
  // every boundary edge whose two particles one condition selects.
  prescribe_particles(n_dofs);
  const std::vector<mesh::BoundaryEdge> boundary = mesh::boundary_edges(disc.mesh);
  for_each_condition([&](std::size_t b, const std::vector<char>& selected,
                         const cases::SpatialValue& ux, const cases::SpatialValue& uy) {
    for (const mesh::BoundaryEdge& edge : boundary) {
      if (!selected[edge.a] || !selected[edge.b]) continue;
      for (long n : disc.own_nodes.edge_nodes(edge.a, edge.b)) {
        const mesh::Point& x = disc.own_nodes.points[static_cast<std::size_t>(n)];
        for (int comp = 0; comp < 2; ++comp)
          prescribe_edge_dof(b, 2 * n + comp, comp, x.x, x.y, ux, uy);
      }
    }
  });
  describe_setup(static_cast<long>(n_dofs));
}

void FemProblem::Impl::run_elastic_lagrange() {
  const auto t0 = std::chrono::steady_clock::now();
  const lagrange::LagrangeTriangle& e = *disc.own;
  const int n = e.n_nodes();
  // K = sum_cells int B^T D B t dA: B^T D B is of degree 2 (k - 1) <= 4 on an affine cell, and
  // the degree-6 rule integrates it exactly; the reference gradients are the same on every cell.
  const norms::TriangleRule& rule = norms::triangle_rule_degree6();
  std::vector<std::vector<std::array<double, 2>>> reference;
  for (const std::array<double, 3>& l : rule.points)
    reference.push_back(e.gradients(l));
  dealii::FullMatrix<double> k(2 * n, 2 * n);
  std::vector<global_dof_index> local(2 * n);
  std::vector<std::array<double, 3>> b(2 * n); // the strain of each shape function (Voigt)
  const double thickness = input.spec.geometry.thickness;
  sys.matrix = 0.0;
  for (std::size_t t = 0; t < disc.mesh.triangles.size(); ++t) {
    const lagrange::AffineMap map = map_of(disc.mesh, t);
    const double area = 0.5 * std::abs(map.det);
    for (int i = 0; i < n; ++i)
      local[2 * i] = 2 * disc.own_nodes.cell_nodes[t][i], local[2 * i + 1] = local[2 * i] + 1;
    k = 0.0;
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      for (int i = 0; i < n; ++i) {
        const std::array<double, 2> g = map.physical(reference[q][i]);
        b[2 * i] = {g[0], 0.0, g[1]};
        b[2 * i + 1] = {0.0, g[1], g[0]};
      }
      add_btdb(b, mat.cell_d[t], rule.weights[q] * area * thickness, k);
    }
    sys.matrix.add(local, k);
  }
  sys.timings.assemble += seconds_since(t0);
  dealii::SparseMatrix<double> stiffness(sys.sparsity); // K before the boundary values change it
  stiffness.copy_from(sys.matrix);
  sys.rhs = sys.f_ext;
  const std::map<global_dof_index, double> values = prescribed_at(input.spec.loading.duration);
  solve(values, sys.solution);
  finish_high_order(stiffness, values,
                    LagrangeSolution(disc.mesh, e, disc.own_nodes, sys.solution));
}

std::vector<std::pair<std::string, double>> FemProblem::Impl::lagrange_norms() const {
  return cases::norm_quantities(
      input.spec, disc.mesh, LagrangeSolution(disc.mesh, *disc.own, disc.own_nodes, sys.solution));
}

} // namespace psm::reference_fem

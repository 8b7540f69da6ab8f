#include "common/norms/error_norms.h"

#include "common/norms/quadrature.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace psm::norms {

namespace {

/// Gradients of the P1 shape functions of triangle t: dN_i/dx = b_i / (2A), dN_i/dy = c_i / (2A)
/// with b_i = y_j - y_k, c_i = x_k - x_j (i, j, k cyclic).
void shape_gradients(const mesh::Mesh& m, int t, std::array<double, 3>& dx,
                     std::array<double, 3>& dy) {
  const std::array<int, 3>& n = m.triangles[t];
  const double two_a = 2.0 * m.signed_area(t);
  for (int i = 0; i < 3; ++i) {
    const mesh::Point& pj = m.points[n[(i + 1) % 3]];
    const mesh::Point& pk = m.points[n[(i + 2) % 3]];
    dx[i] = (pj.y - pk.y) / two_a;
    dy[i] = (pk.x - pj.x) / two_a;
  }
}

mesh::Point point_at(const mesh::Mesh& m, int t, const std::array<double, 3>& bary) {
  mesh::Point p{0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    p.x += bary[i] * m.points[m.triangles[t][i]].x;
    p.y += bary[i] * m.points[m.triangles[t][i]].y;
  }
  return p;
}

} // namespace

P1Solution::P1Solution(const mesh::Mesh& mesh, const std::vector<double>& u) : mesh_(mesh), u_(u) {
  if (u.size() != 2 * mesh.points.size())
    throw std::invalid_argument("P1Solution: " + std::to_string(u.size()) + " values for " +
                                std::to_string(mesh.points.size()) + " nodes");
}

Eigen::Vector2d P1Solution::displacement(int t, const std::array<double, 3>& bary) const {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (int i = 0; i < 3; ++i) {
    const int n = mesh_.triangles[t][i];
    v += bary[i] * Eigen::Vector2d(u_[2 * n], u_[2 * n + 1]); // u_h = sum N_i u_i, N_i = l_i
  }
  return v;
}

Eigen::Vector3d P1Solution::strain(int t, const std::array<double, 3>& /*bary*/) const {
  std::array<double, 3> dx{}, dy{};
  shape_gradients(mesh_, t, dx, dy);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const int n = mesh_.triangles[t][i];
    const double ux = u_[2 * n], uy = u_[2 * n + 1];
    e[0] += dx[i] * ux;              // e_xx = du_x/dx
    e[1] += dy[i] * uy;              // e_yy = du_y/dy
    e[2] += dy[i] * ux + dx[i] * uy; // gamma_xy = du_x/dy + du_y/dx
  }
  return e;
}

const Eigen::Matrix3d& elasticity_of(const mesh::Mesh& mesh,
                                     const std::vector<Eigen::Matrix3d>& region_d, int t) {
  const int r = mesh.region.empty() ? 0 : mesh.region[t];
  if (r < 0 || r >= static_cast<int>(region_d.size()))
    throw std::invalid_argument("error norms: triangle " + std::to_string(t) + " is in region " +
                                std::to_string(r) + ", which has no elasticity matrix");
  return region_d[r];
}

ErrorNorms error_norms(const mesh::Mesh& mesh, const DiscreteSolution& uh,
                       const std::vector<Eigen::Matrix3d>& region_d, const ExactSolution& exact) {
  const TriangleRule rule = triangle_rule(std::max(6, 2 * uh.degree() + 4));
  double l2_error = 0.0, l2_exact = 0.0, energy_error = 0.0, energy_exact = 0.0;
  for (int t = 0; t < mesh.n_triangles(); ++t) {
    const Eigen::Matrix3d& d = elasticity_of(mesh, region_d, t);
    const Eigen::Matrix3d compliance = d.inverse();
    const double area = std::abs(mesh.signed_area(t));
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const mesh::Point p = point_at(mesh, t, rule.points[q]);
      const double w = rule.weights[q] * area;
      const Eigen::Vector2d u = exact.displacement(p.x, p.y);
      const Eigen::Vector2d du = u - uh.displacement(t, rule.points[q]);
      const Eigen::Vector3d sigma = exact.stress(p.x, p.y);
      const Eigen::Vector3d eps = compliance * sigma; // eps = D^-1 sigma
      const Eigen::Vector3d deps = eps - uh.strain(t, rule.points[q]);
      l2_error += w * du.squaredNorm();
      l2_exact += w * u.squaredNorm();
      energy_error += w * deps.dot(d * deps); // (eps - eps_h) . D (eps - eps_h)
      energy_exact += w * eps.dot(sigma);
    }
  }
  return {std::sqrt(l2_error), std::sqrt(l2_exact), std::sqrt(energy_error),
          std::sqrt(energy_exact)};
}

PointStress point_stress(const mesh::Mesh& mesh, const DiscreteSolution& uh,
                         const std::vector<Eigen::Matrix3d>& region_d, const ExactSolution& exact,
                         double x, double y) {
  PointStress s;
  s.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < mesh.n_points(); ++i) {
    const double d = std::hypot(mesh.points[i].x - x, mesh.points[i].y - y);
    if (d < s.distance) s.distance = d, s.node = i;
  }
  if (s.node < 0) throw std::invalid_argument("point_stress: the mesh has no particle");
  s.computed.setZero();
  double area = 0.0;
  for (int t = 0; t < mesh.n_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[t][k] == s.node) {
        std::array<double, 3> bary{0.0, 0.0, 0.0};
        bary[k] = 1.0; // the particle's own corner
        const double a = std::abs(mesh.signed_area(t));
        s.computed += a * (elasticity_of(mesh, region_d, t) * uh.strain(t, bary));
        area += a;
      }
  s.computed /= area;
  const mesh::Point& p = mesh.points[s.node];
  s.exact = exact.stress(p.x, p.y);
  return s;
}

} // namespace psm::norms

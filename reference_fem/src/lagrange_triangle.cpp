#include "reference_fem/src/lagrange_triangle.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace psm::reference_fem::lagrange {

namespace {

/// P_a(l) = prod_{m < a} (k l - m) / (m + 1) and its derivative, the factor of one barycentric
/// coordinate in phi_alpha (1 and 0 for a = 0).
std::pair<double, double> factor(int k, int a, double l) {
  double value = 1.0, slope = 0.0;
  for (int m = 0; m < a; ++m) {
    const double f = (k * l - m) / (m + 1), df = static_cast<double>(k) / (m + 1);
    slope = slope * f + value * df; // product rule
    value *= f;
  }
  return {value, slope};
}

} // namespace

LagrangeTriangle::LagrangeTriangle(int degree) : degree_(degree) {
  if (degree < 1 || degree > 3)
    throw std::invalid_argument("LagrangeTriangle: degree " + std::to_string(degree) +
                                " (valid: 1 to 3)");
  const int k = degree;
  lattice_ = {{k, 0, 0}, {0, k, 0}, {0, 0, k}};
  for (int j = 1; j < k; ++j)
    lattice_.push_back({k - j, j, 0}); // edge 0 -> 1
  for (int j = 1; j < k; ++j)
    lattice_.push_back({0, k - j, j}); // edge 1 -> 2
  for (int j = 1; j < k; ++j)
    lattice_.push_back({j, 0, k - j}); // edge 2 -> 0
  for (int a1 = 1; a1 < k; ++a1)
    for (int a2 = 1; a1 + a2 < k; ++a2)
      lattice_.push_back({k - a1 - a2, a1, a2});
}

std::array<double, 3> LagrangeTriangle::node_barycentric(int n) const {
  const std::array<int, 3>& a = lattice_[n];
  const double k = degree_;
  return {a[0] / k, a[1] / k, a[2] / k};
}

std::vector<double> LagrangeTriangle::values(const std::array<double, 3>& l) const {
  std::vector<double> v(lattice_.size());
  for (std::size_t n = 0; n < lattice_.size(); ++n) {
    double p = 1.0;
    for (int j = 0; j < 3; ++j)
      p *= factor(degree_, lattice_[n][j], l[j]).first;
    v[n] = p; // phi_alpha = prod_j P_{a_j}(l_j)
  }
  return v;
}

std::vector<std::array<double, 2>>
LagrangeTriangle::gradients(const std::array<double, 3>& l) const {
  std::vector<std::array<double, 2>> g(lattice_.size());
  for (std::size_t n = 0; n < lattice_.size(); ++n) {
    std::array<std::pair<double, double>, 3> f;
    for (int j = 0; j < 3; ++j)
      f[j] = factor(degree_, lattice_[n][j], l[j]);
    const double d0 = f[0].second * f[1].first * f[2].first; // d phi / d l_j
    const double d1 = f[0].first * f[1].second * f[2].first;
    const double d2 = f[0].first * f[1].first * f[2].second;
    g[n] = {d1 - d0, d2 - d0}; // l0 = 1 - xi - eta, l1 = xi, l2 = eta
  }
  return g;
}

AffineMap::AffineMap(const mesh::Point& p0, const mesh::Point& p1, const mesh::Point& p2)
    : x0(p0.x), y0(p0.y) {
  jac[0][0] = p1.x - p0.x, jac[0][1] = p2.x - p0.x;
  jac[1][0] = p1.y - p0.y, jac[1][1] = p2.y - p0.y;
  det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
  if (det == 0.0) throw std::invalid_argument("AffineMap: a degenerate triangle");
  inv[0][0] = jac[1][1] / det, inv[0][1] = -jac[0][1] / det;
  inv[1][0] = -jac[1][0] / det, inv[1][1] = jac[0][0] / det;
}

std::array<double, 2> AffineMap::physical(const std::array<double, 2>& g) const {
  return {inv[0][0] * g[0] + inv[1][0] * g[1], inv[0][1] * g[0] + inv[1][1] * g[1]};
}

std::array<double, 3> AffineMap::barycentric(double x, double y) const {
  const double dx = x - x0, dy = y - y0;
  const double xi = inv[0][0] * dx + inv[0][1] * dy, eta = inv[1][0] * dx + inv[1][1] * dy;
  return {1.0 - xi - eta, xi, eta};
}

std::vector<long> Numbering::edge_nodes(int a, int b) const {
  if (degree == 1) return {};
  const long first = edge_first.at({std::min(a, b), std::max(a, b)});
  std::vector<long> nodes;
  for (int j = 0; j < degree - 1; ++j)
    nodes.push_back(first + j);
  if (a > b) std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

Numbering number_nodes(const mesh::Mesh& mesh, const LagrangeTriangle& element) {
  Numbering out;
  const int k = element.degree();
  out.degree = k;
  out.points = mesh.points;
  long next = mesh.n_points();
  const std::array<std::array<int, 2>, 3> edges{{{0, 1}, {1, 2}, {2, 0}}};
  for (const std::array<int, 3>& tri : mesh.triangles)
    for (const std::array<int, 2>& e : edges) {
      const std::pair<int, int> key{std::min(tri[e[0]], tri[e[1]]), std::max(tri[e[0]], tri[e[1]])};
      if (k > 1 && out.edge_first.emplace(key, next).second) next += k - 1;
    }
  const int n_interior = (k - 1) * (k - 2) / 2;
  out.cell_nodes.reserve(mesh.triangles.size());
  for (const std::array<int, 3>& tri : mesh.triangles) {
    std::vector<long> nodes(tri.begin(), tri.end());
    for (const std::array<int, 2>& e : edges)
      for (long n : out.edge_nodes(tri[e[0]], tri[e[1]]))
        nodes.push_back(n);
    for (int j = 0; j < n_interior; ++j)
      nodes.push_back(next++);
    out.cell_nodes.push_back(std::move(nodes));
  }
  out.n_nodes = next;
  out.points.resize(static_cast<std::size_t>(next));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int n = 3; n < element.n_nodes(); ++n) { // x = sum_i l_i p_i
      const std::array<double, 3> l = element.node_barycentric(n);
      mesh::Point q{0.0, 0.0};
      for (int i = 0; i < 3; ++i)
        q.x += l[i] * mesh.points[mesh.triangles[t][i]].x,
            q.y += l[i] * mesh.points[mesh.triangles[t][i]].y;
      out.points[static_cast<std::size_t>(out.cell_nodes[t][n])] = q;
    }
  return out;
}

} // namespace psm::reference_fem::lagrange

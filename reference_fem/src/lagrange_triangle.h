#pragma once
// Our own Lagrange triangle of degree k = 1, 2, 3 (docs/verification.md, "The FEM at higher
// order"): the shape functions on the barycentric lattice, their gradients, the global
// numbering of the nodes of a mesh and the affine map of each triangle. No deal.II: fem.degree 3
// runs on it because deal.II 9.4.1's FE_SimplexP<2>(3) cannot be constructed, and it is checked
// against deal.II's FE_SimplexP<2>(2) at degree 2 (reference_fem/tests/test_lagrange_triangle.cpp,
// test_high_order.cpp).
#include "common/mesh/mesh.h"

#include <array>
#include <map>
#include <utility>
#include <vector>

namespace psm::reference_fem::lagrange {

/// The Lagrange triangle of degree k on the reference triangle (0,0), (1,0), (0,1), with the
/// barycentric coordinates l0 = 1 - xi - eta, l1 = xi, l2 = eta. Node n sits at the lattice point
/// alpha / k (alpha = (a0, a1, a2), a0 + a1 + a2 = k), and its shape function is
///   phi_alpha = prod_j prod_{m < a_j} (k l_j - m) / (m + 1)
/// (1 at its own node, 0 at every other lattice point). Local order: the vertices 0, 1, 2; the
/// k - 1 nodes of edge 0-1, then of 1-2, then of 2-0, each from its first vertex to its second;
/// then the (k - 1)(k - 2) / 2 interior nodes.
class LagrangeTriangle {
public:
  explicit LagrangeTriangle(int degree); ///< 1 to 3; std::invalid_argument otherwise
  int degree() const { return degree_; }
  int n_nodes() const { return static_cast<int>(lattice_.size()); } ///< (k + 1)(k + 2) / 2
  /// The lattice point alpha of node n (its barycentric coordinates times k).
  const std::array<int, 3>& lattice(int n) const { return lattice_[n]; }
  /// The barycentric coordinates of node n.
  std::array<double, 3> node_barycentric(int n) const;
  /// All shape functions at the barycentric coordinates l (n_nodes values).
  std::vector<double> values(const std::array<double, 3>& l) const;
  /// Their gradients in the reference coordinates (d/dxi, d/deta per node).
  std::vector<std::array<double, 2>> gradients(const std::array<double, 3>& l) const;

private:
  int degree_;
  std::vector<std::array<int, 3>> lattice_;
};

/// The affine map of a triangle, x = x0 + J xi with the columns of J p1 - p0 and p2 - p0 (p_i its
/// vertices in the mesh's order), and J^-T for the gradients.
struct AffineMap {
  AffineMap(const mesh::Point& p0, const mesh::Point& p1, const mesh::Point& p2);
  double x0, y0;
  double jac[2][2]; ///< J
  double inv[2][2]; ///< J^-1
  double det;       ///< det J = 2 * signed area
  /// grad_x = J^-T grad_xi.
  std::array<double, 2> physical(const std::array<double, 2>& g) const;
  /// The barycentric coordinates of the point x, y.
  std::array<double, 3> barycentric(double x, double y) const;
};

/// The global nodes of a degree-k field on a mesh: node i < n_points is particle i, then k - 1
/// nodes per edge (ordered from the lower to the higher particle index, so that the two
/// triangles of an edge agree), then (k - 1)(k - 2) / 2 per triangle. Dof 2 node + component.
struct Numbering {
  int degree = 1;
  long n_nodes = 0;
  std::vector<std::vector<long>> cell_nodes; ///< per triangle, in the element's local order
  std::vector<mesh::Point> points;           ///< position of each node
  /// The k - 1 nodes of the edge a-b in the order from a to b (std::out_of_range: no such edge).
  std::vector<long> edge_nodes(int a, int b) const;

  std::map<std::pair<int, int>, long> edge_first; ///< (lower, higher) -> its first node
};
Numbering number_nodes(const mesh::Mesh& mesh, const LagrangeTriangle& element);

} // namespace psm::reference_fem::lagrange

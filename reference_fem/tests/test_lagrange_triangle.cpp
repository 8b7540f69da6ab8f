// Our own Lagrange triangle (reference_fem/src/lagrange_triangle.h), without deal.II: the
// Kronecker property, the partition of unity, the gradients against finite differences, the
// reproduction of every polynomial of its degree, and a global numbering on which two triangles
// agree about their shared edge.
#include "reference_fem/src/lagrange_triangle.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace psm::reference_fem::lagrange {
namespace {

std::array<double, 3> bary(double xi, double eta) {
  return {1.0 - xi - eta, xi, eta};
}

// Points inside the reference triangle, from a fixed seed.
std::vector<std::array<double, 3>> sample_points(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> out;
  while (static_cast<int>(out.size()) < n) {
    const double xi = u(rng), eta = u(rng);
    if (xi + eta < 1.0) out.push_back(bary(xi, eta));
  }
  return out;
}

class Degrees : public ::testing::TestWithParam<int> {};

// Requirement: phi_i(x_j) = delta_ij at the (k + 1)(k + 2) / 2 lattice nodes, the vertices first.
TEST_P(Degrees, KroneckerAtTheNodes) {
  const LagrangeTriangle e(GetParam());
  const int k = GetParam();
  ASSERT_EQ(e.n_nodes(), (k + 1) * (k + 2) / 2);
  EXPECT_EQ(e.node_barycentric(1)[1], 1.0); // vertex 1 is (1, 0)
  for (int j = 0; j < e.n_nodes(); ++j) {
    const std::vector<double> v = e.values(e.node_barycentric(j));
    for (int i = 0; i < e.n_nodes(); ++i)
      EXPECT_NEAR(v[i], i == j ? 1.0 : 0.0, 1e-14) << i << " " << j;
  }
}

// Requirement: sum_i phi_i = 1 and sum_i grad phi_i = 0 everywhere.
TEST_P(Degrees, PartitionOfUnity) {
  const LagrangeTriangle e(GetParam());
  for (const std::array<double, 3>& l : sample_points(20)) {
    double s = 0.0, gx = 0.0, gy = 0.0;
    for (double v : e.values(l))
      s += v;
    for (const std::array<double, 2>& g : e.gradients(l))
      gx += g[0], gy += g[1];
    EXPECT_NEAR(s, 1.0, 1e-14);
    EXPECT_NEAR(gx, 0.0, 1e-12);
    EXPECT_NEAR(gy, 0.0, 1e-12);
  }
}

// Requirement: the gradients are those of the values (central differences, h = 1e-6).
TEST_P(Degrees, GradientsMatchFiniteDifferences) {
  const LagrangeTriangle e(GetParam());
  const double h = 1e-6;
  for (const std::array<double, 3>& l : sample_points(10)) {
    const double xi = l[1], eta = l[2];
    const std::vector<std::array<double, 2>> g = e.gradients(l);
    const std::vector<double> xp = e.values(bary(xi + h, eta)), xm = e.values(bary(xi - h, eta));
    const std::vector<double> yp = e.values(bary(xi, eta + h)), ym = e.values(bary(xi, eta - h));
    for (int i = 0; i < e.n_nodes(); ++i) {
      EXPECT_NEAR(g[i][0], (xp[i] - xm[i]) / (2 * h), 1e-7) << i;
      EXPECT_NEAR(g[i][1], (yp[i] - ym[i]) / (2 * h), 1e-7) << i;
    }
  }
}

// Requirement: the interpolant of every monomial xi^a eta^b, a + b <= k, is the monomial itself
// (values and gradients), and a monomial of degree k + 1 is not.
TEST_P(Degrees, ReproducesEveryPolynomialOfItsDegree) {
  const int k = GetParam();
  const LagrangeTriangle e(k);
  for (int a = 0; a <= k + 1; ++a)
    for (int b = 0; a + b <= k + 1; ++b) {
      const auto p = [&](double xi, double eta) { return std::pow(xi, a) * std::pow(eta, b); };
      std::vector<double> nodal(e.n_nodes());
      for (int i = 0; i < e.n_nodes(); ++i)
        nodal[i] = p(e.node_barycentric(i)[1], e.node_barycentric(i)[2]);
      double worst = 0.0;
      for (const std::array<double, 3>& l : sample_points(10)) {
        const std::vector<double> v = e.values(l);
        const std::vector<std::array<double, 2>> g = e.gradients(l);
        double u = 0.0, ux = 0.0;
        for (int i = 0; i < e.n_nodes(); ++i)
          u += nodal[i] * v[i], ux += nodal[i] * g[i][0];
        const double exact_x = a == 0 ? 0.0 : a * std::pow(l[1], a - 1) * std::pow(l[2], b);
        worst = std::max({worst, std::abs(u - p(l[1], l[2])), std::abs(ux - exact_x)});
      }
      if (a + b <= k)
        EXPECT_LT(worst, 1e-12) << "xi^" << a << " eta^" << b;
      else
        EXPECT_GT(worst, 1e-5) << "xi^" << a << " eta^" << b;
    }
}

INSTANTIATE_TEST_SUITE_P(Lagrange, Degrees, ::testing::Values(1, 2, 3));

// A unit square split along its diagonal 0-2, the second triangle listed from another vertex so
// that the shared edge runs 2 -> 0 in the first one's local order and 0 -> 2 in the second's.
mesh::Mesh two_triangles() {
  mesh::Mesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {{0, 1, 2}, {2, 3, 0}};
  return m;
}

// Requirement: a degree-k numbering has the particles first, k - 1 nodes per edge and
// (k - 1)(k - 2) / 2 per triangle; every node of every triangle is at the position its local
// lattice point maps to (the shared edge's nodes agree from both sides), and edge_nodes runs
// from its first particle to its second.
TEST(LagrangeNumbering, TwoTrianglesAgreeOnTheirEdge) {
  for (int k = 1; k <= 3; ++k) {
    const LagrangeTriangle e(k);
    const mesh::Mesh m = two_triangles();
    const Numbering n = number_nodes(m, e);
    EXPECT_EQ(n.n_nodes, 4 + 5 * (k - 1) + 2 * (k - 1) * (k - 2) / 2) << k;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      ASSERT_EQ(static_cast<int>(n.cell_nodes[t].size()), e.n_nodes());
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(n.cell_nodes[t][i], m.triangles[t][i]);
      for (int i = 0; i < e.n_nodes(); ++i) {
        const std::array<double, 3> l = e.node_barycentric(i);
        double x = 0.0, y = 0.0;
        for (int v = 0; v < 3; ++v)
          x += l[v] * m.points[m.triangles[t][v]].x, y += l[v] * m.points[m.triangles[t][v]].y;
        const mesh::Point& q = n.points[static_cast<std::size_t>(n.cell_nodes[t][i])];
        EXPECT_NEAR(q.x, x, 1e-15) << "k " << k << " triangle " << t << " node " << i;
        EXPECT_NEAR(q.y, y, 1e-15) << "k " << k << " triangle " << t << " node " << i;
      }
    }
    if (k == 3) { // the diagonal from particle 2 to 0: x = 2/3 then 1/3
      const std::vector<long> d = n.edge_nodes(2, 0);
      ASSERT_EQ(d.size(), 2u);
      EXPECT_NEAR(n.points[static_cast<std::size_t>(d[0])].x, 2.0 / 3.0, 1e-15);
      EXPECT_NEAR(n.points[static_cast<std::size_t>(d[1])].x, 1.0 / 3.0, 1e-15);
      EXPECT_EQ(n.edge_nodes(0, 2), std::vector<long>({d[1], d[0]}));
    }
  }
}

// Requirement: the affine map takes the vertices to barycentric unit vectors and J^-T maps the
// reference gradient of x (the gradient of xi, eta) to that of the physical coordinates.
TEST(LagrangeAffineMap, VerticesAndGradients) {
  const mesh::Point p0{0.2, 0.1}, p1{1.3, 0.4}, p2{0.5, 0.9};
  const AffineMap a(p0, p1, p2);
  const std::array<double, 3> l1 = a.barycentric(p1.x, p1.y);
  EXPECT_NEAR(l1[0], 0.0, 1e-15);
  EXPECT_NEAR(l1[1], 1.0, 1e-15);
  EXPECT_NEAR(l1[2], 0.0, 1e-15);
  // x(xi, eta) = x0 + (p1 - p0) xi + (p2 - p0) eta: its reference gradient maps to (1, 0)
  const std::array<double, 2> gx = a.physical({p1.x - p0.x, p2.x - p0.x});
  EXPECT_NEAR(gx[0], 1.0, 1e-14);
  EXPECT_NEAR(gx[1], 0.0, 1e-14);
  EXPECT_NEAR(a.det, 1.1 * 0.8 - 0.3 * 0.3, 1e-15); // twice the area
  EXPECT_THROW(LagrangeTriangle(4), std::invalid_argument);
}

} // namespace
} // namespace psm::reference_fem::lagrange

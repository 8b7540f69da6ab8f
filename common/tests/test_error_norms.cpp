// The error norms against a closed form (common/norms): zero for a field the elements hold
// exactly, the closed-form value for a quadratic field interpolated by P1.
#include "common/norms/error_norms.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace psm::norms {
namespace {

/// The unit square in n x n squares of side h = 1/n, each cut along a diagonal (alternating),
/// counter-clockwise; interior nodes moved by up to `jitter` h.
mesh::Mesh grid(int n, double jitter = 0.0) {
  mesh::Mesh m;
  const double h = 1.0 / n;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter * h, jitter * h);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && j > 0 && i < n && j < n;
      m.points.push_back({i * h + (interior ? u(rng) : 0.0), j * h + (interior ? u(rng) : 0.0)});
    }
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  return m;
}

Eigen::Matrix3d plane_stress(double e, double nu) {
  Eigen::Matrix3d d;
  const double f = e / (1 - nu * nu);
  d << f, f * nu, 0, f * nu, f, 0, 0, 0, f * (1 - nu) / 2;
  return d;
}

/// u = (x^2, 0), or a linear field: the displacement and D eps(u).
class Field : public ExactSolution {
public:
  Field(bool quadratic, const Eigen::Matrix3d& d) : quadratic_(quadratic), d_(d) {}
  Eigen::Vector2d displacement(double x, double y) const override {
    if (quadratic_) return {x * x, 0.0};
    return {1e-3 + 2e-3 * x - 1e-3 * y, -5e-4 + 3e-3 * x + 4e-3 * y};
  }
  Eigen::Vector3d stress(double x, double /*y*/) const override {
    const Eigen::Vector3d eps =
        quadratic_ ? Eigen::Vector3d(2 * x, 0, 0) : Eigen::Vector3d(2e-3, 4e-3, -1e-3 + 3e-3);
    return d_ * eps;
  }

private:
  bool quadratic_;
  Eigen::Matrix3d d_;
};

std::vector<double> nodal(const mesh::Mesh& m, const ExactSolution& f) {
  std::vector<double> u;
  for (const mesh::Point& p : m.points) {
    const Eigen::Vector2d v = f.displacement(p.x, p.y);
    u.push_back(v[0]);
    u.push_back(v[1]);
  }
  return u;
}

// Requirement: a linear displacement field shall have zero error in both norms and at a point
// (to round-off), on a distorted mesh too.
TEST(ErrorNorms, LinearFieldHasNoError) {
  const std::vector<Eigen::Matrix3d> d = {plane_stress(38e9, 0.23)};
  const Field f(false, d[0]);
  for (double jitter : {0.0, 0.3}) {
    const mesh::Mesh m = grid(8, jitter);
    const std::vector<double> u = nodal(m, f);
    const ErrorNorms e = error_norms(m, P1Solution(m, u), d, f);
    EXPECT_LT(e.l2_error, 1e-15 * e.l2_exact) << jitter;
    EXPECT_LT(e.energy_error, 1e-13 * e.energy_exact) << jitter;
    EXPECT_GT(e.l2_exact, 1e-3);
    const PointStress p = point_stress(m, P1Solution(m, u), d, f, 0.52, 0.49);
    EXPECT_LT((p.computed - p.exact).norm(), 1e-12 * p.exact.norm());
    EXPECT_LE(p.distance, std::hypot(0.02, 0.01) + 0.3 / 8 * std::sqrt(2.0));
  }
}

// Requirement: the P1 interpolant of u = (x^2, 0) on the grid of right triangles of legs h shall
// have the closed-form errors ||u - I_h u|| = h^2 / sqrt(30) (each triangle: h^6 / 60) and
// ||u - I_h u||_E = h sqrt(D11 / 3) (each triangle: D11 h^4 / 6), at h = 1/4, 1/8, 1/16.
TEST(ErrorNorms, QuadraticFieldInterpolatedByP1HasTheClosedFormError) {
  const std::vector<Eigen::Matrix3d> d = {plane_stress(2.0, 0.25)};
  const Field f(true, d[0]);
  for (int n : {4, 8, 16}) {
    const double h = 1.0 / n;
    const mesh::Mesh m = grid(n);
    const std::vector<double> u = nodal(m, f);
    const ErrorNorms e = error_norms(m, P1Solution(m, u), d, f);
    EXPECT_NEAR(e.l2_error, h * h / std::sqrt(30.0), 1e-13) << n;
    EXPECT_NEAR(e.energy_error, h * std::sqrt(d[0](0, 0) / 3.0), 1e-12) << n;
    EXPECT_NEAR(e.l2_exact, std::sqrt(1.0 / 5.0), 1e-14);                  // int_0^1 x^4 dx
    EXPECT_NEAR(e.energy_exact, std::sqrt(4.0 * d[0](0, 0) / 3.0), 1e-12); // int D11 (2x)^2
  }
}

// Requirement: the elements' own error shall count: a solution off the interpolant by a
// constant c has an L2 error of at least |c| (area 1).
TEST(ErrorNorms, ShiftedSolutionHasItsError) {
  const std::vector<Eigen::Matrix3d> d = {plane_stress(1.0, 0.0)};
  const Field f(false, d[0]);
  const mesh::Mesh m = grid(4);
  std::vector<double> u = nodal(m, f);
  for (std::size_t i = 0; i < u.size(); i += 2)
    u[i] += 0.01;
  const ErrorNorms e = error_norms(m, P1Solution(m, u), d, f);
  EXPECT_NEAR(e.l2_error, 0.01, 1e-14);
  EXPECT_LT(e.energy_error, 1e-14); // a translation has no strain
}

} // namespace
} // namespace psm::norms

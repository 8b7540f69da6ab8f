// The quadrature rules of the loads and the error norms: exact to their stated degree.
#include "common/norms/quadrature.h"

#include <cmath>

#include <gtest/gtest.h>

namespace psm::norms {
namespace {

double factorial(int n) {
  return n <= 1 ? 1.0 : n * factorial(n - 1);
}

// Requirement: the triangle rule shall integrate every monomial x^i y^j with i + j <= 6 exactly
// on the reference triangle (0,0), (1,0), (0,1): int x^i y^j = i! j! / (i + j + 2)!, and miss
// some monomial of degree 7 (it is not of a higher degree than it says).
TEST(Quadrature, TriangleRuleIsExactToDegreeSix) {
  const TriangleRule& r = triangle_rule_degree6();
  EXPECT_EQ(r.points.size(), 12u);
  double worst_7 = 0.0;
  for (int d = 0; d <= 7; ++d)
    for (int i = 0; i <= d; ++i) {
      const int j = d - i;
      double sum = 0.0;
      for (std::size_t q = 0; q < r.points.size(); ++q) {
        EXPECT_GT(r.weights[q], 0.0);
        const double x = r.points[q][1], y = r.points[q][2];         // x = l1, y = l2
        sum += 0.5 * r.weights[q] * std::pow(x, i) * std::pow(y, j); // area 1/2
      }
      const double exact = factorial(i) * factorial(j) / factorial(i + j + 2);
      if (d <= 6)
        EXPECT_NEAR(sum, exact, 1e-14) << "x^" << i << " y^" << j;
      else
        worst_7 = std::max(worst_7, std::abs(sum - exact) / exact);
    }
  EXPECT_GT(worst_7, 1e-6);
  for (const auto& p : r.points)
    EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-15);
}

// Requirement: triangle_rule(d) shall integrate every monomial of degree <= d exactly on the
// reference triangle, with positive weights summing to 1 and its points inside, for d up to 14
// (the error norms of P3 use degree 10).
TEST(Quadrature, TriangleRuleOfAnyDegreeIsExact) {
  for (int degree = 1; degree <= 14; ++degree) {
    const TriangleRule r = triangle_rule(degree);
    EXPECT_GE(r.degree, degree);
    double weights = 0.0;
    for (std::size_t q = 0; q < r.points.size(); ++q) {
      EXPECT_GT(r.weights[q], 0.0);
      weights += r.weights[q];
      for (double l : r.points[q])
        EXPECT_GT(l, 0.0) << degree;
    }
    EXPECT_NEAR(weights, 1.0, 1e-14);
    for (int d = 0; d <= degree; ++d)
      for (int i = 0; i <= d; ++i) {
        const int j = d - i;
        double sum = 0.0;
        for (std::size_t q = 0; q < r.points.size(); ++q)
          sum += 0.5 * r.weights[q] * std::pow(r.points[q][1], i) * std::pow(r.points[q][2], j);
        EXPECT_NEAR(sum, factorial(i) * factorial(j) / factorial(i + j + 2), 1e-15)
            << "degree " << degree << ": x^" << i << " y^" << j;
      }
  }
  EXPECT_THROW(triangle_rule(0), std::invalid_argument);
}

// Requirement: the n-point Gauss-Legendre rule on [0, 1] shall integrate s^k exactly for
// k <= 2 n - 1, and s^(2n) with the error of the remainder formula,
// int - Q = (n!)^4 / ((2n + 1) ((2n)!)^3) f^(2n) = (n!)^4 / ((2n + 1) ((2n)!)^2).
TEST(Quadrature, GaussLegendreIsExactToDegreeTwoNMinusOne) {
  for (int n = 1; n <= 8; ++n) {
    const LineRule r = gauss_legendre(n);
    ASSERT_EQ(r.points.size(), static_cast<std::size_t>(n));
    for (int k = 0; k <= 2 * n; ++k) {
      double sum = 0.0;
      for (int q = 0; q < n; ++q)
        sum += r.weights[q] * std::pow(r.points[q], k);
      if (k <= 2 * n - 1)
        EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-14) << "n = " << n << ", s^" << k;
      else
        EXPECT_NEAR((1.0 / (k + 1) - sum) * (2 * n + 1) * std::pow(factorial(2 * n), 2) /
                        std::pow(factorial(n), 4),
                    1.0, 1e-5)
            << "n = " << n;
    }
    for (int q = 1; q < n; ++q)
      EXPECT_LT(r.points[q - 1], r.points[q]);
  }
  EXPECT_THROW(gauss_legendre(0), std::invalid_argument);
}

} // namespace
} // namespace psm::norms

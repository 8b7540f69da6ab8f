#pragma once
// Quadrature rules on a triangle (barycentric points) and on a segment (Gauss-Legendre), for
// the consistent nodal forces of varying loads and for the error norms. Weights sum to 1: a
// rule gives the mean of the integrand, to be multiplied by the area or the length.
#include <array>
#include <vector>

namespace psm::norms {

struct TriangleRule {
  std::vector<std::array<double, 3>> points; ///< barycentric coordinates (l0, l1, l2)
  std::vector<double> weights;               ///< sum 1
  int degree = 0;                            ///< exact for polynomials up to this degree
};

/// Dunavant's 12-point rule, exact to degree 6, all weights positive (D. A. Dunavant, High
/// degree efficient symmetrical Gaussian quadrature rules for the triangle, Int. J. Numer.
/// Meth. Eng. 21 (1985) 1129-1148, Table I, p = 6).
const TriangleRule& triangle_rule_degree6();

/// A rule exact to at least `degree` (1 to 30): Dunavant's degree-6 rule up to degree 6, above it
/// the collapsed (Duffy) product of Gauss-Legendre rules, n = ceil((degree + 2) / 2) points
/// each way: x = s, y = t (1 - s), weight 2 w_s w_t (1 - s) (positive, inside the triangle).
TriangleRule triangle_rule(int degree);

struct LineRule {
  std::vector<double> points;  ///< in [0, 1]
  std::vector<double> weights; ///< sum 1
  int degree = 0;              ///< 2 n - 1
};

/// The n-point Gauss-Legendre rule on [0, 1] (n in [1, 20]), exact to degree 2 n - 1: the
/// roots of the Legendre polynomial P_n by Newton's method from Tricomi's estimate.
LineRule gauss_legendre(int n);

} // namespace psm::norms

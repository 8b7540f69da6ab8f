#include "common/norms/quadrature.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace psm::norms {

namespace {

/// The orbit of (a, b, b): three points.
void add_orbit3(TriangleRule& r, double a, double w) {
  const double b = 0.5 * (1.0 - a);
  for (const std::array<double, 3>& p : {std::array<double, 3>{a, b, b}, {b, a, b}, {b, b, a}}) {
    r.points.push_back(p);
    r.weights.push_back(w);
  }
}

/// The orbit of (a, b, c), all different: six points.
void add_orbit6(TriangleRule& r, double a, double b, double w) {
  const double c = 1.0 - a - b;
  for (const std::array<double, 3>& p :
       {std::array<double, 3>{a, b, c}, {a, c, b}, {b, a, c}, {b, c, a}, {c, a, b}, {c, b, a}}) {
    r.points.push_back(p);
    r.weights.push_back(w);
  }
}

TriangleRule make_degree6() {
  TriangleRule r;
  r.degree = 6;
  add_orbit3(r, 0.501426509658179, 0.116786275726379); // Dunavant p = 6
  add_orbit3(r, 0.873821971016996, 0.050844906370207);
  add_orbit6(r, 0.053145049844817, 0.310352451033784, 0.082851075618374);
  return r;
}

} // namespace

const TriangleRule& triangle_rule_degree6() {
  static const TriangleRule rule = make_degree6();
  return rule;
}

TriangleRule triangle_rule(int degree) {
  if (degree < 1 || degree > 30)
    throw std::invalid_argument("triangle_rule: degree " + std::to_string(degree) +
                                ", expected 1 to 30");
  if (degree <= 6) return triangle_rule_degree6();
  // x^i y^j with i + j <= p becomes a polynomial of degree <= p + 1 in s (the Jacobian 1 - s)
  // and <= p in t: n Gauss points (exact to 2 n - 1) each way with 2 n - 1 >= p + 1.
  const int n = (degree + 3) / 2;
  const LineRule g = gauss_legendre(n);
  TriangleRule r;
  r.degree = 2 * n - 2;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double s = g.points[i], t = g.points[j];
      const double x = s, y = t * (1.0 - s);
      r.points.push_back({1.0 - x - y, x, y});
      r.weights.push_back(2.0 * g.weights[i] * g.weights[j] * (1.0 - s)); // area 1/2 -> sum 1
    }
  return r;
}

LineRule gauss_legendre(int n) {
  if (n < 1 || n > 20)
    throw std::invalid_argument("gauss_legendre: n = " + std::to_string(n) + ", expected 1 to 20");
  LineRule r;
  r.degree = 2 * n - 1;
  r.points.resize(n);
  r.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    // Root i of P_n on [-1, 1], from cos(pi (i + 3/4) / (n + 1/2)), by Newton on the
    // three-term recurrence (k + 1) P_{k+1} = (2k + 1) x P_k - k P_{k-1}.
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0); // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1)
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    // On [0, 1]: s = (1 - x) / 2 (increasing with i), weight 2 / ((1 - x^2) P_n'^2) / 2.
    r.points[i] = 0.5 * (1.0 - x);
    r.weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
  return r;
}

} // namespace psm::norms

#include "solver/integrators/time_step.h"

#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>

namespace psm::solver {

EigenEstimate estimate_max_eigenvalue(const ForceOperator& op,
                                      const std::vector<char>& is_constrained, int max_iterations,
                                      double tolerance) {
  const int n = op.n_dofs();
  const std::vector<double>& m = op.lumped_mass();
  std::vector<double> inv_sqrt_m(n), q(n, 0.0), q_prev(n, 0.0), w(n), x(n), f(n);
  for (int i = 0; i < n; ++i)
    inv_sqrt_m[i] = is_constrained[i] ? 0.0 : 1.0 / std::sqrt(m[i]);
  // Deterministic start vector (splitmix64), zero on the constrained dofs.
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  double norm = 0.0;
  for (int i = 0; i < n; ++i) {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    q[i] = is_constrained[i] ? 0.0 : (static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5);
    norm += q[i] * q[i];
  }
  EigenEstimate est;
  if (norm == 0.0) return est;
  for (double& v : q)
    v /= std::sqrt(norm);

  std::vector<double> alpha, beta;
  double beta_prev = 0.0;
  for (int j = 0; j < max_iterations && j < n; ++j) {
    for (int i = 0; i < n; ++i)
      x[i] = inv_sqrt_m[i] * q[i];
    op.internal_forces(x.data(), f.data());
    double a = 0.0;
    for (int i = 0; i < n; ++i) {
      w[i] = inv_sqrt_m[i] * f[i];
      a += q[i] * w[i];
    }
    double b2 = 0.0;
    for (int i = 0; i < n; ++i) {
      w[i] -= a * q[i] + beta_prev * q_prev[i];
      b2 += w[i] * w[i];
    }
    const double b = std::sqrt(b2);
    alpha.push_back(a);
    beta.push_back(b);
    est.iterations = j + 1;
    if ((j + 1) % 10 == 0 || b == 0.0 || j + 1 == max_iterations) {
      const int k = static_cast<int>(alpha.size());
      Eigen::VectorXd diag = Eigen::Map<Eigen::VectorXd>(alpha.data(), k);
      Eigen::VectorXd sub = k > 1 ? Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(beta.data(), k - 1))
                                  : Eigen::VectorXd();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tri;
      tri.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
      const double theta = tri.eigenvalues()[k - 1];
      const double residual = b * std::abs(tri.eigenvectors()(k - 1, k - 1));
      est.ritz_value = theta;
      est.lambda_max = theta + residual;
      if (residual <= tolerance * theta || b == 0.0) break;
    }
    for (int i = 0; i < n; ++i) {
      q_prev[i] = q[i];
      q[i] = w[i] / b;
    }
    beta_prev = b;
  }
  return est;
}

double critical_time_step(const EigenEstimate& e) {
  return 2.0 / std::sqrt(e.lambda_max);
}

} // namespace psm::solver

#include "solver/integrators/static_solver.h"

#include <chrono>
#include <cmath>
#include <iostream> // Eigen/MetisSupport uses std::cerr without including it
#include <stdexcept>

#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

namespace psm::solver {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

StaticResult solve_static(const SpringModel& model, const model::Constraints& constraints,
                          const std::vector<double>& f_ext) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = model.n_dofs();
  std::vector<double> prescribed(n, 0.0);
  std::vector<int> free_index(n, 0);
  for (size_t k = 0; k < constraints.dofs.size(); ++k) {
    free_index[constraints.dofs[k]] = -1;
    prescribed[constraints.dofs[k]] = constraints.values[k];
  }
  int n_free = 0;
  for (int i = 0; i < n; ++i)
    if (free_index[i] == 0)
      free_index[i] = n_free++;
    else
      free_index[i] = -1;

  // Assemble K_ff directly, moving K_fc u_c to the right-hand side.
  Eigen::VectorXd rhs(n_free);
  for (int i = 0; i < n; ++i)
    if (free_index[i] >= 0) rhs[free_index[i]] = f_ext[i];
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(36 * static_cast<size_t>(model.n_triangles()));
  for (int t = 0; t < model.n_triangles(); ++t) {
    const Matrix6 k = model.element_stiffness(t);
    const std::array<int, 3>& tri = model.triangle(t);
    for (int i = 0; i < 6; ++i) {
      const int gi = 2 * tri[i / 2] + i % 2;
      const int fi = free_index[gi];
      if (fi < 0) continue;
      for (int j = 0; j < 6; ++j) {
        const int gj = 2 * tri[j / 2] + j % 2;
        const int fj = free_index[gj];
        if (fj >= 0)
          triplets.emplace_back(fi, fj, k(i, j));
        else
          rhs[fi] -= k(i, j) * prescribed[gj];
      }
    }
  }
  Eigen::SparseMatrix<double> kff(n_free, n_free);
  kff.setFromTriplets(triplets.begin(), triplets.end());
  StaticResult result;
  result.n_free_dofs = n_free;
  result.assemble_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  Eigen::VectorXd uf;
  // Sparse Cholesky with a METIS nested-dissection ordering (less fill than AMD on 2D meshes);
  // it reports failure on a matrix that is not positive definite, and then sparse LU takes over.
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::MetisOrdering<int>> llt;
  llt.compute(kff);
  if (llt.info() == Eigen::Success) {
    uf = llt.solve(rhs);
    result.factorization = "cholesky";
  }
  if (llt.info() != Eigen::Success || !uf.allFinite()) {
    result.positive_definite = false;
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.analyzePattern(kff);
    lu.factorize(kff);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error("static solve: the stiffness is singular (" + lu.lastErrorMessage() +
                               "); the calibration or the boundary conditions leave a "
                               "zero-energy mode");
    uf = lu.solve(rhs);
    result.factorization = "lu (stiffness not positive definite)";
  }
  result.solve_seconds = seconds_since(t1);
  const double rhs_norm = rhs.norm();
  result.relative_residual = rhs_norm > 0 ? (kff * uf - rhs).norm() / rhs_norm : 0.0;
  if (!uf.allFinite() || !(result.relative_residual < 1e-6))
    throw std::runtime_error("static solve failed: relative residual " +
                             std::to_string(result.relative_residual) +
                             " (the reduced stiffness is singular or nearly so)");

  result.u = prescribed;
  for (int i = 0; i < n; ++i)
    if (free_index[i] >= 0) result.u[i] = uf[free_index[i]];
  result.reactions.assign(n, 0.0);
  model.internal_forces(result.u.data(), result.reactions.data());
  for (int i = 0; i < n; ++i)
    result.reactions[i] -= f_ext[i];
  return result;
}

} // namespace psm::solver

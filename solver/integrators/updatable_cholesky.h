#pragma once
// A sparse LDL' factorization that takes low-rank changes of its matrix: CHOLMOD (SuiteSparse)
// with cholmod_updown. The event-driven driver breaks one edge an event, which changes the
// stiffness of one or two triangles (at most 4 particles, 8 dofs); the change is applied to the
// factor as rank-one updates and downdates instead of a new factorization.
#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace psm::solver {

class UpdatableCholesky {
public:
  UpdatableCholesky();
  ~UpdatableCholesky();
  UpdatableCholesky(const UpdatableCholesky&) = delete;
  UpdatableCholesky& operator=(const UpdatableCholesky&) = delete;

  /// Factorizes the symmetric positive definite A (both triangles or the lower one stored; the
  /// lower one is read), with a fill-reducing ordering chosen by CHOLMOD. Throws
  /// std::runtime_error if A is not positive definite (naming the column where it failed).
  void factorize(const Eigen::SparseMatrix<double>& a);
  /// The same for an A with the pattern of the last factorize() (values changed, zeros allowed):
  /// the fill-reducing ordering and symbolic analysis are reused, only the numbers are redone.
  void refactorize(const Eigen::SparseMatrix<double>& a);
  /// x = A^-1 b for the A of the last factorization and every modification since.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// A += dA, dA symmetric on the rows and columns `index` of A (dense, index.size() square).
  /// Its eigenvalues split it into rank-one updates (positive) and downdates (negative);
  /// eigenvalues below 1e-14 of the largest are dropped. Updates are applied first, so that
  /// the matrix stays positive definite in between. Throws std::runtime_error when a downdate
  /// leaves A not positive definite.
  void modify(const std::vector<int>& index, const Eigen::Ref<const Eigen::MatrixXd>& da);
  int n() const { return n_; }
  long n_factorizations() const { return n_factorizations_; }
  long n_rank_one() const { return n_rank_one_; } ///< updates and downdates applied

private:
  void numeric(const Eigen::SparseMatrix<double>& a);
  void updown(bool update, const std::vector<int>& index, const Eigen::MatrixXd& c);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = 0;
  long n_factorizations_ = 0;
  long n_rank_one_ = 0;
};

} // namespace psm::solver

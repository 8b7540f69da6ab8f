#include "solver/integrators/updatable_cholesky.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <suitesparse/cholmod.h>

namespace psm::solver {

struct UpdatableCholesky::Impl {
  cholmod_common common;
  cholmod_factor* symbolic = nullptr; ///< the analysis of the last factorize()
  cholmod_factor* factor = nullptr;   ///< a numeric copy of it, then updated
  std::vector<int> position;          ///< row r of A is row position[r] of the factor (P A P')
  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SIMPLICIAL; // cholmod_updown works on a simplicial LDL'
    common.final_ll = 0;
    common.print = 0; // errors are reported through the status, by us
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    if (symbolic) cholmod_free_factor(&symbolic, &common);
    cholmod_finish(&common);
  }
};

namespace {
/// The first column whose pivot D_jj of the simplicial LDL' factor is not positive (D sits on the
/// diagonal of L, whose unit diagonal is not stored), or n: CHOLMOD's LDL' does not stop at an
/// indefinite matrix by itself.
size_t first_nonpositive_pivot(const cholmod_factor* f) {
  const int* p = static_cast<const int*>(f->p);
  const double* x = static_cast<const double*>(f->x);
  for (size_t j = 0; j < f->n; ++j)
    if (!(x[p[j]] > 0.0)) return j;
  return f->n;
}
} // namespace

UpdatableCholesky::UpdatableCholesky() : impl_(std::make_unique<Impl>()) {}
UpdatableCholesky::~UpdatableCholesky() = default;

namespace {
/// A view of the lower triangle of a compressed, column-major Eigen matrix as a CHOLMOD matrix.
cholmod_sparse view(Eigen::SparseMatrix<double>& a) {
  cholmod_sparse s{};
  s.nrow = s.ncol = static_cast<size_t>(a.rows());
  s.nzmax = static_cast<size_t>(a.nonZeros());
  s.p = a.outerIndexPtr();
  s.i = a.innerIndexPtr();
  s.x = a.valuePtr();
  s.stype = -1; // symmetric, the lower triangle is read
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}
} // namespace

void UpdatableCholesky::factorize(const Eigen::SparseMatrix<double>& a_in) {
  if (a_in.rows() != a_in.cols()) throw std::invalid_argument("factorize: A is not square");
  Eigen::SparseMatrix<double> a = a_in; // column-major, sorted, compressed
  a.makeCompressed();
  cholmod_sparse s = view(a);
  cholmod_common& c = impl_->common;
  if (impl_->symbolic) cholmod_free_factor(&impl_->symbolic, &c);
  impl_->symbolic = cholmod_analyze(&s, &c);
  if (!impl_->symbolic)
    throw std::runtime_error("cholmod_analyze failed (status " + std::to_string(c.status) + ")");
  n_ = static_cast<int>(a.rows());
  numeric(a);
}

void UpdatableCholesky::refactorize(const Eigen::SparseMatrix<double>& a) {
  if (!impl_->symbolic || a.rows() != n_) {
    factorize(a);
    return;
  }
  Eigen::SparseMatrix<double> b = a;
  b.makeCompressed();
  numeric(b);
}

void UpdatableCholesky::numeric(const Eigen::SparseMatrix<double>& a_compressed) {
  Eigen::SparseMatrix<double>& a = const_cast<Eigen::SparseMatrix<double>&>(a_compressed);
  cholmod_sparse s = view(a);
  cholmod_common& c = impl_->common;
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &c);
  impl_->factor = cholmod_copy_factor(impl_->symbolic, &c);
  if (!impl_->factor) throw std::runtime_error("cholmod_copy_factor failed");
  cholmod_factorize(&s, impl_->factor, &c);
  const size_t bad = c.status == CHOLMOD_NOT_POSDEF ? impl_->factor->minor
                                                    : first_nonpositive_pivot(impl_->factor);
  if (bad < impl_->factor->n)
    throw std::runtime_error("the stiffness is not positive definite (pivot " +
                             std::to_string(bad) + " of " + std::to_string(n_) + ")");
  if (c.status != CHOLMOD_OK)
    throw std::runtime_error("cholmod_factorize failed (status " + std::to_string(c.status) + ")");
  const int* perm = static_cast<const int*>(impl_->factor->Perm);
  impl_->position.assign(n_, 0);
  for (int k = 0; k < n_; ++k)
    impl_->position[perm[k]] = k;
  ++n_factorizations_;
}

Eigen::VectorXd UpdatableCholesky::solve(const Eigen::VectorXd& b) const {
  if (!impl_->factor || b.size() != n_)
    throw std::logic_error("solve: no factorization of this size");
  cholmod_common& c = impl_->common;
  cholmod_dense rhs{};
  rhs.nrow = rhs.d = static_cast<size_t>(n_);
  rhs.ncol = 1;
  rhs.nzmax = static_cast<size_t>(n_);
  rhs.x = const_cast<double*>(b.data());
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, impl_->factor, &rhs, &c);
  if (!x)
    throw std::runtime_error("cholmod_solve failed (status " + std::to_string(c.status) + ")");
  Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(x->x), n_);
  cholmod_free_dense(&x, &c);
  return out;
}

void UpdatableCholesky::updown(bool update, const std::vector<int>& index,
                               const Eigen::MatrixXd& v) {
  // C in the factor's row order (P C), each column's rows sorted.
  cholmod_common& c = impl_->common;
  const size_t k = static_cast<size_t>(v.cols()), m = index.size();
  cholmod_sparse* cs =
      cholmod_allocate_sparse(static_cast<size_t>(n_), k, m * k, 1, 1, 0, CHOLMOD_REAL, &c);
  if (!cs) throw std::runtime_error("cholmod_allocate_sparse failed");
  std::vector<std::pair<int, int>> rows(m); // (factor row, local index)
  for (size_t r = 0; r < m; ++r)
    rows[r] = {impl_->position[index[r]], static_cast<int>(r)};
  std::sort(rows.begin(), rows.end());
  int* p = static_cast<int*>(cs->p);
  int* i = static_cast<int*>(cs->i);
  double* x = static_cast<double*>(cs->x);
  for (size_t j = 0; j < k; ++j) {
    p[j] = static_cast<int>(j * m);
    for (size_t r = 0; r < m; ++r) {
      i[j * m + r] = rows[r].first;
      x[j * m + r] = v(rows[r].second, static_cast<Eigen::Index>(j));
    }
  }
  p[k] = static_cast<int>(k * m);
  const int ok = cholmod_updown(update ? 1 : 0, cs, impl_->factor, &c);
  cholmod_free_sparse(&cs, &c);
  if (!ok || c.status != CHOLMOD_OK || first_nonpositive_pivot(impl_->factor) < impl_->factor->n)
    throw std::runtime_error(
        std::string("cholmod_updown: the ") + (update ? "update" : "downdate") +
        " left the stiffness not positive definite (status " + std::to_string(c.status) + ")");
  n_rank_one_ += static_cast<long>(k);
}

void UpdatableCholesky::modify(const std::vector<int>& index,
                               const Eigen::Ref<const Eigen::MatrixXd>& da) {
  if (da.rows() != static_cast<Eigen::Index>(index.size()) || da.cols() != da.rows())
    throw std::invalid_argument("modify: dA must be square, one row per index");
  if (index.empty()) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (da + da.transpose()));
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double largest = lambda.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return;
  std::vector<Eigen::Index> up, down;
  for (Eigen::Index j = 0; j < lambda.size(); ++j) {
    if (lambda[j] > 1e-14 * largest)
      up.push_back(j);
    else if (lambda[j] < -1e-14 * largest)
      down.push_back(j);
  }
  const auto columns = [&](const std::vector<Eigen::Index>& which) {
    Eigen::MatrixXd cmat(da.rows(), static_cast<Eigen::Index>(which.size()));
    for (size_t j = 0; j < which.size(); ++j)
      cmat.col(static_cast<Eigen::Index>(j)) =
          eig.eigenvectors().col(which[j]) * std::sqrt(std::abs(lambda[which[j]]));
    return cmat;
  };
  if (!up.empty()) updown(true, index, columns(up));
  if (!down.empty()) updown(false, index, columns(down));
}

} // namespace psm::solver

#pragma once
// Static solve K u = f with prescribed displacements eliminated: sparse Cholesky, or sparse LU
// where the calibration makes the stiffness indefinite (said in the result, never silent).
#include "common/model/boundary.h"
#include "solver/model/spring_model.h"

#include <string>
#include <vector>

namespace psm::solver {

struct StaticResult {
  std::vector<double> u;         ///< all dofs, prescribed values included
  std::vector<double> reactions; ///< K u - f at every dof (nonzero only where prescribed)
  std::string factorization;     ///< "cholesky" or "lu (not positive definite)"
  bool positive_definite = true;
  double relative_residual = 0.0; ///< |K_ff u_f - rhs| / |rhs|
  double assemble_seconds = 0.0;
  double solve_seconds = 0.0;
  int n_free_dofs = 0;
};

/// Throws std::runtime_error when the reduced stiffness is singular.
StaticResult solve_static(const SpringModel& model, const model::Constraints& constraints,
                          const std::vector<double>& f_ext);

} // namespace psm::solver

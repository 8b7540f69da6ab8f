#pragma once
// Critical time step of central differences, 2 / sqrt(lambda_max(M^-1 K)), from a Lanczos
// estimate of the largest eigenvalue of M^-1/2 K M^-1/2 on the free degrees of freedom.
// The infinite equilateral lattice's exact step is (sqrt(3)/2) h/c_p and the uniform
// right-isosceles grid's h/(sqrt(2) c_p), for any nu; the alternating grid (D2) gives 0.811 h/c_p
// at nu = 0.23 (Bloch analysis; test Explicit.CriticalStepOfTheEquilateralLatticeInterior;
// docs/spring-model.md, "The critical time step", with the values on finite blocks).
#include "solver/model/spring_model.h"

#include <vector>

namespace psm::solver {

struct EigenEstimate {
  double lambda_max = 0.0; ///< Ritz value + residual bound: an upper estimate [1/s^2]
  double ritz_value = 0.0; ///< largest Ritz value (a lower bound)
  int iterations = 0;
};

/// Lanczos without reorthogonalisation (the extreme Ritz value is unaffected by ghosts);
/// constrained dofs (is_constrained[i] != 0) are removed. Deterministic start vector.
EigenEstimate estimate_max_eigenvalue(const ForceOperator& op,
                                      const std::vector<char>& is_constrained,
                                      int max_iterations = 300, double tolerance = 1e-8);

/// dt_crit = 2 / sqrt(lambda_max).
double critical_time_step(const EigenEstimate& e);

} // namespace psm::solver

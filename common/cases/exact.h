#pragma once
// The exact solution of a case (`exact:`) and the error norms both solvers report against it
// (common/norms): the same function gives the same summary keys in psm and psm_fem.
#include "common/cases/case_expressions.h"
#include "common/cases/case_spec.h"
#include "common/mesh/mesh.h"
#include "common/norms/error_norms.h"

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace psm::cases {

/// The expressions of `exact:` compiled (the case must give one: spec.exact.given()).
class ExactField : public norms::ExactSolution {
public:
  explicit ExactField(const CaseSpec& spec);
  Eigen::Vector2d displacement(double x, double y) const override;
  Eigen::Vector3d stress(double x, double y) const override;

private:
  expr::Expression ux_, uy_, sxx_, syy_, sxy_;
};

/// The plane elasticity matrix D (Voigt, engineering shear) of a material: plane stress
/// E/(1-nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1-nu)/2]]; plane strain
/// E/((1+nu)(1-2nu)) [[1-nu, nu, 0], [nu, 1-nu, 0], [0, 0, (1-2nu)/2]].
Eigen::Matrix3d elasticity_matrix(const model::Material& m);
/// D of each mesh region (region_materials).
std::vector<Eigen::Matrix3d> region_elasticity(const CaseSpec& spec);

/// Checks that the exact solution is one of the scene, before anything is measured against it:
/// at the centroids of up to 64 triangles, its stress is D applied to the strain of its
/// displacement (central differences, 1e-6 of the largest stress) and it is in equilibrium with
/// the body forces (div sigma + b = 0 within 1e-6 of the largest stress over the size); at
/// every prescribed particle it has the prescribed value (1e-9 of the largest displacement).
/// Throws CaseError naming the exact key, the point and the mismatch.
void check_exact_solution(const CaseSpec& spec, const mesh::Mesh& mesh);

/// The summary quantities of the error against the exact solution (none when the case gives
/// none): l2_error, l2_error_relative, energy_error, energy_error_relative, and with
/// exact.stress_point point_stress, point_stress_exact, point_stress_error (relative) and
/// point_stress_distance. Calls check_exact_solution first.
std::vector<std::pair<std::string, double>>
norm_quantities(const CaseSpec& spec, const mesh::Mesh& mesh, const norms::DiscreteSolution& uh);
/// The same for nodal displacements u (2 per node), linear on each triangle.
std::vector<std::pair<std::string, double>>
norm_quantities(const CaseSpec& spec, const mesh::Mesh& mesh, const std::vector<double>& u);

} // namespace psm::cases

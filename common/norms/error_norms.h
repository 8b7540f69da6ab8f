#pragma once
// Error norms of a displacement field against a closed-form solution, one implementation for
// both solvers (docs/verification.md):
//   L2:     ||u - u_h||   = sqrt( int_Omega |u - u_h|^2 dA )
//   energy: ||u - u_h||_E = sqrt( int_Omega (eps - eps_h) . D (eps - eps_h) dA )
//                         = sqrt( int_Omega (sigma - sigma_h) . (eps - eps_h) dA ), eps = D^-1
//                         sigma
// (Voigt: eps = (e_xx, e_yy, gamma_xy), sigma = (s_xx, s_yy, s_xy); per unit thickness), each
// with the norm of the exact field for the relative forms, by the degree-6 rule on every
// triangle of the mesh (degree max(6, 2k + 4) for elements of degree k); and the stress at a
// stated point.
#include "common/mesh/mesh.h"

#include <array>
#include <vector>

#include <Eigen/Dense>

namespace psm::norms {

/// The closed form: displacement [m] and stress (s_xx, s_yy, s_xy) [Pa] at any point.
class ExactSolution {
public:
  virtual ~ExactSolution() = default;
  virtual Eigen::Vector2d displacement(double x, double y) const = 0;
  virtual Eigen::Vector3d stress(double x, double y) const = 0;
};

/// The discrete solution on the mesh's triangles, at barycentric coordinates of triangle t: its
/// displacement and its strain (e_xx, e_yy, gamma_xy). P1 below; a higher order element gives
/// its own.
class DiscreteSolution {
public:
  virtual ~DiscreteSolution() = default;
  virtual Eigen::Vector2d displacement(int t, const std::array<double, 3>& bary) const = 0;
  virtual Eigen::Vector3d strain(int t, const std::array<double, 3>& bary) const = 0;
  /// The polynomial degree on a triangle: the norms integrate with a rule of degree
  /// max(6, 2 degree + 4), so that the quadrature does not pollute the rates.
  virtual int degree() const { return 1; }
};

/// Linear on each triangle from the nodal displacements u (2 per node, interleaved x, y).
class P1Solution : public DiscreteSolution {
public:
  P1Solution(const mesh::Mesh& mesh, const std::vector<double>& u);
  Eigen::Vector2d displacement(int t, const std::array<double, 3>& bary) const override;
  Eigen::Vector3d strain(int t, const std::array<double, 3>& bary) const override;

private:
  const mesh::Mesh& mesh_;
  const std::vector<double>& u_;
};

/// D of each triangle: region_d[mesh.region[t]] (region 0 where the mesh has no regions).
const Eigen::Matrix3d& elasticity_of(const mesh::Mesh& mesh,
                                     const std::vector<Eigen::Matrix3d>& region_d, int t);

struct ErrorNorms {
  double l2_error = 0.0;     ///< ||u - u_h|| [m^2]
  double l2_exact = 0.0;     ///< ||u|| [m^2]
  double energy_error = 0.0; ///< ||u - u_h||_E [sqrt(J/m)]
  double energy_exact = 0.0; ///< ||u||_E
};

/// Both norms over the mesh (its triangles are the domain the solvers see).
ErrorNorms error_norms(const mesh::Mesh& mesh, const DiscreteSolution& uh,
                       const std::vector<Eigen::Matrix3d>& region_d, const ExactSolution& exact);

/// The stress at a stated point: at the particle nearest to it, the area-weighted mean over
/// the triangles around that particle of D eps_h at the particle (for P1 each triangle's
/// constant stress), against the exact stress at the particle itself.
struct PointStress {
  int node = -1;
  double distance = 0.0;    ///< from the stated point to the particle [m]
  Eigen::Vector3d computed; ///< (s_xx, s_yy, s_xy) [Pa]
  Eigen::Vector3d exact;
};
PointStress point_stress(const mesh::Mesh& mesh, const DiscreteSolution& uh,
                         const std::vector<Eigen::Matrix3d>& region_d, const ExactSolution& exact,
                         double x, double y);

} // namespace psm::norms

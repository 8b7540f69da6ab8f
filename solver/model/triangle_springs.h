#pragma once
// The nine springs of one triangle in the orientation-free form (docs/spring-model.md).
//
// Pair i = (edge a->b, opposite vertex c) with (a, b, c) = (i, i+1, i+2) mod 3. With
// d = |x_b - x_a|, e = (x_b - x_a)/d, foot x_f = x_a + s (x_b - x_a), h = |x_c - x_f|,
// n = (x_c - x_f)/h (not e rotated by 90 degrees, which breaks for clockwise order), and
// u_f = (1 - s) u_a + s u_b, the four measures are
//   dn = (u_b - u_a).e  edge stretch         (conventional normal spring)
//   ds = (u_b - u_a).n  edge transverse      (conventional tangential spring)
//   an = (u_c - u_f).n  altitude stretch     (Poisson's spring)
//   as = (u_c - u_f).e  altitude transverse  (pure-shear spring)
// and Pi = 1/2 sum_i [kn dn^2 + ks ds^2 + 2 Kp an dn + 2 Ks as ds] (the paper's Eq. 13 is 2 Pi).
#include "common/mesh/geometry.h"

#include <array>

#include <Eigen/Dense>

namespace psm::solver {

struct SpringPair {
  double s = 0.0;             ///< foot parameter of the altitude from c on edge a->b
  double ex = 0.0, ey = 0.0;  ///< edge direction e
  double nx = 0.0, ny = 0.0;  ///< altitude direction n (towards c)
  double kn = 0.0, ks = 0.0;  ///< conventional normal and tangential springs [N/m]
  double kp = 0.0, ksh = 0.0; ///< Poisson's (K_p) and pure-shear (K_s) springs [N/m]
};

struct TriangleSprings {
  std::array<SpringPair, 3> pair;
};

using Corners = std::array<mesh::Point, 3>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
/// 4x6 map from the corner displacements (u0, v0, u1, v1, u2, v2) to (dn, ds, an, as) of pair i.
using MeasureMap = Eigen::Matrix<double, 4, 6>;

/// Pair geometry (s, e, n) of pair i; the stiffnesses are left zero.
SpringPair pair_geometry(const Corners& x, int i);
MeasureMap measure_map(const SpringPair& p, int i);

/// Pi of the triangle for corner displacements u (docs/spring-model.md).
double strain_energy(const TriangleSprings& t, const Eigen::Ref<const Vector6>& u);
/// dPi/du: with G_edge = (kn dn + Kp an) e + (ks ds + Ks as) n and G_alt = Kp dn n + Ks ds e,
/// dPi/du_b = G_edge - s G_alt, dPi/du_a = -G_edge - (1 - s) G_alt, dPi/du_c = G_alt.
/// The internal (restoring) forces on the particles are its negative.
Vector6 energy_gradient(const TriangleSprings& t, const Eigen::Ref<const Vector6>& u);
/// The 6x6 stiffness of the nine springs: sum_i B_i^T C_i B_i.
Matrix6 stiffness(const TriangleSprings& t);

/// Oracle: the constant-strain triangle, t A B^T D B.
struct Elasticity;
Matrix6 cst_stiffness(const Corners& x, const Elasticity& d, double thickness);
double triangle_area(const Corners& x); ///< unsigned

} // namespace psm::solver

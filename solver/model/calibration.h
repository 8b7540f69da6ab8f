#pragma once
// Spring calibrations, chosen by name (docs/spring-model.md, "Calibrations"). Each returns the
// nine springs of one triangle for its corners, the elasticity matrix D of the plane state, and
// the thickness.
#include "solver/model/elasticity.h"
#include "solver/model/triangle_springs.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace psm::solver {

enum class Calibration {
  exact,      ///< per-pair closed form: equals the CST for every triangle (default)
  paper,      ///< Eq. 15/16 as printed, typos fixed: approximate off the equilateral triangle
  paper_fit8, ///< the paper's 8 coefficients, best fit: rotation, bulk, coupling exact
  dem,        ///< conventional particle DEM: normal and tangential edge springs only
  dem_normal  ///< dem's normal springs alone: a central-force network (LAMMPS harmonic bonds)
};

struct CalibrationInfo {
  Calibration id;
  std::string_view name;
  std::string_view help;
};
const std::vector<CalibrationInfo>& calibration_registry();
std::optional<Calibration> find_calibration(std::string_view name);
std::vector<std::string> calibration_names();
std::string_view name_of(Calibration c);

TriangleSprings calibrate(Calibration c, const Corners& x, const Elasticity& d, double thickness);

TriangleSprings calibrate_exact(const Corners& x, const Elasticity& d, double thickness);
TriangleSprings calibrate_paper(const Corners& x, const Elasticity& d, double thickness);
TriangleSprings calibrate_paper_fit8(const Corners& x, const Elasticity& d, double thickness);
/// The conventional particle DEM (the paper's case 3): no Poisson's or pure-shear springs. The
/// regular triangular lattice formulas of Griffiths and Mustoe (2001, Int. J. Numer. Meth. Eng.
/// 50:1759), in the plane-stress form with E2, nu2 for plane strain,
///   kn = E2 t / (sqrt(3) (1 - nu2)),  ks = E2 t (1 - 3 nu2) / (sqrt(3) (1 + nu2) (1 - nu2)),
/// generalised to any triangle by the dual-area ratio: each triangle adds to edge i
///   kn_i = E2 t / (1 - nu2) l_i / d_i,  ks_i = E2 t (1 - 3 nu2) / ((1 + nu2)(1 - nu2)) l_i / d_i
/// with l_i the distance from the edge midpoint to the triangle's centroid (sum over the two
/// triangles of a regular lattice edge: l / d = 1/sqrt(3)). ks is clamped at 0 for nu2 > 1/3.
TriangleSprings calibrate_dem(const Corners& x, const Elasticity& d, double thickness);
/// dem with ks = 0: the normal springs kn_i alone, a central-force network, which is what a
/// bonded-network code can hold (bond_style harmonic: adapters/lammps, docs/solver-contract.md).
TriangleSprings calibrate_dem_normal(const Corners& x, const Elasticity& d, double thickness);
/// Distance from the midpoint of edge i to the centroid: the triangle's share of the barycentric
/// dual edge (the contact length of the edge's particle pair).
double dual_share(const Corners& x, int i);

/// cot of the angle at corner (i+2)%3, opposite edge i: (x_a - x_c).(x_b - x_c) / (2A).
double cot_opposite(const Corners& x, int i);

} // namespace psm::solver

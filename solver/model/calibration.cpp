#include "solver/model/calibration.h"

#include <algorithm>
#include <cmath>

namespace psm::solver {

const std::vector<CalibrationInfo>& calibration_registry() {
  static const std::vector<CalibrationInfo> registry = {
      {Calibration::exact, "exact",
       "per-pair closed form (docs/spring-model.md): the nine springs equal the CST on every "
       "triangle"},
      {Calibration::paper, "paper",
       "Eq. 15 (equilateral) / Eq. 16 (arbitrary) as printed, typos fixed; approximate and "
       "indefinite on right and obtuse triangles"},
      {Calibration::paper_fit8, "paper-fit8",
       "the paper's 8 coefficients per triangle, best fit: rotation-free, bulk and coupling "
       "exact, the rest least squares"},
      {Calibration::dem, "dem",
       "conventional particle DEM: normal and tangential springs per edge only (Griffiths and "
       "Mustoe lattice formula, dual-area scaled), no Poisson's or pure-shear springs"},
      {Calibration::dem_normal, "dem-normal",
       "dem's normal springs alone (ks = 0): a central-force network, the one the LAMMPS "
       "adapter's harmonic bonds hold (docs/solver-contract.md)"},
  };
  return registry;
}

std::optional<Calibration> find_calibration(std::string_view name) {
  for (const CalibrationInfo& c : calibration_registry())
    if (c.name == name) return c.id;
  return std::nullopt;
}

std::vector<std::string> calibration_names() {
  std::vector<std::string> names;
  for (const CalibrationInfo& c : calibration_registry())
    names.emplace_back(c.name);
  return names;
}

std::string_view name_of(Calibration c) {
  for (const CalibrationInfo& info : calibration_registry())
    if (info.id == c) return info.name;
  return "?";
}

double cot_opposite(const Corners& x, int i) {
  const mesh::Point& a = x[i];
  const mesh::Point& b = x[(i + 1) % 3];
  const mesh::Point& c = x[(i + 2) % 3];
  const double two_a = std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
  return ((a.x - c.x) * (b.x - c.x) + (a.y - c.y) * (b.y - c.y)) / two_a;
}

TriangleSprings calibrate(Calibration c, const Corners& x, const Elasticity& d, double t) {
  switch (c) {
  case Calibration::exact:
    return calibrate_exact(x, d, t);
  case Calibration::paper:
    return calibrate_paper(x, d, t);
  case Calibration::paper_fit8:
    return calibrate_paper_fit8(x, d, t);
  case Calibration::dem:
    return calibrate_dem(x, d, t);
  case Calibration::dem_normal:
    return calibrate_dem_normal(x, d, t);
  }
  return calibrate_exact(x, d, t);
}

TriangleSprings calibrate_exact(const Corners& x, const Elasticity& d, double t) {
  TriangleSprings ts;
  const std::array<double, 3> cot = {cot_opposite(x, 0), cot_opposite(x, 1), cot_opposite(x, 2)};
  for (int i = 0; i < 3; ++i) {
    SpringPair p = pair_geometry(x, i);
    const double others = cot[(i + 1) % 3] + cot[(i + 2) % 3];
    p.kn = 0.5 * t * d.d11 * cot[i];            // docs/spring-model.md: exact calibration
    p.ks = 0.5 * t * d.d33 * cot[i];            // docs/spring-model.md: exact calibration
    p.kp = 0.25 * t * d.d12 * cot[i] * others;  // docs/spring-model.md: exact calibration
    p.ksh = 0.25 * t * d.d33 * cot[i] * others; // docs/spring-model.md: exact calibration
    ts.pair[i] = p;
  }
  return ts;
}

TriangleSprings calibrate_paper(const Corners& x, const Elasticity& d, double t) {
  // Eq. 16 written with D: E t/(1-nu^2) = t D11, E t/(2(1+nu)) = t D33, nu E t/(1-nu^2) = t D12;
  // for plane strain D already carries Eq. 17's E2, nu2.
  std::array<double, 3> len{};
  for (int i = 0; i < 3; ++i)
    len[i] = std::hypot(x[(i + 1) % 3].x - x[i].x, x[(i + 1) % 3].y - x[i].y);
  const double perimeter = len[0] + len[1] + len[2];
  const double two_a = 2.0 * triangle_area(x);
  TriangleSprings ts;
  for (int i = 0; i < 3; ++i) {
    SpringPair p = pair_geometry(x, i);
    const double d_i = len[i], h_i = two_a / d_i;
    const double shape =
        (h_i / d_i) * (1.0 / 3.0 + len[(i + 1) % 3] * len[(i + 2) % 3] / (perimeter * d_i));
    p.kn = 0.5 * t * d.d11 * shape; // Eq. 16, k_in
    p.ks = 0.5 * t * d.d33 * shape; // Eq. 16, k_is
    p.kp = t * d.d12 / 6.0;         // Eq. 16 (printed as K_3s): K_p = nu E t / (6 (1 - nu^2))
    p.ksh = t * d.d33 / 6.0;        // Eq. 16: K_s = E t / (12 (1 + nu))
    ts.pair[i] = p;
  }
  return ts;
}

double dual_share(const Corners& x, int i) {
  const mesh::Point& a = x[i];
  const mesh::Point& b = x[(i + 1) % 3];
  const double cx = (x[0].x + x[1].x + x[2].x) / 3.0, cy = (x[0].y + x[1].y + x[2].y) / 3.0;
  return std::hypot(0.5 * (a.x + b.x) - cx, 0.5 * (a.y + b.y) - cy);
}

TriangleSprings calibrate_dem(const Corners& x, const Elasticity& d, double t) {
  const double nu2 = d.d12 / d.d11; // plane-stress form of D (Eq. 17 for plane strain)
  const double e2 = d.d11 * (1.0 - nu2 * nu2);
  const double kn_unit = e2 * t / (1.0 - nu2); // Griffiths-Mustoe kn * sqrt(3)
  const double ks_unit = std::max(0.0, e2 * t * (1.0 - 3.0 * nu2) / ((1.0 + nu2) * (1.0 - nu2)));
  TriangleSprings ts;
  for (int i = 0; i < 3; ++i) {
    SpringPair p = pair_geometry(x, i);
    const double d_i = std::hypot(x[(i + 1) % 3].x - x[i].x, x[(i + 1) % 3].y - x[i].y);
    const double ratio = dual_share(x, i) / d_i;
    p.kn = kn_unit * ratio; // Griffiths-Mustoe normal spring, dual-area scaled
    p.ks = ks_unit * ratio; // Griffiths-Mustoe tangential spring, dual-area scaled
    ts.pair[i] = p;         // kp = ksh = 0: no unconventional springs
  }
  return ts;
}

TriangleSprings calibrate_dem_normal(const Corners& x, const Elasticity& d, double t) {
  TriangleSprings ts = calibrate_dem(x, d, t);
  for (SpringPair& p : ts.pair)
    p.ks = 0.0; // docs/spring-model.md: dem-normal, central forces only
  return ts;
}

} // namespace psm::solver

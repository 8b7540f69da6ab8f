#pragma once
// Spring calibrations, chosen by name (spring-model.md). Each returns the nine springs of one
// triangle for its corners, the elasticity matrix D of the plane state, and the thickness.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solver/src/elasticity.h"
#include "solver/src/triangle_springs.h"

namespace psm::spring {

enum class Calibration {
  exact,      ///< per-pair closed form: equals the CST for every triangle (default)
  paper,      ///< Eq. 15/16 as printed, typos fixed: approximate off the equilateral triangle
  paper_fit8  ///< the paper's 8 coefficients, best fit: rotation, bulk, coupling exact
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

/// cot of the angle at corner (i+2)%3, opposite edge i: (x_a - x_c).(x_b - x_c) / (2A).
double cot_opposite(const Corners& x, int i);

}  // namespace psm::spring

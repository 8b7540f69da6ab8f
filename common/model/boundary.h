#pragma once
// What both solvers take from a scene's boundary (built from a case by common/cases/scene.h):
// the constrained degrees of freedom, the side a force-displacement curve is measured on, and
// the loads as point samples.
#include <vector>

namespace psm::model {

/// Constrained degrees of freedom (2*node + component) with their prescribed values.
struct Constraints {
  std::vector<int> dofs;          ///< sorted, unique
  std::vector<double> values;     ///< prescribed displacement of each at t = 0 [m]
  std::vector<double> velocities; ///< displacement control (vx/vy): u = value + v t [m/s]
};

/// The side a force-displacement curve is measured on (outputs.curve): its particles, the
/// displacement component of the curve (1 for top and bottom, 0 for left and right) and its
/// length [m], the extent of its particles along it (peak_stress = peak force / (length t)).
/// Empty for outputs.curve = none. Both solvers measure with it.
struct CurveSide {
  std::vector<int> nodes;
  int component = 1;
  double length = 0.0;
};

/// A load as a point sample, for an element of any order: a point of triangle `triangle` (on
/// its edge for a traction or pressure) and the force it carries [N].
struct LoadSample {
  int triangle = -1;
  double x = 0.0, y = 0.0;   ///< [m]
  double fx = 0.0, fy = 0.0; ///< [N]
};

} // namespace psm::model

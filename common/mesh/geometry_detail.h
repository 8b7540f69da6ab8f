#pragma once
// Internals of geometry.cpp shared with the lattice distributions.
#include "common/mesh/geometry.h"

#include <vector>

namespace psm::mesh::detail {

struct Crossing {
  double x;
  int direction; ///< +1 where the loop crosses upwards, -1 downwards
};

/// Where the boundary loop crosses the horizontal line at height y. A y-monotone piece from
/// height ya to yb crosses if (ya > y) != (yb > y), or with `upper`, if (ya >= y) != (yb >= y):
/// a half-open rule, so a vertex shared by two pieces counts once. The two rules differ only
/// along horizontal boundary pieces (the bottom rule sees a bottom edge, the upper a top edge).
/// Arcs are split at their turning points (polar angles pi/2 + k pi). Unsorted.
std::vector<Crossing> horizontal_crossings(const Domain& domain, double y, bool upper);

} // namespace psm::mesh::detail

// D4 packed: Poisson-disc sampling (Bridson 2007) seeded from the boundary particles.
#include "common/mesh/distributions_detail.h"
#include "common/mesh/point_grid.h"
#include "common/mesh/rng.h"

#include <cmath>

namespace psm::mesh::detail {

namespace {

// Minimum distance between particles r = packed_r_factor h. Measured on the 0.1 x 0.2
// rectangle at h = 5 mm with r = 0.85 h: mean nearest-neighbour distance 0.93 h, mean Delaunay
// edge 1.18 h, 763 particles (hex: 1010). A larger r brings the nearest neighbour to h but the
// mean edge beyond 1.25 h; 0.85 h is the compromise. No relaxation sweeps: the Delaunay of a
// Bridson sample already has a minimum angle near 30 degrees.
constexpr double packed_r_factor = 0.85;
constexpr int packed_attempts = 30;

} // namespace

ParticleSet packed_particles(const Domain& domain, double h, std::uint64_t seed) {
  const double r = packed_r_factor * h;
  const BoundingBox box = domain.bounding_box();
  ParticleSet ps;
  add_boundary_samples(domain, h, ps);
  merge_duplicates(ps, box, h, 1e-9 * h);

  PointGrid grid(box, r);
  std::vector<int> active;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    grid.insert(static_cast<int>(i), ps.points[i]);
    active.push_back(static_cast<int>(i));
  }
  Rng rng(seed);
  while (!active.empty()) {
    const std::size_t k = rng.below(active.size());
    const Point p = ps.points[active[k]];
    bool placed = false;
    for (int attempt = 0; attempt < packed_attempts && !placed; ++attempt) {
      const double radius = r * (1.0 + rng.uniform());
      double ux, uy;
      rng.unit_vector(ux, uy);
      const Point q{p.x + radius * ux, p.y + radius * uy};
      if (q.x < box.x_min || q.x > box.x_max || q.y < box.y_min || q.y > box.y_max) continue;
      if (grid.any_within(q, r) >= 0) continue; // cheapest test first
      if (!domain.contains(q) || domain.distance_to_boundary(q) < 0.5 * r) continue;
      const int id = static_cast<int>(ps.size());
      ps.add(q, false);
      grid.insert(id, q);
      active.push_back(id);
      placed = true;
    }
    if (!placed) {
      active[k] = active.back();
      active.pop_back();
    }
  }
  return ps;
}

} // namespace psm::mesh::detail

#pragma once
// The meshes and constraints the benchmarks share: the hex lattice of a 0.1 x 0.2 m rectangle at
// the spacing giving about n triangles (cached per size and renumbering), its bottom held.
#include "common/cases/scene.h"
#include "common/mesh/distributions.h"

#include <cmath>
#include <map>
#include <memory>

namespace psm::bench {

// Spacing for about n triangles on the 0.1 x 0.2 rectangle (hex: 2 triangles per h^2 sqrt3/2).
inline double spacing_for(double n_triangles) {
  return std::sqrt(0.02 * 2.0 / (n_triangles * std::sqrt(3.0) / 2.0));
}

inline const mesh::Mesh& lattice(long n_triangles, mesh::Renumbering renumbering) {
  static std::map<std::pair<long, int>, std::unique_ptr<mesh::Mesh>> cache;
  std::unique_ptr<mesh::Mesh>& m = cache[{n_triangles, static_cast<int>(renumbering)}];
  if (!m) {
    mesh::ParticleOptions opt;
    opt.distribution = mesh::Distribution::hex;
    opt.spacing = spacing_for(static_cast<double>(n_triangles));
    opt.renumbering = renumbering;
    m = std::make_unique<mesh::Mesh>(mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt));
  }
  return *m;
}

inline model::Constraints bottom_fixed(const mesh::Mesh& m) {
  model::Constraints c;
  for (int n = 0; n < m.n_points(); ++n)
    if (m.points[n].y < 1e-12) c.dofs.push_back(2 * n), c.dofs.push_back(2 * n + 1);
  c.values.assign(c.dofs.size(), 0.0);
  return c;
}

} // namespace psm::bench

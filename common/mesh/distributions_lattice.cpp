// D1 hex, D2 grid and D5 jitter: particles on lattices.
#include "common/mesh/distributions_detail.h"
#include "common/mesh/geometry_detail.h"
#include "common/mesh/point_grid.h"
#include "common/mesh/rng.h"

#include <algorithm>
#include <cmath>

namespace psm::mesh::detail {

namespace {

/// The intervals [x_left, x_right] of the horizontal line at height y inside the domain. Both
/// half-open crossing rules are used and their intervals joined, so that a row lying on a
/// bottom edge (seen by one rule) or on a top edge (seen by the other) is found.
std::vector<std::pair<double, double>> row_intervals(const Domain& domain, double y) {
  std::vector<std::pair<double, double>> all;
  for (bool upper : {false, true}) {
    std::vector<Crossing> c = horizontal_crossings(domain, y, upper);
    std::sort(c.begin(), c.end(), [](const Crossing& a, const Crossing& b) {
      return a.x != b.x ? a.x < b.x : a.direction < b.direction;
    });
    int winding = 0;
    double start = 0.0;
    for (const Crossing& k : c) {
      const int before = winding;
      winding += k.direction;
      if (before == 0 && winding != 0) start = k.x;
      if (before != 0 && winding == 0) all.push_back({start, k.x});
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& iv : all) {
    if (!merged.empty() && iv.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, iv.second);
    else
      merged.push_back(iv);
  }
  return merged;
}

/// Lattice coordinate k of n over [lo, hi]; the last one is hi exactly.
double lattice(double lo, double hi, int k, int n) {
  return k == n ? hi : lo + k * ((hi - lo) / n);
}

} // namespace

ParticleSet hex_particles(const Domain& domain, double h) {
  const BoundingBox box = domain.bounding_box();
  const int n_rows =
      std::max(1, static_cast<int>(std::lround(box.height() / (h * std::sqrt(3.0) / 2))));
  const int n_cols = std::max(1, static_cast<int>(std::lround(box.width() / h)));
  const double dx = box.width() / n_cols;
  const double tol = boundary_tolerance(domain);

  ParticleSet ps;
  add_corners(domain, ps);
  PointGrid corners(box, h);
  for (std::size_t i = 0; i < ps.size(); ++i)
    corners.insert(static_cast<int>(i), ps.points[i]);

  for (int j = 0; j <= n_rows; ++j) {
    const double y = lattice(box.y_min, box.y_max, j, n_rows);
    const double x_offset = box.x_min + (j % 2 == 1 ? dx / 2 : 0.0);
    for (const auto& [xl, xr] : row_intervals(domain, y)) {
      // The row's ends on the boundary trim the lattice (half triangles at the sides); a corner
      // nearby replaces an end.
      for (double x : {xl, xr}) {
        if (corners.any_within({x, y}, 0.3 * dx) < 0) ps.add({x, y}, true);
        if (xr == xl) break; // a row touching the boundary at one point
      }
      const int i0 = static_cast<int>(std::floor((xl - x_offset) / dx));
      const int i1 = static_cast<int>(std::ceil((xr - x_offset) / dx));
      for (int i = i0; i <= i1; ++i) {
        const double x = x_offset + i * dx;
        if (x - xl < 0.3 * dx || xr - x < 0.3 * dx) continue; // the end replaces it
        const Point p{x, y};
        const double d = domain.distance_to_boundary(p);
        if (d <= tol)
          ps.add(p, true); // a row along a horizontal edge
        else if (d >= 0.3 * dx)
          ps.add(p, false);
        // else: too close to a slanted boundary, which gets its own particles below
      }
    }
  }
  // Boundary curves the rows cross at a shallow angle (or not at all) get particles at ~h.
  fill_boundary_gaps(domain, h, ps);
  return ps;
}

ParticleSet grid_particles(const Domain& domain, double h) {
  const BoundingBox box = domain.bounding_box();
  const int nx = std::max(1, static_cast<int>(std::lround(box.width() / h)));
  const int ny = std::max(1, static_cast<int>(std::lround(box.height() / h)));
  ParticleSet ps;
  add_boundary_samples(domain, h, ps);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Point p{lattice(box.x_min, box.x_max, i, nx), lattice(box.y_min, box.y_max, j, ny)};
      if (domain.contains(p) && domain.distance_to_boundary(p) >= 0.3 * h) ps.add(p, false);
    }
  return ps;
}

Mesh grid_rectangle_mesh(const Domain& domain, double h) {
  const BoundingBox box = domain.bounding_box();
  const int nx = std::max(1, static_cast<int>(std::lround(box.width() / h)));
  const int ny = std::max(1, static_cast<int>(std::lround(box.height() / h)));
  Mesh mesh;
  mesh.points.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      mesh.points.push_back(
          {lattice(box.x_min, box.x_max, i, nx), lattice(box.y_min, box.y_max, j, ny)});
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  mesh.triangles.reserve(2 * static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int p00 = id(i, j), p10 = id(i + 1, j), p11 = id(i + 1, j + 1), p01 = id(i, j + 1);
      if ((i + j) % 2 == 0) { // diagonal p00-p11
        mesh.triangles.push_back({p00, p10, p11});
        mesh.triangles.push_back({p00, p11, p01});
      } else { // diagonal p10-p01
        mesh.triangles.push_back({p00, p10, p01});
        mesh.triangles.push_back({p10, p11, p01});
      }
    }
  mesh.region.assign(mesh.triangles.size(), 0);
  return mesh;
}

ParticleSet jitter_particles(const Domain& domain, double h, std::uint64_t seed) {
  ParticleSet ps = hex_particles(domain, h);
  Rng rng(seed);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.boundary[i]) continue;
    // Radius 0.3 h u, uniform direction (by rejection, see rng.h); a move that leaves the
    // domain or comes within 0.1 h of the boundary is drawn again, at most 10 times.
    for (int attempt = 0; attempt < 10; ++attempt) {
      const double radius = 0.3 * h * rng.uniform();
      double ux, uy;
      rng.unit_vector(ux, uy);
      const Point q{ps.points[i].x + radius * ux, ps.points[i].y + radius * uy};
      if (domain.contains(q) && domain.distance_to_boundary(q) >= 0.1 * h) {
        ps.points[i] = q;
        break;
      }
    }
  }
  return ps;
}

} // namespace psm::mesh::detail

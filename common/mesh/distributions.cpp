// The distribution registry, the steps every distribution shares, and generate().
#include "common/mesh/distributions.h"

#include "common/mesh/distributions_detail.h"
#include "common/mesh/point_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace psm::mesh {

namespace {

// D3: minimum angle bound 28 degrees, B = sin^2(28 deg) = 0.2204 (docs/cases.md, D1-D5); CGAL's
// refinement terminates quickly with it on the rectangle and the dog-bone (no small input
// angles). The size bound is on the longest edge of a triangle: measured on the 0.1 x 0.2
// rectangle at h = 5 mm, bound 1.0 h gives a mean edge of 0.69 h, 1.25 h 0.88 h, 1.4 h 0.98 h
// (mean nearest neighbour 0.80 h), so 1.4 h makes the mean edge about h like the other
// distributions.
constexpr double mesh_min_angle_deg = 28.0;
constexpr double mesh_size_factor = 1.4;

const std::vector<DistributionInfo> registry = {
    {Distribution::hex, "hex", "D1",
     "equilateral lattice of spacing h, rows horizontal, sides trimmed with half triangles", false},
    {Distribution::grid, "grid", "D2",
     "square grid of spacing h, each square split by a diagonal, diagonals alternating", false},
    {Distribution::mesh, "mesh", "D3",
     "Delaunay refinement mesh (CGAL, minimum angle 28 deg, edges up to 1.4 h): particles "
     "from FEM nodes",
     false},
    {Distribution::packed, "packed", "D4",
     "Poisson-disc packing (Bridson, k = 30) of mean spacing h, boundary particles on the "
     "boundary, constrained Delaunay of the centres",
     true},
    {Distribution::jitter, "jitter", "D5",
     "hex lattice with interior particles moved by up to 0.3 h in a random direction, "
     "constrained Delaunay of the moved particles",
     true},
};

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

} // namespace

const std::vector<DistributionInfo>& distribution_registry() {
  return registry;
}

std::optional<Distribution> find_distribution(std::string_view name) {
  for (const auto& d : registry)
    if (d.name == name) return d.id;
  return std::nullopt;
}

const DistributionInfo& info(Distribution d) {
  for (const auto& e : registry)
    if (e.id == d) return e;
  throw std::invalid_argument("unknown distribution id");
}

std::vector<std::string> distribution_names() {
  std::vector<std::string> names;
  for (const auto& d : registry)
    names.emplace_back(d.name);
  return names;
}

namespace detail {

double boundary_tolerance(const Domain& domain) {
  const BoundingBox b = domain.bounding_box();
  return 1e-12 * std::max(b.width(), b.height());
}

namespace {

/// Evenly spaced particles (spacing ~h) between arc lengths s0 and s1 of one loop, if the gap
/// is wider than 1.5 h; s1 may pass the loop's end (it wraps to its start).
void add_gap_particles(const Domain& domain, double h, double s0, double s1,
                       std::vector<Point>& added) {
  const double gap = s1 - s0;
  if (gap <= 1.5 * h) return;
  const int l = domain.loop_at(s0);
  const double start = domain.loop_start(l), length = domain.loop_perimeter(l);
  const int n = static_cast<int>(std::lround(gap / h));
  for (int j = 1; j < n; ++j) {
    double s = s0 + gap * j / n;
    if (s >= start + length) s -= length;
    added.push_back(domain.point_at(s));
  }
}

} // namespace

void add_corners(const Domain& domain, ParticleSet& ps) {
  for (const Curve& c : domain.boundary())
    ps.add(curve_point(c, 0.0), true);
}

void add_boundary_samples(const Domain& domain, double h, ParticleSet& ps) {
  for (const Curve& c : domain.boundary()) {
    // An arc gets a piece per third of a turn at least (a full circle 3, a half circle 2).
    int n_min = 1;
    if (const auto* a = std::get_if<Arc>(&c))
      n_min = static_cast<int>(std::ceil(
          std::abs(a->angle_end - a->angle_begin) / (2 * 3.14159265358979323846 / 3) - 1e-9));
    const int n = std::max(n_min, static_cast<int>(std::lround(curve_length(c) / h)));
    for (int k = 0; k < n; ++k)
      ps.add(curve_point(c, static_cast<double>(k) / n), true);
  }
}

std::vector<std::vector<std::pair<double, int>>> boundary_order(const Domain& domain,
                                                                const ParticleSet& ps) {
  std::vector<std::vector<std::pair<double, int>>> along(domain.n_loops());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.boundary[i]) {
      const double s = domain.arc_length_of(ps.points[i]);
      along[domain.loop_at(s)].push_back({s, static_cast<int>(i)});
    }
  for (auto& loop : along)
    std::sort(loop.begin(), loop.end());
  return along;
}

void fill_boundary_gaps(const Domain& domain, double h, ParticleSet& ps) {
  // Corners are particles, so a gap between consecutive boundary particles lies on one curve.
  std::vector<Point> added;
  const auto order = boundary_order(domain, ps);
  for (int l = 0; l < domain.n_loops(); ++l) {
    const auto& along = order[l];
    for (std::size_t k = 0; k < along.size(); ++k) {
      const double s0 = along[k].first;
      const double s1 =
          k + 1 < along.size() ? along[k + 1].first : along[0].first + domain.loop_perimeter(l);
      add_gap_particles(domain, h, s0, s1, added);
    }
  }
  if (added.empty()) return;
  // Interior particles too close to a new boundary particle would make slivers: drop them.
  const BoundingBox box = domain.bounding_box();
  PointGrid grid(box, h);
  for (std::size_t k = 0; k < added.size(); ++k)
    grid.insert(static_cast<int>(k), added[k]);
  ParticleSet out;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.boundary[i] || grid.any_within(ps.points[i], 0.5 * h) < 0)
      out.add(ps.points[i], ps.boundary[i]);
  for (const Point& p : added)
    out.add(p, true);
  ps = std::move(out);
}

void merge_duplicates(ParticleSet& ps, const BoundingBox& box, double cell, double tol) {
  PointGrid grid(box, cell);
  ParticleSet out;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const int j = grid.any_within(ps.points[i], tol);
    if (j < 0) {
      grid.insert(static_cast<int>(out.size()), ps.points[i]);
      out.add(ps.points[i], ps.boundary[i]);
    } else if (ps.boundary[i] && !out.boundary[j]) {
      out.points[j] = ps.points[i]; // the grid keeps the old position: within tol, harmless
      out.boundary[j] = 1;
    }
  }
  ps = std::move(out);
}

} // namespace detail

Mesh generate(const Domain& domain, const ParticleOptions& options) {
  const double h = options.spacing;
  if (!(h > 0) || !std::isfinite(h))
    throw std::invalid_argument("generate: spacing h must be > 0, got " + fmt_g(h));
  const BoundingBox box = domain.bounding_box();
  const double n_estimate = domain.area() / (h * h);
  if (n_estimate > 5e7)
    throw std::invalid_argument("generate: spacing h = " + fmt_g(h) + " would give about " +
                                fmt_g(n_estimate) + " particles (limit 5e7)");
  const DistributionInfo& d = info(options.distribution);
  const std::string origin =
      std::string(d.name) + " h=" + fmt_g(h) + " seed=" + std::to_string(options.seed);

  Mesh mesh;
  if (options.distribution == Distribution::mesh) {
    const double s = std::sin(mesh_min_angle_deg * 3.14159265358979323846 / 180.0);
    mesh = detail::delaunay_refinement(domain, h, s * s, mesh_size_factor * h);
  } else if (options.distribution == Distribution::grid && domain.is_axis_aligned_rectangle()) {
    mesh = detail::grid_rectangle_mesh(domain, h);
  } else {
    detail::ParticleSet ps;
    switch (options.distribution) {
    case Distribution::hex:
      ps = detail::hex_particles(domain, h);
      break;
    case Distribution::grid:
      ps = detail::grid_particles(domain, h);
      break;
    case Distribution::packed:
      ps = detail::packed_particles(domain, h, options.seed);
      break;
    case Distribution::jitter:
      ps = detail::jitter_particles(domain, h, options.seed);
      break;
    case Distribution::mesh:
      break;
    }
    detail::merge_duplicates(ps, box, h, 1e-9 * h);
    mesh = detail::constrained_delaunay(domain, ps);
  }
  mesh.origin = origin;
  mesh.node_tag.resize(mesh.points.size()); // the particle's index before renumbering
  std::iota(mesh.node_tag.begin(), mesh.node_tag.end(), 0LL);
  validate_and_orient(mesh, origin);
  renumber(mesh, options.renumbering);
  return mesh;
}

} // namespace psm::mesh

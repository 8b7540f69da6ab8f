#include "common/mesh/mesh.h"

#include "common/mesh/mesh_detail.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <tuple>

namespace psm::mesh {

namespace {

/// An edge of a triangle, with its undirected key.
struct EdgeRec {
  std::uint64_t key; ///< min(a, b) << 32 | max(a, b)
  int a, b, triangle, local;
};

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

/// All 3 n_triangles edges, sorted by undirected key, then by triangle and local index.
/// A counting sort by the smaller node, then a sort of each (small) bucket by the larger one:
/// O(n), which matters for the 10^6-triangle meshes of the benchmarks.
std::vector<EdgeRec> sorted_edges(const Mesh& mesh) {
  int max_index = -1;
  for (const auto& tri : mesh.triangles)
    for (int v : tri) {
      if (v < 0) throw MeshError("mesh: negative node index " + std::to_string(v));
      max_index = std::max(max_index, v);
    }
  std::vector<int> start(static_cast<std::size_t>(max_index) + 2, 0);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++start[std::min(tri[k], tri[(k + 1) % 3]) + 1];
  for (std::size_t i = 1; i < start.size(); ++i)
    start[i] += start[i - 1];
  std::vector<int> fill(start.begin(), start.end() - 1);
  std::vector<EdgeRec> e(3 * mesh.triangles.size());
  for (int t = 0; t < mesh.n_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      e[fill[std::min(a, b)]++] = {edge_key(a, b), a, b, t, k};
    }
  }
  // Within a bucket the edges are in (triangle, local) order; a stable sort by key keeps it.
  const auto by_key = [](const EdgeRec& x, const EdgeRec& y) { return x.key < y.key; };
  for (std::size_t v = 0; v + 1 < start.size(); ++v) {
    const auto first = e.begin() + start[v], last = e.begin() + start[v + 1];
    if (last - first <= 16) {
      for (auto i = first + 1; i < last; ++i) // insertion sort: stable
        for (auto j = i; j > first && by_key(*j, *(j - 1)); --j)
          std::iter_swap(j, j - 1);
    } else {
      std::stable_sort(first, last, by_key);
    }
  }
  return e;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// "triangle 7 (nodes 1 (x, y) 2 (x, y) 3 (x, y))", with the file's line and node tags if known.
std::string describe(const Mesh& mesh, int t, const detail::SourceLabels& labels) {
  const auto& tri = mesh.triangles[t];
  std::string s = "triangle " + std::to_string(t) + " (";
  if (static_cast<std::size_t>(t) < labels.triangle_line.size())
    s += "line " + std::to_string(labels.triangle_line[t]) + ", ";
  s += "nodes";
  for (int k = 0; k < 3; ++k) {
    const int i = tri[k];
    const bool tagged = i >= 0 && static_cast<std::size_t>(i) < labels.node_tag.size();
    s += " " + (tagged ? std::to_string(labels.node_tag[i]) : std::to_string(i));
    if (i >= 0 && i < mesh.n_points())
      s += " (" + fmt(mesh.points[i].x) + ", " + fmt(mesh.points[i].y) + ")";
  }
  return s + ")";
}

std::string prefix(const std::string& source) {
  return source.empty() ? "mesh: " : source + ": ";
}

/// Hilbert index of cell (x, y) on a 2^16 x 2^16 grid (the classic xy2d rotation algorithm).
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  constexpr std::uint32_t n = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0;
    const std::uint32_t ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = n - 1 - x, y = n - 1 - y;
      std::swap(x, y);
    }
  }
  return d;
}

} // namespace

double Mesh::signed_area(int t) const {
  const auto& tri = triangles[t];
  const Point a = points[tri[0]], b = points[tri[1]], c = points[tri[2]];
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

std::vector<BoundaryEdge> boundary_edges(const Mesh& mesh) {
  const std::vector<EdgeRec> e = sorted_edges(mesh);
  std::vector<EdgeRec> once;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && e[j].key == e[i].key)
      ++j;
    if (j - i == 1) once.push_back(e[i]);
    i = j;
  }
  // In a counter-clockwise triangle the domain is left of each edge a -> b: keep the direction.
  std::sort(once.begin(), once.end(), [](const EdgeRec& x, const EdgeRec& y) {
    return x.triangle != y.triangle ? x.triangle < y.triangle : x.local < y.local;
  });
  std::vector<BoundaryEdge> out;
  out.reserve(once.size());
  for (const EdgeRec& r : once)
    out.push_back({r.a, r.b, r.triangle});
  return out;
}

void validate_and_orient(Mesh& mesh, const std::string& source, double rel_tol) {
  detail::validate_and_orient(mesh, source, rel_tol, {});
}

void detail::validate_and_orient(Mesh& mesh, const std::string& source, double rel_tol,
                                 const SourceLabels& labels) {
  const auto describe = [&](const Mesh& m, int t) { return ::psm::mesh::describe(m, t, labels); };
  const std::string where = prefix(source);
  if (mesh.triangles.empty()) throw MeshError(where + "the mesh has no triangles");
  if (mesh.region.empty()) mesh.region.assign(mesh.triangles.size(), 0);
  if (mesh.region.size() != mesh.triangles.size())
    throw MeshError(where + "region has " + std::to_string(mesh.region.size()) +
                    " entries, expected one per triangle (" +
                    std::to_string(mesh.triangles.size()) + ")");
  for (int i = 0; i < mesh.n_points(); ++i)
    if (!std::isfinite(mesh.points[i].x) || !std::isfinite(mesh.points[i].y))
      throw MeshError(where + "point " + std::to_string(i) + " has non-finite coordinates");
  std::vector<char> used(mesh.points.size(), 0);
  for (int t = 0; t < mesh.n_triangles(); ++t)
    for (int i : mesh.triangles[t]) {
      if (i < 0 || i >= mesh.n_points())
        throw MeshError(where + describe(mesh, t) + ": node index " + std::to_string(i) +
                        " is out of range, expected 0 <= index < " +
                        std::to_string(mesh.n_points()));
      used[i] = 1;
    }
  for (int i = 0; i < mesh.n_points(); ++i)
    if (!used[i])
      throw MeshError(where + "point " + std::to_string(i) + " (" + fmt(mesh.points[i].x) + ", " +
                      fmt(mesh.points[i].y) +
                      ") is used by no triangle; expected every particle to be a node");

  std::vector<double> area(mesh.triangles.size());
  double sum_abs = 0.0;
  int n_positive = 0, n_negative = 0;
  for (int t = 0; t < mesh.n_triangles(); ++t) {
    area[t] = mesh.signed_area(t);
    sum_abs += std::abs(area[t]);
    (area[t] > 0 ? n_positive : n_negative) += area[t] != 0 ? 1 : 0;
  }
  const double mean = sum_abs / mesh.n_triangles();
  const double min_abs = rel_tol * mean;
  for (int t = 0; t < mesh.n_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (area[t] == 0 || std::abs(area[t]) < min_abs || tri[0] == tri[1] || tri[1] == tri[2] ||
        tri[0] == tri[2])
      throw MeshError(where + describe(mesh, t) + " is degenerate: " +
                      (area[t] == 0 ? std::string("zero area (its nodes coincide or lie on a line)")
                                    : "area " + fmt(area[t])) +
                      ", expected |area| >= " + fmt(rel_tol) + " x the mean area" +
                      (mean > 0 ? " (" + fmt(min_abs) + ")" : std::string()) +
                      " and three distinct nodes");
  }
  if (n_positive == 0) {
    // Every triangle is clockwise: the whole mesh is consistently reversed, flip it.
    for (auto& tri : mesh.triangles)
      std::swap(tri[1], tri[2]);
  } else if (n_negative > 0) {
    const bool ccw = n_positive >= n_negative;
    for (int t = 0; t < mesh.n_triangles(); ++t)
      if ((area[t] > 0) != ccw)
        throw MeshError(where + describe(mesh, t) + " is inverted: signed area " + fmt(area[t]) +
                        ", expected " + (ccw ? "> 0" : "< 0") + " like the other triangles (" +
                        std::to_string(ccw ? n_positive : n_negative) + " of " +
                        std::to_string(mesh.n_triangles()) + " are " +
                        (ccw ? "counter-clockwise" : "clockwise") + ")");
  }
  // A directed edge used twice means two triangles overlap (a fold), which the area signs
  // alone do not reveal; an undirected edge can border at most two triangles.
  const std::vector<EdgeRec> e = sorted_edges(mesh);
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i;
    while (j < e.size() && e[j].key == e[i].key)
      ++j;
    if (j - i > 2 || (j - i == 2 && e[i].a == e[i + 1].a))
      throw MeshError(where + describe(mesh, e[i + 1].triangle) + " overlaps " +
                      describe(mesh, e[i].triangle) + ": edge " + std::to_string(e[i].a) + "-" +
                      std::to_string(e[i].b) +
                      " is shared in the same direction or by more than two triangles");
    i = j;
  }
}

MeshQuality quality(const Mesh& mesh) {
  MeshQuality q;
  q.n_points = mesh.n_points();
  q.n_triangles = mesh.n_triangles();
  if (mesh.triangles.empty()) return q;
  constexpr double rad_to_deg = 180.0 / 3.14159265358979323846;
  q.min_angle_deg = 180.0;
  int n_obtuse = 0;
  for (const auto& tri : mesh.triangles) {
    double max_angle = 0.0;
    for (int k = 0; k < 3; ++k) {
      const Point o = mesh.points[tri[k]], u = mesh.points[tri[(k + 1) % 3]],
                  v = mesh.points[tri[(k + 2) % 3]];
      const double ux = u.x - o.x, uy = u.y - o.y, vx = v.x - o.x, vy = v.y - o.y;
      const double angle = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * rad_to_deg;
      q.min_angle_deg = std::min(q.min_angle_deg, angle);
      max_angle = std::max(max_angle, angle);
    }
    q.max_angle_deg = std::max(q.max_angle_deg, max_angle);
    if (max_angle > 90.0 + 1e-9) ++n_obtuse;
  }
  q.obtuse_fraction = static_cast<double>(n_obtuse) / mesh.n_triangles();
  // Edge statistics over distinct edges (an interior edge counts once).
  const std::vector<EdgeRec> e = sorted_edges(mesh);
  q.min_edge = INFINITY;
  double sum = 0.0;
  int n_edges = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (i > 0 && e[i].key == e[i - 1].key) continue;
    const Point a = mesh.points[e[i].a], b = mesh.points[e[i].b];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    q.min_edge = std::min(q.min_edge, len);
    q.max_edge = std::max(q.max_edge, len);
    sum += len;
    ++n_edges;
  }
  q.mean_edge = sum / n_edges;
  return q;
}

std::string to_string(const MeshQuality& q) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%d points, %d triangles, angles %.2f..%.2f deg, %.1f%% obtuse, edges "
                "%.4g..%.4g m (mean %.4g m)",
                q.n_points, q.n_triangles, q.min_angle_deg, q.max_angle_deg,
                100.0 * q.obtuse_fraction, q.min_edge, q.max_edge, q.mean_edge);
  return buf;
}

std::vector<int> renumber(Mesh& mesh, Renumbering kind) {
  std::vector<int> new_index(mesh.points.size());
  std::iota(new_index.begin(), new_index.end(), 0);
  if (kind == Renumbering::none || mesh.points.empty()) return new_index;

  double x_min = INFINITY, y_min = INFINITY, x_max = -INFINITY, y_max = -INFINITY;
  for (const Point& p : mesh.points) {
    x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
  }
  // Square cells (the larger side of the bounding box spans the 2^16 grid) keep the curve's
  // locality the same in x and y.
  const double extent = std::max(x_max - x_min, y_max - y_min);
  const double scale = extent > 0 ? 65536.0 / extent : 0.0;
  auto index_of = [&](double x, double y) {
    auto cell = [&](double v, double v0) {
      const double c = std::floor((v - v0) * scale);
      return static_cast<std::uint32_t>(std::clamp(c, 0.0, 65535.0));
    };
    return hilbert_index(cell(x, x_min), cell(y, y_min));
  };

  const int n = mesh.n_points(), m = mesh.n_triangles();
  // Triangles by their centroid's Hilbert index (ties: the old order).
  std::vector<std::pair<std::uint64_t, int>> torder(m); // (centroid's index, old triangle)
  for (int t = 0; t < m; ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    const Point a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    torder[t] = {index_of((a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3), t};
  }
  std::sort(torder.begin(), torder.end());
  // Particles in the order the triangles first use them (hilbert), then, and for hilbert_points
  // alone, along their own curve; a particle of no triangle after all those of one. First use:
  // the sweep over the triangles meets new particles in increasing memory, so the gathers of the
  // force pass stream (docs/spring-model.md, "Particles in the order of first use").
  std::vector<int> first_use(n, m);
  if (kind == Renumbering::hilbert)
    for (int k = 0; k < m; ++k)
      for (int v : mesh.triangles[torder[k].second])
        first_use[v] = std::min(first_use[v], k);
  // (first use, Hilbert index, old index): ties keep the old order, so the result is deterministic.
  std::vector<std::tuple<int, std::uint64_t, int>> order(n); // std::get<2>(order[new]) = old
  for (int i = 0; i < n; ++i)
    order[i] = {first_use[i], index_of(mesh.points[i].x, mesh.points[i].y), i};
  std::sort(order.begin(), order.end());
  std::vector<Point> points(n);
  for (int k = 0; k < n; ++k) {
    new_index[std::get<2>(order[k])] = k;
    points[k] = mesh.points[std::get<2>(order[k])];
  }
  mesh.points = std::move(points);
  if (mesh.node_tag.size() == static_cast<std::size_t>(n)) {
    std::vector<long long> tags(n);
    for (int k = 0; k < n; ++k)
      tags[k] = mesh.node_tag[std::get<2>(order[k])];
    mesh.node_tag = std::move(tags);
  }
  for (EdgeGroup& g : mesh.edge_groups)
    for (auto& e : g.edges)
      e = {new_index[e[0]], new_index[e[1]]};

  std::vector<std::array<int, 3>> triangles(m);
  const bool has_region = mesh.region.size() == mesh.triangles.size();
  std::vector<int> region(has_region ? m : 0);
  for (int k = 0; k < m; ++k) {
    triangles[k] = mesh.triangles[torder[k].second];
    for (int& v : triangles[k])
      v = new_index[v];
    if (has_region) region[k] = mesh.region[torder[k].second];
  }
  mesh.triangles = std::move(triangles);
  if (has_region) mesh.region = std::move(region);
  return new_index;
}

} // namespace psm::mesh

#include "solver/failure/edge_topology.h"

#include "solver/model/calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace psm::solver {

namespace {
std::uint64_t edge_key(int p, int q) {
  const std::uint64_t lo = static_cast<std::uint32_t>(std::min(p, q));
  const std::uint64_t hi = static_cast<std::uint32_t>(std::max(p, q));
  return (hi << 32) | lo;
}

/// A compressed row of each of n rows from (row, value) pairs given in increasing value order.
template <class ForEach>
void build_rows(int n, ForEach for_each, std::vector<int>& begin, std::vector<int>& value) {
  begin.assign(n + 1, 0);
  for_each([&](int row, int) { ++begin[row + 1]; });
  for (int p = 0; p < n; ++p)
    begin[p + 1] += begin[p];
  value.resize(begin.back());
  std::vector<int> next(begin.begin(), begin.end() - 1);
  for_each([&](int row, int v) { value[next[row]++] = v; });
}
} // namespace

EdgeTopology::EdgeTopology(const mesh::Mesh& mesh, double thickness)
    : x0_(mesh.points), triangles_(mesh.triangles), thickness_(thickness) {
  const int n_tri = n_triangles(), n_pts = mesh.n_points();
  geometry_.resize(7 * static_cast<size_t>(n_tri));
  triangle_edges_.resize(n_tri);
  volume_.assign(n_pts, 0.0);
  radius_.assign(n_pts, INFINITY);
  for (int t = 0; t < n_tri; ++t) {
    const std::array<int, 3>& tri = triangles_[t];
    const Corners x = {x0_[tri[0]], x0_[tri[1]], x0_[tri[2]]};
    const double two_a =
        (x[1].x - x[0].x) * (x[2].y - x[0].y) - (x[2].x - x[0].x) * (x[1].y - x[0].y);
    double* g = &geometry_[7 * static_cast<size_t>(t)];
    for (int i = 0; i < 3; ++i) {
      const mesh::Point& p = x[(i + 1) % 3];
      const mesh::Point& q = x[(i + 2) % 3];
      g[i] = (p.y - q.y) / two_a;     // dN_i/dx
      g[3 + i] = (q.x - p.x) / two_a; // dN_i/dy
    }
    g[6] = 0.5 * std::abs(two_a);
    for (int c = 0; c < 3; ++c)
      volume_[tri[c]] += thickness * g[6] / 3.0;
    for (int i = 0; i < 3; ++i) {
      const int a = tri[i], b = tri[(i + 1) % 3];
      const auto [it, inserted] = edge_of_.try_emplace(edge_key(a, b), n_edges());
      if (inserted) {
        Edge e;
        e.a = std::min(a, b), e.b = std::max(a, b);
        const double dx = x0_[e.b].x - x0_[e.a].x, dy = x0_[e.b].y - x0_[e.a].y;
        e.length = std::hypot(dx, dy);
        e.ex = dx / e.length, e.ey = dy / e.length;
        e.tri[0] = t, e.pair[0] = i;
        edges_.push_back(e);
      } else {
        Edge& e = edges_[it->second];
        if (e.tri[1] >= 0) throw std::invalid_argument("mesh edge used by more than two triangles");
        e.tri[1] = t, e.pair[1] = i;
      }
      Edge& e = edges_[it->second];
      e.contact_area += thickness * dual_share(x, i); // A_c = t * barycentric dual length
      triangle_edges_[t][i] = it->second;
    }
  }
  for (const Edge& e : edges_) {
    radius_[e.a] = std::min(radius_[e.a], 0.5 * e.length);
    radius_[e.b] = std::min(radius_[e.b], 0.5 * e.length);
  }
  build_rows(
      n_pts,
      [&](auto add) {
        for (int t = 0; t < n_tri; ++t)
          for (int p : triangles_[t])
            add(p, t);
      },
      particle_tri_begin_, particle_tri_);
  build_rows(
      n_pts,
      [&](auto add) {
        for (int e = 0; e < n_edges(); ++e)
          add(edges_[e].a, e), add(edges_[e].b, e);
      },
      particle_edge_begin_, particle_edge_);
  area_.resize(n_tri);
  for (int t = 0; t < n_tri; ++t)
    area_[t] = geometry_[7 * static_cast<size_t>(t) + 6];
}

int EdgeTopology::find_edge(int p, int q) const {
  const auto it = edge_of_.find(edge_key(p, q));
  return it == edge_of_.end() ? -1 : it->second;
}

} // namespace psm::solver

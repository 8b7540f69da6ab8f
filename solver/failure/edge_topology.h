#pragma once
// The triangle/edge topology of a failure scene (docs/failure.md): the mesh's edges (one
// particle pair with its conventional springs in one or two triangles), numbered in order of
// first appearance in the Hilbert-ordered triangle list; each triangle's edges and shape
// functions; each particle's triangles and edges in increasing order (the summation order of
// the particle stresses); the particles' radii and volumes. Built once, never changed.
#include "common/mesh/mesh.h"

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace psm::solver {

/// An edge of the mesh: one particle pair with its conventional springs in one or two triangles.
struct Edge {
  int a = 0, b = 0;          ///< particles, a < b
  int tri[2] = {-1, -1};     ///< triangles using it (tri[1] = -1 on the boundary)
  int pair[2] = {-1, -1};    ///< its pair index in each triangle
  double length = 0.0;       ///< d [m]
  double ex = 0.0, ey = 0.0; ///< unit vector a -> b
  double contact_area = 0.0; ///< A_c = t * barycentric dual length [m^2]
};

/// Normal (opening positive) and tangential relative displacement of edge e at u.
inline void relative_displacement(const Edge& e, const double* u, double& dn, double& ds) {
  const double dux = u[2 * e.b] - u[2 * e.a], duy = u[2 * e.b + 1] - u[2 * e.a + 1];
  dn = dux * e.ex + duy * e.ey;
  ds = -dux * e.ey + duy * e.ex;
}

class EdgeTopology {
public:
  /// Throws std::invalid_argument for an edge used by more than two triangles.
  EdgeTopology(const mesh::Mesh& mesh, double thickness);

  int n_particles() const { return static_cast<int>(x0_.size()); }
  int n_triangles() const { return static_cast<int>(triangles_.size()); }
  int n_edges() const { return static_cast<int>(edges_.size()); }
  double thickness() const { return thickness_; }
  const std::vector<mesh::Point>& x0() const { return x0_; }
  const std::array<int, 3>& triangle(int t) const { return triangles_[t]; }
  const Edge& edge(int e) const { return edges_[e]; }
  const std::vector<Edge>& edges() const { return edges_; }
  int find_edge(int p, int q) const; ///< -1 if p, q share no edge
  /// Edge i of triangle t joins its corners i and i + 1.
  const std::array<int, 3>& triangle_edges(int t) const { return triangle_edges_[t]; }
  /// dN_0..2/dx, dN_0..2/dy of triangle t (the CST's B).
  const double* shape_gradients(int t) const { return &geometry_[7 * static_cast<size_t>(t)]; }
  double area(int t) const { return area_[t]; }     ///< [m^2]
  double radius(int p) const { return radius_[p]; } ///< half the shortest initial bond of p
  double volume(int p) const { return volume_[p]; } ///< t * sum of A/3 over p's triangles
  /// The triangles / edges of particle p, increasing.
  std::span<const int> particle_triangles(int p) const {
    return {particle_tri_.data() + particle_tri_begin_[p],
            static_cast<size_t>(particle_tri_begin_[p + 1] - particle_tri_begin_[p])};
  }
  std::span<const int> particle_edges(int p) const {
    return {particle_edge_.data() + particle_edge_begin_[p],
            static_cast<size_t>(particle_edge_begin_[p + 1] - particle_edge_begin_[p])};
  }

private:
  std::vector<mesh::Point> x0_;
  std::vector<std::array<int, 3>> triangles_;
  double thickness_ = 1.0;
  std::vector<double> geometry_; ///< 7 per triangle: b_0..2, c_0..2, area
  std::vector<double> area_;     ///< per triangle [m^2] (contiguous for the gather)
  std::vector<Edge> edges_;
  std::unordered_map<std::uint64_t, int> edge_of_;
  std::vector<std::array<int, 3>> triangle_edges_;
  std::vector<double> radius_, volume_;
  std::vector<int> particle_tri_begin_, particle_tri_;
  std::vector<int> particle_edge_begin_, particle_edge_;
};

} // namespace psm::solver

#pragma once
// The particle/triangle mesh shared by both solvers: particles are the triangles' nodes.
#include "common/mesh/geometry.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace psm::mesh {

/// Error in a mesh (degenerate or inverted triangle, malformed mesh file). The message names the
/// file (if any), the triangle or line, the value and what was expected.
class MeshError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A Gmsh physical group of lines (dimension 1): its name ("" if the file names none), its tag,
/// and its 2-node line elements as pairs of mesh nodes.
struct EdgeGroup {
  std::string name;
  int tag = 0;
  std::vector<std::array<int, 2>> edges;
};

struct Mesh {
  std::vector<Point> points;                 ///< particle centres (the triangles' nodes)
  std::vector<std::array<int, 3>> triangles; ///< node indices, counter-clockwise
  std::vector<int> region;                   ///< per triangle material region (0 by default)
  std::string origin;                        ///< how it was made ("hex h=0.005", "gmsh:file")
  /// Per particle: the Gmsh node tag, or for a generated mesh the particle's index before
  /// renumbering (kept through renumber(), so results can be traced back to the input).
  std::vector<long long> node_tag;
  std::vector<EdgeGroup> edge_groups; ///< Gmsh physical line groups (empty when generated)
  /// Gmsh physical surface groups: (tag, name) of the regions the file names.
  std::vector<std::pair<int, std::string>> region_names;

  int n_points() const { return static_cast<int>(points.size()); }
  int n_triangles() const { return static_cast<int>(triangles.size()); }
  double signed_area(int t) const;
};

/// One boundary edge (an edge used by exactly one triangle), from node a to node b so that the
/// domain lies to its left, and the triangle it belongs to.
struct BoundaryEdge {
  int a, b, triangle;
};
std::vector<BoundaryEdge> boundary_edges(const Mesh& mesh);

/// Checks every triangle: zero or tiny area (|A| < rel_tol * mean area) is "degenerate", a
/// clockwise triangle in a counter-clockwise mesh is "inverted"; if every triangle is clockwise
/// the whole mesh is reoriented. Also rejects out-of-range node indices and unused points.
/// Throws MeshError naming `source`, the triangle index, its nodes and its area.
void validate_and_orient(Mesh& mesh, const std::string& source, double rel_tol = 1e-10);

struct MeshQuality {
  int n_points = 0;
  int n_triangles = 0;
  double min_angle_deg = 0.0;
  double max_angle_deg = 0.0;
  double obtuse_fraction = 0.0; ///< share of triangles with an angle > 90 degrees (+1e-9)
  double min_edge = 0.0;
  double max_edge = 0.0;
  double mean_edge = 0.0;
};
MeshQuality quality(const Mesh& mesh);
std::string to_string(const MeshQuality& q); ///< one line for logs and summaries

enum class Renumbering {
  none,
  hilbert,       ///< triangles by their centroid's Hilbert index, particles by their first use
  hilbert_points ///< the same triangles, particles along their own Hilbert curve
};
/// The names of particles.renumbering (common/model/names.h reads the table).
constexpr std::array<std::pair<Renumbering, std::string_view>, 3> names_of(Renumbering) {
  return {{{Renumbering::hilbert, "hilbert"},
           {Renumbering::hilbert_points, "hilbert-points"},
           {Renumbering::none, "none"}}};
}
/// Reorders triangles by their centroid's Hilbert index (ties: the old order) and particles by
/// the first triangle that uses them (hilbert) or along their own Hilbert curve
/// (hilbert_points), so that neighbours in space are neighbours in memory; the triangles' order
/// and corners are the same for both, so each particle's force is summed in the same order.
/// Returns new_index[old_index] of points.
std::vector<int> renumber(Mesh& mesh, Renumbering kind);

} // namespace psm::mesh

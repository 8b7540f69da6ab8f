// Everything that uses CGAL: the constrained Delaunay triangulation of a particle set and the
// Delaunay refinement mesh (D3). Kept in one file because CGAL's headers are slow to compile.
#include "common/mesh/distributions_detail.h"

#include <algorithm>
#include <deque>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace psm::mesh::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

struct VertexInfo {
  int index = -1; ///< particle index; -1 for a Steiner point of the refinement
};
struct FaceInfo {
  int nesting = -1; ///< number of constraints crossed from the infinite face; odd = inside
};

// The default intersection tag (no constraint intersections that need constructions): the
// boundary loop is simple, and a crossing would be a bug, reported by an exception.
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<
    K, CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>>;
using Cdt =
    CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

using MeshVb = CGAL::Delaunay_mesh_vertex_base_2<K, Vb>;
using MeshFb = CGAL::Delaunay_mesh_face_base_2<K>;
using MeshCdt = CGAL::Constrained_Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<MeshVb, MeshFb>>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<MeshCdt>;

/// Nesting level of every face (the flood fill of CGAL's polygon-with-holes example): faces
/// reached from the infinite face without crossing a constraint are level 0, and so on. This
/// is exact (predicates only), where a centroid test could misjudge faces along curved sides.
void mark_nesting(Cdt& cdt) {
  for (auto f : cdt.all_face_handles())
    f->info().nesting = -1;
  std::deque<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int level) {
    std::deque<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i)))
          border.push_back(Cdt::Edge(f, i));
        else
          queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    const Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
  }
}

} // namespace

Mesh constrained_delaunay(const Domain& domain, const ParticleSet& ps) {
  const int n = static_cast<int>(ps.size());
  std::vector<std::pair<K::Point_2, VertexInfo>> input(n);
  for (int i = 0; i < n; ++i)
    input[i] = {{ps.points[i].x, ps.points[i].y}, VertexInfo{i}};
  Cdt cdt;
  cdt.insert(input.begin(), input.end()); // spatially sorted insertion of the whole range
  std::vector<Cdt::Vertex_handle> handle(n);
  for (auto v : cdt.finite_vertex_handles())
    handle[v->info().index] = v;
  for (int i = 0; i < n; ++i)
    if (handle[i] == Cdt::Vertex_handle())
      throw MeshError("constrained Delaunay: particle " + std::to_string(i) +
                      " coincides with another one");

  // The boundary particles of each loop in order along it, joined by constraints.
  try {
    for (const auto& along : boundary_order(domain, ps)) {
      if (along.size() < 3)
        throw MeshError("constrained Delaunay: fewer than 3 particles on a boundary loop");
      for (std::size_t k = 0; k < along.size(); ++k)
        cdt.insert_constraint(handle[along[k].second],
                              handle[along[(k + 1) % along.size()].second]);
    }
  } catch (const MeshError&) {
    throw;
  } catch (const std::exception& e) {
    throw MeshError(std::string("constrained Delaunay: the boundary constraints intersect (") +
                    e.what() + ")");
  }
  mark_nesting(cdt);

  Mesh mesh;
  mesh.points = ps.points;
  for (auto f : cdt.finite_face_handles())
    if (f->info().nesting % 2 == 1)
      mesh.triangles.push_back(
          {f->vertex(0)->info().index, f->vertex(1)->info().index, f->vertex(2)->info().index});
  mesh.region.assign(mesh.triangles.size(), 0);
  return mesh;
}

Mesh delaunay_refinement(const Domain& domain, double h, double shape_bound, double size_bound) {
  MeshCdt cdt;
  // The boundary: segments split at spacing ~h, arcs into chords of ~h/2 (the refinement
  // only ever splits these chords further, at their midpoints).
  // A full circle is split into at least 3 chords, any other arc into 2.
  for (int l = 0; l < domain.n_loops(); ++l) {
    std::vector<MeshCdt::Vertex_handle> loop;
    for (int i = domain.loop_begin(l); i < domain.loop_end(l); ++i) {
      const Curve& c = domain.boundary()[i];
      const bool arc = std::holds_alternative<Arc>(c);
      const bool full = arc && domain.loop_end(l) - domain.loop_begin(l) == 1;
      const double piece = arc ? h / 2 : h;
      const int n = std::max(full  ? 3
                             : arc ? 2
                                   : 1,
                             static_cast<int>(std::lround(curve_length(c) / piece)));
      for (int k = 0; k < n; ++k) {
        const Point p = curve_point(c, static_cast<double>(k) / n);
        loop.push_back(cdt.insert(MeshCdt::Point(p.x, p.y)));
        loop.back()->info().index = 0; // an input point: never moved
      }
    }
    for (std::size_t k = 0; k < loop.size(); ++k)
      if (loop[k] != loop[(k + 1) % loop.size()])
        cdt.insert_constraint(loop[k], loop[(k + 1) % loop.size()]);
  }

  // Seeds inside the holes: the faces connected to them are not meshed.
  std::vector<MeshCdt::Point> seeds;
  for (int hole = 1; hole < domain.n_loops(); ++hole)
    seeds.emplace_back(domain.hole_point(hole).x, domain.hole_point(hole).y);
  CGAL::Delaunay_mesher_2<MeshCdt, Criteria> mesher(cdt, Criteria(shape_bound, size_bound));
  mesher.set_seeds(seeds.begin(), seeds.end(), false);
  mesher.refine_mesh();

  // Steiner points on the constrained boundary lie on chords; those of arc chords are off the
  // arc by at most the chord's sagitta (h^2 / (32 R)): project them onto the boundary. The move
  // is tiny against the triangles' heights, so the triangulation is kept as it is.
  for (auto e : cdt.finite_edges()) {
    if (!cdt.is_constrained(e)) continue;
    for (int k : {cdt.cw(e.second), cdt.ccw(e.second)}) {
      const auto v = e.first->vertex(k);
      if (v->info().index != -1) continue;
      const Point p{v->point().x(), v->point().y()};
      const Point q = domain.point_at(domain.arc_length_of(p));
      v->set_point(MeshCdt::Point(q.x, q.y));
      v->info().index = 0;
    }
  }

  Mesh mesh;
  for (auto v : cdt.finite_vertex_handles())
    v->info().index = -1;
  for (auto f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const auto v = f->vertex(k);
      if (v->info().index < 0) {
        v->info().index = mesh.n_points();
        mesh.points.push_back({v->point().x(), v->point().y()});
      }
      tri[k] = v->info().index;
    }
    mesh.triangles.push_back(tri);
  }
  mesh.region.assign(mesh.triangles.size(), 0);
  return mesh;
}

} // namespace psm::mesh::detail

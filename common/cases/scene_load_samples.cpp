// The loads of a case as point samples (scene.h, load_samples): what an element of any order
// integrates against its shape functions (the FEM at fem.degree 2 and 3). The P1 nodal forces of
// the particle solver are build_load_vector's (scene_loads.cpp); both evaluate the same
// expressions at the same kind of points.
#include "common/cases/case_expressions.h"
#include "common/cases/scene.h"
#include "common/norms/quadrature.h"

#include <cmath>

namespace psm::cases {

std::vector<model::LoadSample> load_samples(const CaseSpec& spec, const mesh::Mesh& m,
                                            int line_points, int triangle_degree) {
  std::vector<model::LoadSample> out;
  const double t = spec.geometry.thickness;
  const norms::LineRule line = norms::gauss_legendre(line_points);
  const norms::TriangleRule area_rule = norms::triangle_rule(triangle_degree);
  for (std::size_t k = 0; k < spec.loads.size(); ++k) {
    const Load& load = spec.loads[k];
    const std::string key = "loads." + std::to_string(k);
    switch (load.kind) {
    case Load::Kind::traction:
    case Load::Kind::pressure: {
      const bool pressure = load.kind == Load::Kind::pressure;
      const SpatialValue first(spec, pressure ? load.pressure : load.traction_x, load.expression_x,
                               key + (pressure ? ".pressure" : ".traction.0"));
      const SpatialValue second(spec, load.traction_y, load.expression_y, key + ".traction.1");
      for (const mesh::BoundaryEdge& e : select_edges(m, load.on, spec.file, key)) {
        const mesh::Point &a = m.points[e.a], &b = m.points[e.b];
        const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
        for (std::size_t q = 0; q < line.points.size(); ++q) {
          const double s = line.points[q], x = a.x + s * dx, y = a.y + s * dy;
          const double w = line.weights[q] * len * t;
          model::LoadSample p{e.triangle, x, y, 0.0, 0.0};
          if (pressure) { // -p n, n = (dy, -dx) / L the outward normal of a -> b
            const double v = first(x, y);
            p.fx = -w * v * dy / len, p.fy = w * v * dx / len;
          } else {
            p.fx = w * first(x, y), p.fy = w * second(x, y);
          }
          out.push_back(p);
        }
      }
      break;
    }
    case Load::Kind::force: {
      // The particle nearest to the point (build_load_vector checks its distance), in the first
      // triangle that has it as a corner: one sample, all of the force.
      const int n = nearest_node(m, load.on.x, load.on.y);
      int owner = -1;
      for (int tr = 0; tr < m.n_triangles() && owner < 0; ++tr)
        for (int c : m.triangles[tr])
          if (c == n) owner = tr;
      out.push_back({owner, m.points[n].x, m.points[n].y, load.force_x, load.force_y});
      break;
    }
    case Load::Kind::body_force: {
      const SpatialValue bx(spec, load.body_x, load.expression_x, key + ".body_force.0");
      const SpatialValue by(spec, load.body_y, load.expression_y, key + ".body_force.1");
      for (int tr = 0; tr < m.n_triangles(); ++tr) {
        const std::array<int, 3>& n = m.triangles[tr];
        const double area = std::abs(m.signed_area(tr));
        for (std::size_t q = 0; q < area_rule.points.size(); ++q) {
          const std::array<double, 3>& l = area_rule.points[q];
          double x = 0.0, y = 0.0;
          for (int i = 0; i < 3; ++i)
            x += l[i] * m.points[n[i]].x, y += l[i] * m.points[n[i]].y;
          const double w = area_rule.weights[q] * area * t;
          out.push_back({tr, x, y, w * bx(x, y), w * by(x, y)});
        }
      }
      break;
    }
    }
  }
  return out;
}

} // namespace psm::cases

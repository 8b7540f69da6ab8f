// Loads as consistent nodal forces (tractions, pressures, point forces, body forces; uniform or
// given as expressions of x, y), the probes of a solution, and the summary quantities of a
// scene. Both solvers call these, so they load and measure identically.
#include "common/cases/case_expressions.h"
#include "common/cases/scene.h"
#include "common/cases/schema.h"
#include "common/norms/quadrature.h"

#include <cmath>
#include <sstream>

namespace psm::cases {

namespace {

double mean_edge_length(const mesh::Mesh& m) {
  double sum = 0.0;
  for (const auto& tri : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const mesh::Point &a = m.points[tri[k]], &b = m.points[tri[(k + 1) % 3]];
      sum += std::hypot(b.x - a.x, b.y - a.y);
    }
  return sum / (3.0 * static_cast<double>(m.triangles.size()));
}

/// The particle a force acts on and its distance from the load's point. Throws CaseError when
/// the nearest particle is farther than the mean edge length.
std::pair<int, double> loaded_particle(const CaseSpec& spec, const mesh::Mesh& m, std::size_t k) {
  const Load& load = spec.loads[k];
  const int n = nearest_node(m, load.on.x, load.on.y);
  const double d = std::hypot(m.points[n].x - load.on.x, m.points[n].y - load.on.y);
  const double tol = mean_edge_length(m);
  if (d > tol) {
    std::ostringstream s;
    s.precision(6);
    s << "the nearest particle, at (" << m.points[n].x << ", " << m.points[n].y << "), is " << d
      << " m away; expected a point within the mean edge length (" << tol
      << " m) of a particle: on or in the domain";
    throw CaseError(spec.file, "loads." + std::to_string(k) + ".point",
                    "[" + schema::format_double(load.on.x) + ", " +
                        schema::format_double(load.on.y) + "]",
                    s.str());
  }
  return {n, d};
}

} // namespace

namespace {

/// Consistent nodal forces of a traction t(x, y) on edge a -> b (P1):
///   f_a = t_th int_0^1 (1 - s) t(x(s)) L ds,  f_b = t_th int_0^1 s t(x(s)) L ds,
/// x(s) = x_a + s (x_b - x_a), by the 5-point Gauss-Legendre rule (exact to degree 9). A
/// pressure p(x, y) is the traction -p n, n = (dy, -dx) / L the outward normal of a -> b.
void add_edge_traction(const mesh::Mesh& m, const mesh::BoundaryEdge& e, const Load& load,
                       const SpatialValue& first, const SpatialValue& second, double thickness,
                       std::vector<double>& f) {
  static const norms::LineRule rule = norms::gauss_legendre(5);
  const mesh::Point &a = m.points[e.a], &b = m.points[e.b];
  const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  for (std::size_t q = 0; q < rule.points.size(); ++q) {
    const double s = rule.points[q];
    const double x = a.x + s * dx, y = a.y + s * dy;
    double tx = 0.0, ty = 0.0;
    if (load.kind == Load::Kind::pressure) {
      const double p = first(x, y);
      tx = -p * dy / len, ty = p * dx / len;
    } else {
      tx = first(x, y), ty = second(x, y);
    }
    const double w = rule.weights[q] * len * thickness;
    f[2 * e.a] += w * (1.0 - s) * tx, f[2 * e.a + 1] += w * (1.0 - s) * ty;
    f[2 * e.b] += w * s * tx, f[2 * e.b + 1] += w * s * ty;
  }
}

/// Consistent nodal forces of a body force b(x, y) on triangle tr (P1): f_i = t int N_i b dA by
/// the degree-6 rule, N_i the barycentric coordinate of corner i.
void add_triangle_body_force(const mesh::Mesh& m, int tr, const SpatialValue& bx,
                             const SpatialValue& by, double thickness, std::vector<double>& f) {
  const norms::TriangleRule& rule = norms::triangle_rule_degree6();
  const std::array<int, 3>& n = m.triangles[tr];
  const double area = std::abs(m.signed_area(tr));
  for (std::size_t q = 0; q < rule.points.size(); ++q) {
    const std::array<double, 3>& l = rule.points[q];
    double x = 0.0, y = 0.0;
    for (int i = 0; i < 3; ++i)
      x += l[i] * m.points[n[i]].x, y += l[i] * m.points[n[i]].y;
    const double w = rule.weights[q] * area * thickness, fx = bx(x, y), fy = by(x, y);
    for (int i = 0; i < 3; ++i)
      f[2 * n[i]] += w * l[i] * fx, f[2 * n[i] + 1] += w * l[i] * fy;
  }
}

} // namespace

std::vector<double> build_load_vector(const CaseSpec& spec, const mesh::Mesh& m) {
  std::vector<double> f(2 * static_cast<size_t>(m.n_points()), 0.0);
  const double t = spec.geometry.thickness;
  for (size_t k = 0; k < spec.loads.size(); ++k) {
    const Load& load = spec.loads[k];
    const std::string key = "loads." + std::to_string(k);
    switch (load.kind) {
    case Load::Kind::traction:
    case Load::Kind::pressure: {
      const std::vector<mesh::BoundaryEdge> edges = select_edges(m, load.on, spec.file, key);
      const bool pressure = load.kind == Load::Kind::pressure;
      const SpatialValue first(spec, pressure ? load.pressure : load.traction_x, load.expression_x,
                               key + (pressure ? ".pressure" : ".traction.0"));
      const SpatialValue second(spec, load.traction_y, load.expression_y, key + ".traction.1");
      if (!first.is_constant() || !second.is_constant()) {
        for (const mesh::BoundaryEdge& e : edges)
          add_edge_traction(m, e, load, first, second, t, f);
        break;
      }
      const double tx = first(0.0, 0.0), ty = second(0.0, 0.0), p = first(0.0, 0.0);
      // The edges are the mesh's boundary edges (chords of an arc): a uniform traction on a
      // P1 edge of length L gives t L / 2 to each end; a pressure p is the traction -p n with
      // n = (dy, -dx) / L the outward normal of the edge a -> b (the domain on its left).
      for (const mesh::BoundaryEdge& e : edges) {
        const double dx = m.points[e.b].x - m.points[e.a].x;
        const double dy = m.points[e.b].y - m.points[e.a].y;
        const double len = std::hypot(dx, dy);
        double fx = 0.5 * t * len * tx, fy = 0.5 * t * len * ty;
        if (pressure) fx = -0.5 * t * p * dy, fy = 0.5 * t * p * dx;
        for (int n : {e.a, e.b}) {
          f[2 * n] += fx;
          f[2 * n + 1] += fy;
        }
      }
      break;
    }
    case Load::Kind::force: {
      const int n = loaded_particle(spec, m, k).first;
      f[2 * n] += load.force_x;
      f[2 * n + 1] += load.force_y;
      break;
    }
    case Load::Kind::body_force: {
      const SpatialValue bx(spec, load.body_x, load.expression_x, key + ".body_force.0");
      const SpatialValue by(spec, load.body_y, load.expression_y, key + ".body_force.1");
      if (!bx.is_constant() || !by.is_constant()) {
        for (int tr = 0; tr < m.n_triangles(); ++tr)
          add_triangle_body_force(m, tr, bx, by, t, f);
        break;
      }
      // Consistent P1 nodal forces of a uniform body force b: b A t / 3 to each node.
      const double b_x = bx(0.0, 0.0), b_y = by(0.0, 0.0);
      for (int tr = 0; tr < m.n_triangles(); ++tr) {
        const double a = std::abs(m.signed_area(tr));
        for (int n : m.triangles[tr]) {
          f[2 * n] += b_x * a * t / 3.0;
          f[2 * n + 1] += b_y * a * t / 3.0;
        }
      }
      break;
    }
    }
  }
  return f;
}

std::vector<std::pair<std::string, double>> scene_quantities(const CaseSpec& spec,
                                                             const mesh::Mesh& m) {
  std::vector<std::pair<std::string, double>> q;
  // A Gmsh mesh has no particle spacing: its measured mean edge length instead.
  if (spec.geometry.kind == Geometry::Kind::gmsh)
    q.push_back({"mean_edge_length", mean_edge_length(m)});
  else
    q.push_back({"spacing", spec.particles.spacing});
  double worst = -1.0;
  for (std::size_t k = 0; k < spec.loads.size(); ++k)
    if (spec.loads[k].kind == Load::Kind::force)
      worst = std::max(worst, loaded_particle(spec, m, k).second);
  if (worst >= 0) q.push_back({"point_load_distance", worst});
  return q;
}

std::vector<std::pair<std::string, double>>
probe_quantities(const CaseSpec& spec, const mesh::Mesh& m, const std::vector<double>& u) {
  std::vector<std::pair<std::string, double>> q;
  for (std::size_t k = 0; k < spec.outputs.probes.size(); ++k) {
    const Probe& p = spec.outputs.probes[k];
    const std::vector<int> nodes =
        select_nodes(m, p.on, spec.file, "outputs.probes." + std::to_string(k));
    double sum = 0.0;
    for (int n : nodes) {
      if (p.component == Probe::Component::ux)
        sum += u[2 * n];
      else if (p.component == Probe::Component::uy)
        sum += u[2 * n + 1];
      else {
        const double rx = m.points[n].x - p.center_x, ry = m.points[n].y - p.center_y;
        const double r = std::hypot(rx, ry);
        if (r > 0) sum += (u[2 * n] * rx + u[2 * n + 1] * ry) / r; // u_r = u . e_r
      }
    }
    q.push_back({p.name, sum / static_cast<double>(nodes.size())});
  }
  return q;
}

} // namespace psm::cases

// Selectors: the sides and corners of the mesh's bounding box, the particle nearest to a point,
// and named edge groups (a domain's curves and loops, a Gmsh file's physical line groups).
#include "common/cases/scene.h"
#include "common/cases/schema.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace psm::cases {

namespace {

bool is_builtin(const std::string& name) {
  const auto& b = builtin_selectors();
  return std::find(b.begin(), b.end(), name) != b.end();
}

/// The selector names a mesh offers besides the built-in ones, for messages.
std::string group_names(const mesh::Mesh& m) {
  std::vector<std::string> names;
  for (const mesh::EdgeGroup& g : m.edge_groups) {
    const std::string n = g.name.empty() ? std::to_string(g.tag)
                          : g.tag > 0    ? g.name + " (" + std::to_string(g.tag) + ")"
                                         : g.name;
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  return names.empty() ? "none" : schema::join(names);
}

/// The edge groups a name picks: by name, or by tag where the name is a whole number.
std::vector<const mesh::EdgeGroup*> groups_named(const mesh::Mesh& m, const std::string& name) {
  int tag = 0;
  const auto r = std::from_chars(name.data(), name.data() + name.size(), tag);
  const bool numeric = r.ec == std::errc() && r.ptr == name.data() + name.size() && tag > 0;
  std::vector<const mesh::EdgeGroup*> out;
  for (const mesh::EdgeGroup& g : m.edge_groups)
    if ((!g.name.empty() && g.name == name) || (numeric && g.tag == tag)) out.push_back(&g);
  return out;
}

} // namespace

mesh::BoundingBox bounding_box(const mesh::Mesh& m) {
  mesh::BoundingBox b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                      std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const mesh::Point& p : m.points) {
    b.x_min = std::min(b.x_min, p.x), b.x_max = std::max(b.x_max, p.x);
    b.y_min = std::min(b.y_min, p.y), b.y_max = std::max(b.y_max, p.y);
  }
  return b;
}

int nearest_node(const mesh::Mesh& m, double x, double y) {
  int best = 0;
  double best_d = std::numeric_limits<double>::max();
  for (int i = 0; i < m.n_points(); ++i) {
    const double d = std::hypot(m.points[i].x - x, m.points[i].y - y);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

void attach_curve_groups(const mesh::Domain& domain, mesh::Mesh& m) {
  const double tol = 1e-9 * domain.size();
  const std::vector<mesh::BoundaryEdge> boundary = mesh::boundary_edges(m);
  for (const std::string& name : domain.names()) {
    mesh::EdgeGroup g{name, 0, {}};
    const std::vector<int> curves = domain.curves_named(name);
    for (const mesh::BoundaryEdge& e : boundary)
      for (int c : curves)
        if (domain.distance_to_curve(c, m.points[e.a]) <= tol &&
            domain.distance_to_curve(c, m.points[e.b]) <= tol) {
          g.edges.push_back({e.a, e.b});
          break;
        }
    m.edge_groups.push_back(std::move(g));
  }
}

std::vector<int> select_nodes(const mesh::Mesh& m, const Selector& s, const std::string& file,
                              const std::string& key) {
  const mesh::BoundingBox b = bounding_box(m);
  const double tol = 1e-9 * std::max(b.width(), b.height());
  std::vector<int> nodes;
  const auto side = [&](auto&& on_side) {
    for (int i = 0; i < m.n_points(); ++i)
      if (on_side(m.points[i])) nodes.push_back(i);
  };
  const std::string& w = s.where;
  if (w == "bottom")
    side([&](const mesh::Point& p) { return p.y <= b.y_min + tol; });
  else if (w == "top")
    side([&](const mesh::Point& p) { return p.y >= b.y_max - tol; });
  else if (w == "left")
    side([&](const mesh::Point& p) { return p.x <= b.x_min + tol; });
  else if (w == "right")
    side([&](const mesh::Point& p) { return p.x >= b.x_max - tol; });
  else if (w == "bottom-left")
    nodes.push_back(nearest_node(m, b.x_min, b.y_min));
  else if (w == "bottom-right")
    nodes.push_back(nearest_node(m, b.x_max, b.y_min));
  else if (w == "top-left")
    nodes.push_back(nearest_node(m, b.x_min, b.y_max));
  else if (w == "top-right")
    nodes.push_back(nearest_node(m, b.x_max, b.y_max));
  else if (w == "point")
    nodes.push_back(nearest_node(m, s.x, s.y));
  else {
    const std::vector<const mesh::EdgeGroup*> groups = groups_named(m, w);
    if (groups.empty())
      throw CaseError(file, key + ".on", w,
                      "unknown selector; valid: " + schema::join(builtin_selectors()) +
                          ", or a name of the mesh: " + group_names(m));
    for (const mesh::EdgeGroup* g : groups)
      for (const auto& e : g->edges)
        nodes.insert(nodes.end(), e.begin(), e.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  if (nodes.empty()) throw CaseError(file, key + ".on", w, "selects no particle of the mesh");
  return nodes;
}

std::vector<mesh::BoundaryEdge> select_edges(const mesh::Mesh& m, const Selector& s,
                                             const std::string& file, const std::string& key) {
  const std::vector<int> nodes = select_nodes(m, s, file, key);
  std::vector<mesh::BoundaryEdge> edges;
  if (is_builtin(s.where)) {
    std::vector<char> picked(m.n_points(), 0);
    for (int n : nodes)
      picked[n] = 1;
    for (const mesh::BoundaryEdge& e : mesh::boundary_edges(m))
      if (picked[e.a] && picked[e.b]) edges.push_back(e);
  } else {
    // The group's own edges that are boundary edges (with the boundary's direction).
    std::vector<std::pair<int, int>> own;
    for (const mesh::EdgeGroup* g : groups_named(m, s.where))
      for (const auto& e : g->edges)
        own.push_back({std::min(e[0], e[1]), std::max(e[0], e[1])});
    std::sort(own.begin(), own.end());
    for (const mesh::BoundaryEdge& e : mesh::boundary_edges(m))
      if (std::binary_search(own.begin(), own.end(),
                             std::pair<int, int>{std::min(e.a, e.b), std::max(e.a, e.b)}))
        edges.push_back(e);
  }
  if (edges.empty())
    throw CaseError(file, key + ".on", s.where,
                    "selects no boundary edge to carry a traction or pressure (for one particle "
                    "use a force with on: point)");
  return edges;
}

void check_scene(const CaseSpec& spec) {
  if (spec.geometry.kind == Geometry::Kind::gmsh) return; // its names are in the file
  mesh::Domain domain = [&] {
    try {
      return build_domain(spec.geometry);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const std::string key = spec.geometry.kind != Geometry::Kind::domain ? "geometry"
                              : what.find("hole") != std::string::npos     ? "geometry.holes"
                                                                           : "geometry.outer";
      throw CaseError(spec.file, key, "", e.what());
    }
  }();
  const std::vector<std::string> names = domain.names();
  for (const std::string& n : names)
    if (is_builtin(n))
      throw CaseError(spec.file, "geometry", n,
                      "a curve or loop may not be named like a built-in selector (" +
                          schema::join(builtin_selectors()) + ")");
  std::vector<std::string> all = builtin_selectors();
  all.insert(all.end(), names.begin(), names.end());
  const auto check = [&](const Selector& s, const std::string& key) {
    if (s.where.empty() || is_builtin(s.where)) return;
    if (std::find(names.begin(), names.end(), s.where) == names.end())
      throw CaseError(spec.file, key + ".on", s.where,
                      "unknown selector; valid: " + schema::join(builtin_selectors()) +
                          ", or a name of the geometry: " + schema::join(names) + "." +
                          schema::suggestion(s.where, all));
  };
  for (std::size_t k = 0; k < spec.boundary_conditions.size(); ++k)
    check(spec.boundary_conditions[k].on, "boundary_conditions." + std::to_string(k));
  for (std::size_t k = 0; k < spec.loads.size(); ++k)
    check(spec.loads[k].on, "loads." + std::to_string(k));
  for (std::size_t k = 0; k < spec.outputs.probes.size(); ++k)
    check(spec.outputs.probes[k].on, "outputs.probes." + std::to_string(k));
  const std::string& curve = spec.outputs.curve;
  if (curve != "none" && !is_builtin(curve) &&
      std::find(names.begin(), names.end(), curve) == names.end())
    throw CaseError(spec.file, "outputs.curve", curve,
                    "unknown name; valid: none, bottom, top, left, right, or a name of the "
                    "geometry: " +
                        schema::join(names) + "." + schema::suggestion(curve, all));
}

} // namespace psm::cases

#include "common/cases/scene.h"

#include "common/cases/case_expressions.h"
#include "common/cases/schema.h"
#include "common/mesh/distributions.h"
#include "common/mesh/io.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

namespace psm::cases {

mesh::Domain build_domain(const Geometry& g) {
  switch (g.kind) {
  case Geometry::Kind::rectangle:
    return mesh::Domain::rectangle(0.0, 0.0, g.width, g.height);
  case Geometry::Kind::dogbone:
    return mesh::Domain::dogbone(g.total_length, g.grip_width, g.gauge_width, g.gauge_length,
                                 g.fillet_radius);
  case Geometry::Kind::disc:
    return mesh::Domain::disc({g.center_x, g.center_y}, g.radius);
  case Geometry::Kind::domain: {
    const auto loop = [](const std::vector<CurveSpec>& curves, const std::string& name) {
      mesh::BoundaryLoop l{{}, name};
      for (const CurveSpec& c : curves) {
        if (c.kind == CurveSpec::Kind::segment)
          l.curves.push_back({mesh::Segment{{c.from_x, c.from_y}, {c.to_x, c.to_y}}, c.name});
        else
          l.curves.push_back({mesh::Arc{{c.center_x, c.center_y},
                                        c.radius,
                                        c.angle_begin * M_PI / 180.0,
                                        c.angle_end * M_PI / 180.0},
                              c.name});
      }
      return l;
    };
    std::vector<mesh::BoundaryLoop> holes;
    for (const HoleSpec& h : g.holes) {
      if (h.kind == HoleSpec::Kind::circle) {
        holes.push_back(
            {{{mesh::Arc{{h.center_x, h.center_y}, h.radius, 0.0, 2 * M_PI}, ""}}, h.name});
      } else if (h.kind == HoleSpec::Kind::polygon) {
        mesh::BoundaryLoop l{{}, h.name};
        for (std::size_t i = 0; i < h.points.size(); ++i) {
          const auto& [x0, y0] = h.points[i];
          const auto& [x1, y1] = h.points[(i + 1) % h.points.size()];
          l.curves.push_back({mesh::Segment{{x0, y0}, {x1, y1}}, ""});
        }
        holes.push_back(std::move(l));
      } else {
        holes.push_back(loop(h.curves, h.name));
      }
    }
    return mesh::Domain(loop(g.outer, ""), std::move(holes));
  }
  case Geometry::Kind::gmsh:
    break;
  }
  throw std::logic_error("build_domain: a gmsh geometry has no analytic domain");
}

namespace {

// Region k + 1 for the triangles whose centroid is inside inclusion k (later ones win).
// Material regions come from the case alone: a Gmsh file's physical tags are not materials.
void assign_inclusions(const CaseSpec& spec, mesh::Mesh& m) {
  m.region.assign(m.triangles.size(), 0);
  for (std::size_t k = 0; k < spec.inclusions.size(); ++k) {
    const Inclusion& inc = spec.inclusions[k];
    int n_inside = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const std::array<int, 3>& tri = m.triangles[t];
      const double cx = (m.points[tri[0]].x + m.points[tri[1]].x + m.points[tri[2]].x) / 3.0;
      const double cy = (m.points[tri[0]].y + m.points[tri[1]].y + m.points[tri[2]].y) / 3.0;
      if (std::hypot(cx - inc.center_x, cy - inc.center_y) < inc.radius) {
        m.region[t] = static_cast<int>(k) + 1;
        ++n_inside;
      }
    }
    if (n_inside == 0)
      throw CaseError(spec.file, "inclusions." + std::to_string(k) + ".radius",
                      schema::format_double(inc.radius),
                      "no triangle's centroid lies inside the circle: move it into the domain or "
                      "make it larger than the particle spacing");
  }
}

} // namespace

// Region inclusions.size() + k + 1 for the triangles of Gmsh surface group k of `regions` (by
// name from $PhysicalNames, or by tag); `physical` is each triangle's tag from the file.
void assign_regions(const CaseSpec& spec, const std::vector<int>& physical, mesh::Mesh& m) {
  for (std::size_t k = 0; k < spec.regions.size(); ++k) {
    const std::string& group = spec.regions[k].group;
    std::vector<int> tags;
    for (const auto& [tag, name] : m.region_names)
      if (name == group) tags.push_back(tag);
    if (tags.empty() && !group.empty() &&
        group.find_first_not_of("0123456789") == std::string::npos)
      tags.push_back(std::stoi(group));
    int n_in = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (std::find(tags.begin(), tags.end(), physical[t]) != tags.end()) {
        m.region[t] = static_cast<int>(spec.inclusions.size() + k) + 1;
        ++n_in;
      }
    if (n_in == 0) {
      std::vector<std::string> names;
      for (const auto& [tag, name] : m.region_names)
        names.push_back(name + " (" + std::to_string(tag) + ")");
      throw CaseError(spec.file, "regions." + std::to_string(k) + ".group", group,
                      "no triangle of " + spec.geometry.mesh_file +
                          " is in this physical surface group; its named surface groups: " +
                          (names.empty() ? std::string("none") : schema::join(names)));
    }
  }
}

mesh::Mesh build_mesh(const CaseSpec& spec) {
  mesh::Mesh m = build_mesh_geometry(spec);
  const std::vector<int> physical = m.region;
  assign_inclusions(spec, m);
  assign_regions(spec, physical, m);
  return m;
}

mesh::Mesh build_mesh_geometry(const CaseSpec& spec) {
  if (spec.geometry.kind == Geometry::Kind::gmsh) {
    mesh::Mesh m = mesh::read_gmsh(spec.geometry.mesh_file, {spec.geometry.split_quads});
    check_memory(spec, m.n_points());
    mesh::renumber(m, spec.particles.renumbering); // none: the file's order
    return m;
  }
  mesh::ParticleOptions opt;
  const std::optional<mesh::Distribution> d = mesh::find_distribution(spec.particles.distribution);
  if (!d)
    throw CaseError(spec.file, "particles.distribution", spec.particles.distribution,
                    "unknown distribution (valid: " + schema::join(mesh::distribution_names()) +
                        ")");
  opt.distribution = *d;
  opt.spacing = spec.particles.spacing;
  opt.seed = spec.particles.seed;
  opt.renumbering = spec.particles.renumbering;
  const mesh::Domain domain = build_domain(spec.geometry);
  check_memory(spec, estimated_particles(domain, spec.particles.spacing));
  mesh::Mesh m;
  try {
    m = mesh::generate(domain, opt);
  } catch (const std::invalid_argument& e) {
    throw CaseError(spec.file, "particles.spacing", schema::format_double(opt.spacing), e.what());
  } catch (const mesh::MeshError& e) {
    throw CaseError(spec.file, "particles.spacing", schema::format_double(opt.spacing),
                    std::string(e.what()) +
                        " (the geometry may have a feature smaller than the spacing: refine it)");
  }
  attach_curve_groups(domain, m);
  return m;
}

model::Constraints build_constraints(const CaseSpec& spec, const mesh::Mesh& m) {
  struct Prescribed {
    int dof;
    double value, velocity;
    std::size_t condition;
  };
  std::vector<Prescribed> dofs;
  for (size_t k = 0; k < spec.boundary_conditions.size(); ++k) {
    const BoundaryCondition& bc = spec.boundary_conditions[k];
    const std::string key = "boundary_conditions." + std::to_string(k);
    // A prescribed displacement given as an expression of x, y takes its value at the particle.
    const SpatialValue ux(spec, bc.ux, bc.ux_expression, key + ".ux");
    const SpatialValue uy(spec, bc.uy, bc.uy_expression, key + ".uy");
    for (int n : select_nodes(m, bc.on, spec.file, key)) {
      const mesh::Point& p = m.points[n];
      if (bc.has_ux) dofs.push_back({2 * n, ux(p.x, p.y), 0.0, k});
      if (bc.has_uy) dofs.push_back({2 * n + 1, uy(p.x, p.y), 0.0, k});
      if (bc.has_vx) dofs.push_back({2 * n, 0.0, bc.vx, k});
      if (bc.has_vy) dofs.push_back({2 * n + 1, 0.0, bc.vy, k});
    }
  }
  // A dof prescribed twice must be prescribed the same way (a corner in two sides, say).
  std::stable_sort(dofs.begin(), dofs.end(),
                   [](const Prescribed& a, const Prescribed& b) { return a.dof < b.dof; });
  const auto what = [&](const Prescribed& p) {
    const BoundaryCondition& bc = spec.boundary_conditions[p.condition];
    const char c = p.dof % 2 == 0 ? 'x' : 'y';
    const bool velocity = p.dof % 2 == 0 ? bc.has_vx : bc.has_vy;
    return std::string(velocity ? "v" : "u") + c + " = " +
           schema::format_double(velocity ? p.velocity : p.value);
  };
  model::Constraints c;
  for (size_t i = 0; i < dofs.size(); ++i) {
    if (i > 0 && dofs[i].dof == dofs[i - 1].dof) {
      const Prescribed &a = dofs[i - 1], &b = dofs[i];
      if (a.value != b.value || a.velocity != b.velocity || what(a) != what(b)) {
        const int node = a.dof / 2;
        std::ostringstream at;
        at.precision(9);
        at << m.points[node].x << ", " << m.points[node].y;
        throw CaseError(spec.file, "boundary_conditions." + std::to_string(b.condition), what(b),
                        "conflicts with boundary_conditions." + std::to_string(a.condition) + " (" +
                            what(a) + ") on the particle at (" + at.str() +
                            "): a component may be prescribed once, or again with the same "
                            "value");
      }
      continue;
    }
    c.dofs.push_back(dofs[i].dof);
    c.values.push_back(dofs[i].value);
    c.velocities.push_back(dofs[i].velocity);
  }
  return c;
}

std::vector<int> connected_pieces(const mesh::Mesh& m, int& n_pieces) {
  std::vector<int> parent(m.points.size());
  for (std::size_t i = 0; i < parent.size(); ++i)
    parent[i] = static_cast<int>(i);
  const auto find = [&](int i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& tri : m.triangles)
    for (int k = 1; k < 3; ++k) {
      const int a = find(tri[0]), b = find(tri[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<int> piece(m.points.size(), -1), id(m.points.size(), -1);
  n_pieces = 0;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const int r = find(static_cast<int>(i));
    if (id[r] < 0) id[r] = n_pieces++;
    piece[i] = id[r];
  }
  return piece;
}

void check_rigid_modes(const CaseSpec& spec, const mesh::Mesh& m, const model::Constraints& c) {
  // Per connected piece: rows are its constrained dofs; columns translation x, translation y,
  // rotation about the piece's centre.
  int n_pieces = 0;
  const std::vector<int> piece = connected_pieces(m, n_pieces);
  for (int p = 0; p < n_pieces; ++p) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    int n_particles = 0, first = -1;
    for (int i = 0; i < m.n_points(); ++i)
      if (piece[i] == p) {
        const mesh::Point& q = m.points[i];
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
        y1 = std::max(y1, q.y);
        if (first < 0) first = i;
        ++n_particles;
      }
    const double xc = 0.5 * (x0 + x1), yc = 0.5 * (y0 + y1);
    const double scale = std::max(x1 - x0, y1 - y0);
    std::vector<int> rows;
    for (size_t k = 0; k < c.dofs.size(); ++k)
      if (piece[c.dofs[k] / 2] == p) rows.push_back(c.dofs[k]);
    Eigen::MatrixXd r(rows.size(), 3);
    for (size_t k = 0; k < rows.size(); ++k) {
      const int node = rows[k] / 2, comp = rows[k] % 2;
      const mesh::Point& q = m.points[node];
      r(k, 0) = comp == 0 ? 1.0 : 0.0;
      r(k, 1) = comp == 1 ? 1.0 : 0.0;
      r(k, 2) = comp == 0 ? -(q.y - yc) / scale : (q.x - xc) / scale;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(r);
    lu.setThreshold(1e-10);
    if (!rows.empty() && lu.rank() == 3) continue;
    std::string free_modes;
    Eigen::MatrixXd kernel = Eigen::MatrixXd::Identity(3, 3);
    if (!rows.empty()) kernel = lu.kernel();
    for (int j = 0; j < kernel.cols(); ++j) {
      const Eigen::Vector3d k = kernel.col(j);
      std::string mode;
      if (std::abs(k[2]) > 1e-8)
        mode = "rotation";
      else if (std::abs(k[0]) > 1e-8 && std::abs(k[1]) > 1e-8)
        mode = "translation";
      else
        mode = std::abs(k[0]) > 1e-8 ? "translation in x" : "translation in y";
      free_modes += (free_modes.empty() ? "" : ", ") + mode;
    }
    std::ostringstream value, where;
    value << rows.size() << " constrained components";
    if (n_pieces > 1) {
      where.precision(9);
      where << " on the piece of " << n_particles << " particles (of " << n_pieces
            << " unconnected pieces) that holds particle "
            << (static_cast<std::size_t>(first) < m.node_tag.size() ? m.node_tag[first] : first)
            << " at (" << m.points[first].x << ", " << m.points[first].y << ")";
    }
    throw CaseError(spec.file, "boundary_conditions", value.str(),
                    "leave a rigid-body mode free (" + free_modes + ")" + where.str() +
                        ": constrain ux and uy so that no translation or rotation is free" +
                        (n_pieces > 1 ? " on every piece" : ""));
  }
}

model::CurveSide curve_side(const CaseSpec& spec, const mesh::Mesh& mesh) {
  model::CurveSide c;
  if (spec.outputs.curve == "none") return c;
  Selector sel;
  sel.where = spec.outputs.curve;
  c.nodes = select_nodes(mesh, sel, spec.file, "outputs.curve");
  const std::vector<std::string>& builtin = builtin_selectors();
  if (sel.where == "top" || sel.where == "bottom" || sel.where == "left" || sel.where == "right") {
    c.component = (sel.where == "top" || sel.where == "bottom") ? 1 : 0;
  } else if (std::find(builtin.begin(), builtin.end(), sel.where) != builtin.end()) {
    throw CaseError(spec.file, "outputs.curve", sel.where,
                    "a curve is measured on a side or a named curve, not on one particle; valid: "
                    "none, bottom, top, left, right, or a name of the geometry");
  } else { // a named curve or group: the one component its conditions prescribe
    bool x = false, y = false;
    for (const BoundaryCondition& bc : spec.boundary_conditions)
      if (bc.on.where == sel.where)
        x = x || bc.has_ux || bc.has_vx, y = y || bc.has_uy || bc.has_vy;
    if (x == y)
      throw CaseError(spec.file, "outputs.curve", sel.where,
                      std::string("the curve of a named curve is measured in the component its "
                                  "boundary conditions prescribe, and they prescribe ") +
                          (x ? "both ux and uy" : "neither") +
                          " there; valid: a name whose conditions prescribe one component "
                          "(ux/vx or uy/vy), or bottom, top, left, right");
    c.component = y ? 1 : 0;
  }
  double lo = INFINITY, hi = -INFINITY;
  for (int p : c.nodes) {
    const double x = c.component == 1 ? mesh.points[p].x : mesh.points[p].y;
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  c.length = hi - lo;
  return c;
}

} // namespace psm::cases

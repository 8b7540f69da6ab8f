// The scene's keys: the geometry (rectangle, dog-bone, Gmsh file, general domain, disc), the
// boundary conditions, the loads and the probes, with their selectors.
#include "common/cases/schema.h"

namespace psm::cases::schema {

namespace {

// Magnitudes beyond these overflow the stiffness or the loads in double precision long before
// they mean anything physical: lengths and coordinates in metres, stresses in pascals.
constexpr double kMaxLength = 1e6;
constexpr double kMinLength = 1e-6;
constexpr double kMaxStress = 1e15;

Key allowed_when(Key k, std::string sibling, std::vector<std::string> values) {
  k = when(std::move(k), std::move(sibling), std::move(values), true);
  k.when_required = false;
  return k;
}

Key length(std::string name, double def, std::string help) {
  return real_key(std::move(name), def, std::move(help), at_least(kMinLength), at_most(kMaxLength));
}

Key bounded_pair(std::string name, std::string help, double limit) {
  Key k = real_pair(std::move(name), std::move(help));
  k.children[0].min = at_least(-limit);
  k.children[0].max = at_most(limit);
  return k;
}

/// A pair of numbers, or of expressions of x and y, each number within +-limit.
Key expression_pair(std::string name, std::string help, double limit) {
  Key k = bounded_pair(std::move(name), std::move(help), limit);
  const Key item = k.children[0];
  k.children[0] = expression_key(item.name, item.help, {"x", "y"});
  k.children[0].min = item.min;
  k.children[0].max = item.max;
  return k;
}

/// A number within +-limit, or an expression of x and y; optional, without a default.
Key optional_expression(std::string name, std::string help, double limit) {
  Key k = expression_key(std::move(name), std::move(help), {"x", "y"});
  k.min = at_least(-limit);
  k.max = at_most(limit);
  return k;
}

Key point_pair(std::string name, std::string help) {
  return bounded_pair(std::move(name), std::move(help), kMaxLength);
}

Key radius_key(std::string help) {
  return optional_real("radius", std::move(help), at_least(kMinLength), at_most(kMaxLength));
}

/// `on`: a selector name (checked against the geometry's names when the case is loaded).
Key selector_key(std::string help) {
  Key k = make_key("on", Type::string, std::move(help));
  k.range_note = join(builtin_selectors()) + ", or a curve, loop or Gmsh group name";
  return k;
}

Key point_key() {
  return when(point_pair("point", "[x, y] [m]: the particle nearest to it (only for on: point)"),
              "on", {"point"}, true);
}

/// The keys of one curve of a loop.
std::vector<Key> curve_keys() {
  const CurveSpec c;
  Key type =
      required(enum_key("type", c.kind, "segment (from, to) | arc (center, radius, angles)"));
  Key radius = radius_key("arc: radius [m]");
  return {type,
          when(point_pair("from", "segment: start point [x, y] [m]"), "type", {"segment"}, true),
          when(point_pair("to", "segment: end point [x, y] [m]"), "type", {"segment"}, true),
          when(point_pair("center", "arc: centre [x, y] [m]"), "type", {"arc"}, true),
          when(radius, "type", {"arc"}, true),
          when(bounded_pair("angles",
                            "arc: polar angles of its start and end point [degrees]; "
                            "counter-clockwise when the second is larger",
                            720.0),
               "type", {"arc"}, true),
          string_key("name", c.name, "the curve's name for selectors (default: <loop>-<i>)")};
}

} // namespace

Key geometry_key() {
  const Geometry g;
  const auto positive = above(0.0);
  Key outer = make_key("outer", Type::list,
                       "domain: the outer loop, curves in order, each starting where the previous "
                       "one ends (either orientation)");
  outer.n_items = 1;
  outer.children = curve_keys();
  Key holes = make_key("holes", Type::list, "domain: holes inside the outer loop");
  Key curves = make_key("curves", Type::list, "curves: the hole's loop, as outer");
  curves.n_items = 1;
  curves.children = curve_keys();
  Key points = make_key("points", Type::point_list, "polygon: its corners [[x, y], ...] [m]");
  points.n_items = 3;
  points.children = {point_pair("point", "a corner [x, y] [m]")};
  const HoleSpec h;
  holes.children = {
      required(enum_key("type", h.kind,
                        "circle (center, radius) | polygon (points) | curves (a loop of curves)")),
      when(point_pair("center", "circle: centre [x, y] [m]"), "type", {"circle"}, true),
      when(radius_key("circle: radius [m]"), "type", {"circle"}, true),
      when(points, "type", {"polygon"}, true),
      when(curves, "type", {"curves"}, true),
      string_key("name", h.name,
                 "the hole's name for selectors (default: hole-k, k from 1); its curves are "
                 "<name>-<i>")};
  return map_key(
      "geometry", "the domain",
      {enum_key("type", g.kind,
                "rectangle (width x height) | dogbone (the dog-bone keys) | gmsh (mesh_file) | "
                "domain (outer, holes) | disc (center, radius)"),
       when(length("width", g.width, "rectangle width [m]"), "type", {"rectangle"}),
       when(length("height", g.height, "rectangle height [m]"), "type", {"rectangle"}),
       length("total_length", g.total_length, "dog-bone total length [m]"),
       length("grip_width", g.grip_width, "dog-bone grip width [m]"),
       length("gauge_width", g.gauge_width, "dog-bone gauge width [m], < grip_width"),
       length("gauge_length", g.gauge_length, "dog-bone gauge length [m], < total_length"),
       length("fillet_radius", g.fillet_radius,
              "dog-bone radius of the arcs joining gauge and grips [m]"),
       when(string_key("mesh_file", g.mesh_file,
                       "gmsh: the .msh file, relative to the case file's directory"),
            "type", {"gmsh"}),
       bool_key("split_quads", g.split_quads,
                "gmsh: split each 4-node quadrangle into two triangles along its shorter "
                "diagonal (false: quadrangles are an error)"),
       when(point_pair("center", "disc: centre [x, y] [m]"), "type", {"disc"}, true),
       when(radius_key("disc: radius [m]"), "type", {"disc"}, true),
       when(outer, "type", {"domain"}, true), allowed_when(holes, "type", {"domain"}),
       real_key("thickness", g.thickness, "out-of-plane thickness t [m]", positive,
                at_most(kMaxLength))});
}

Key boundary_conditions_key() {
  Key bcs = make_key("boundary_conditions", Type::list,
                     "prescribed displacements; each needs at least one of ux, uy, vx, vy");
  bcs.required = true;
  bcs.n_items = 1;
  bcs.children = {
      required(selector_key("which particles: a side, a corner, the one nearest to point, or "
                            "the particles on a named curve, loop or Gmsh line group")),
      optional_expression("ux",
                          "prescribed x displacement [m]: a number, or an expression of x, y "
                          "evaluated at each particle",
                          kMaxLength),
      optional_expression("uy", "prescribed y displacement [m]: as ux", kMaxLength),
      optional_real("vx", "displacement control: x velocity [m/s], u_x = vx t (not with ux)",
                    at_least(-kMaxLength), at_most(kMaxLength)),
      optional_real("vy", "displacement control: y velocity [m/s], u_y = vy t (not with uy)",
                    at_least(-kMaxLength), at_most(kMaxLength)),
      point_key()};
  return bcs;
}

Key loads_key() {
  Key loads = make_key("loads", Type::list,
                       "loads; each exactly one of traction, pressure (on boundary edges), force "
                       "(on: point) and body_force (no on)");
  loads.children = {
      selector_key("which boundary edges (both ends selected), or point for a force; not with "
                   "body_force"),
      expression_pair("traction",
                      "[tx, ty] [Pa], tension positive: compression 1 MPa on top is [0, -1e6]; "
                      "numbers, or expressions of x, y (Gauss quadrature along each edge)",
                      kMaxStress),
      optional_expression("pressure",
                          "normal pressure [Pa] on the selected edges, positive pushing on the "
                          "surface; a number or an expression of x, y",
                          kMaxStress),
      bounded_pair("force", "[fx, fy] [N] on the particle nearest to point (on: point)",
                   kMaxStress),
      expression_pair("body_force",
                      "[bx, by] [N/m^3] on the whole domain (gravity: [0, -rho g]), as consistent "
                      "P1 nodal forces; numbers, or expressions of x, y (degree-6 quadrature on "
                      "each triangle)",
                      kMaxStress),
      point_key()};
  return loads;
}

Key probes_key() {
  const Probe p;
  Key name = required(string_key("name", p.name, "the summary key it is written under"));
  name.non_empty = true;
  Key probes = make_key("probes", Type::list,
                        "quantities of the solution written into the summary: the mean of a "
                        "displacement component over the selected particles");
  probes.children = {
      name, required(selector_key("which particles (any selector, as in boundary_conditions)")),
      point_key(),
      required(
          enum_key("component", p.component, "ux | uy | radial (u . (x - center) / |x - center|)")),
      when(point_pair("center", "radial: the centre [x, y] [m]"), "component", {"radial"}, true)};
  return probes;
}

Key constants_key() {
  Key constants = make_key("constants", Type::named_values,
                           "named numbers for the expressions, in order: each a number or an "
                           "expression of E, nu (material) and the constants before it");
  Key item =
      expression_key("<name>", "a number or an expression of E, nu and earlier constants", {});
  item.range_note = "a name: a letter, then letters, digits or _; not x, y, t, E, nu, pi or a "
                    "function name";
  constants.children = {item};
  return constants;
}

Key exact_key() {
  const Exact x;
  const auto field = [](std::string name, std::string help) {
    return expression_key(std::move(name), std::move(help), {"x", "y"});
  };
  return map_key(
      "exact",
      "the closed-form solution of the scene (elastic); given, every run reports its error "
      "norms (docs/verification.md)",
      {field("ux", "exact x displacement [m], an expression of x, y"),
       field("uy", "exact y displacement [m]"), field("sxx", "exact stress s_xx [Pa]"),
       field("syy", "exact stress s_yy [Pa]"), field("sxy", "exact shear stress s_xy [Pa]"),
       point_pair("stress_point",
                  "[x, y] [m]: the point stress error at the particle nearest to it (optional)"),
       enum_key("stress_component", x.stress_component,
                "the component the point stress error measures")});
}

} // namespace psm::cases::schema

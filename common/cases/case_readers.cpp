// The readers that fill a CaseSpec from the validated, normalised tree, one per section: every
// key is present (defaults filled in) and every value checked, so a reader only converts.
#include "common/cases/case_loader.h"
#include "common/cases/schema.h"

#include <cstdint>
#include <vector>

namespace psm::cases::loader {

double number(const YAML::Node& n) {
  return *schema::parse_double(n.Scalar());
}
long long whole(const YAML::Node& n) {
  return std::stoll(n.Scalar());
}
bool flag(const YAML::Node& n) {
  return n.Scalar() == "true";
}

namespace {

long whole_long(const YAML::Node& n) {
  return static_cast<long>(whole(n));
}

/// A number-or-expression key: the number, or the expression's text (the number left 0).
void read_value(const YAML::Node& n, double& value, std::string& expression) {
  if (const std::optional<double> v = schema::parse_double(n.Scalar()))
    value = *v;
  else
    expression = n.Scalar();
}

std::vector<CurveSpec> read_curves(const YAML::Node& list) {
  std::vector<CurveSpec> out;
  for (const auto& item : list) {
    CurveSpec c;
    c.kind = enumerated<CurveSpec::Kind>(item["type"]);
    c.name = item["name"].Scalar();
    if (c.kind == CurveSpec::Kind::segment) {
      c.from_x = number(item["from"][0]), c.from_y = number(item["from"][1]);
      c.to_x = number(item["to"][0]), c.to_y = number(item["to"][1]);
    } else {
      c.center_x = number(item["center"][0]), c.center_y = number(item["center"][1]);
      c.radius = number(item["radius"]);
      c.angle_begin = number(item["angles"][0]), c.angle_end = number(item["angles"][1]);
    }
    out.push_back(std::move(c));
  }
  return out;
}

HoleSpec read_hole(const YAML::Node& item) {
  HoleSpec h;
  h.kind = enumerated<HoleSpec::Kind>(item["type"]);
  h.name = item["name"].Scalar();
  if (h.kind == HoleSpec::Kind::circle) {
    h.center_x = number(item["center"][0]);
    h.center_y = number(item["center"][1]);
    h.radius = number(item["radius"]);
  } else if (h.kind == HoleSpec::Kind::polygon) {
    for (const auto& p : item["points"])
      h.points.emplace_back(number(p[0]), number(p[1]));
  } else {
    h.curves = read_curves(item["curves"]);
  }
  return h;
}

Geometry read_geometry(const YAML::Node& g) {
  Geometry geometry;
  geometry.kind = enumerated<Geometry::Kind>(g["type"]);
  geometry.split_quads = flag(g["split_quads"]);
  if (geometry.kind == Geometry::Kind::disc) {
    geometry.center_x = number(g["center"][0]);
    geometry.center_y = number(g["center"][1]);
    geometry.radius = number(g["radius"]);
  }
  if (geometry.kind == Geometry::Kind::domain) {
    geometry.outer = read_curves(g["outer"]);
    for (const auto& item : g["holes"])
      geometry.holes.push_back(read_hole(item));
  }
  geometry.width = number(g["width"]);
  geometry.height = number(g["height"]);
  geometry.total_length = number(g["total_length"]);
  geometry.grip_width = number(g["grip_width"]);
  geometry.gauge_width = number(g["gauge_width"]);
  geometry.gauge_length = number(g["gauge_length"]);
  geometry.fillet_radius = number(g["fillet_radius"]);
  geometry.mesh_file = g["mesh_file"].Scalar();
  geometry.thickness = number(g["thickness"]);
  return geometry;
}

Particles read_particles(const YAML::Node& p) {
  Particles particles;
  particles.distribution = p["distribution"].Scalar();
  particles.spacing = number(p["spacing"]);
  particles.seed = static_cast<std::uint64_t>(whole(p["seed"]));
  particles.renumbering = enumerated<mesh::Renumbering>(p["renumbering"]);
  return particles;
}

model::Material read_material(const YAML::Node& m) {
  model::Material material;
  material.density = number(m["density"]);
  material.youngs_modulus = number(m["youngs_modulus"]);
  material.poissons_ratio = number(m["poissons_ratio"]);
  material.plane_state = enumerated<model::PlaneState>(m["plane_state"]);
  material.tensile_strength = number(m["tensile_strength"]);
  material.cohesion = number(m["cohesion"]);
  material.friction_angle = number(m["friction_angle"]);
  material.flow_rule = enumerated<model::FlowRule>(m["flow_rule"]);
  material.dilation_angle = number(m["dilation_angle"]);
  material.sliding_friction_angle = number(m["sliding_friction_angle"]);
  material.tensile_fracture_energy = number(m["tensile_fracture_energy"]);
  material.shear_fracture_energy = number(m["shear_fracture_energy"]);
  return material;
}

Inclusion read_inclusion(const YAML::Node& item) {
  Inclusion inc;
  inc.center_x = number(item["center"][0]);
  inc.center_y = number(item["center"][1]);
  inc.radius = number(item["radius"]);
  inc.youngs_modulus = number(item["youngs_modulus"]);
  inc.has_poissons_ratio = item["poissons_ratio"].IsDefined();
  if (inc.has_poissons_ratio) inc.poissons_ratio = number(item["poissons_ratio"]);
  inc.has_density = item["density"].IsDefined();
  if (inc.has_density) inc.density = number(item["density"]);
  return inc;
}

RegionMaterial read_region(const YAML::Node& item) {
  RegionMaterial r;
  r.group = item["group"].Scalar();
  r.youngs_modulus = number(item["youngs_modulus"]);
  r.has_poissons_ratio = item["poissons_ratio"].IsDefined();
  if (r.has_poissons_ratio) r.poissons_ratio = number(item["poissons_ratio"]);
  r.has_density = item["density"].IsDefined();
  if (r.has_density) r.density = number(item["density"]);
  return r;
}

Model read_model(const YAML::Node& m) {
  Model model;
  model.calibration = m["calibration"].Scalar();
  model.features = enumerated<model::Features>(m["features"]);
  model.criterion = enumerated<model::Criterion>(m["criterion"]);
  model.particle_stress = enumerated<model::ParticleStress>(m["particle_stress"]);
  return model;
}

Selector read_selector(const YAML::Node& item) {
  Selector s;
  s.where = item["on"].IsDefined() ? item["on"].Scalar() : "";
  if (s.where == "point") {
    s.x = number(item["point"][0]);
    s.y = number(item["point"][1]);
  }
  return s;
}

BoundaryCondition read_boundary_condition(const YAML::Node& item) {
  BoundaryCondition bc;
  bc.on = read_selector(item);
  bc.has_ux = item["ux"].IsDefined();
  bc.has_uy = item["uy"].IsDefined();
  if (bc.has_ux) read_value(item["ux"], bc.ux, bc.ux_expression);
  if (bc.has_uy) read_value(item["uy"], bc.uy, bc.uy_expression);
  bc.has_vx = item["vx"].IsDefined();
  bc.has_vy = item["vy"].IsDefined();
  if (bc.has_vx) bc.vx = number(item["vx"]);
  if (bc.has_vy) bc.vy = number(item["vy"]);
  return bc;
}

Load read_load(const YAML::Node& item) {
  Load load;
  load.on = read_selector(item);
  if (item["traction"].IsDefined()) {
    read_value(item["traction"][0], load.traction_x, load.expression_x);
    read_value(item["traction"][1], load.traction_y, load.expression_y);
  } else if (item["pressure"].IsDefined()) {
    load.kind = Load::Kind::pressure;
    read_value(item["pressure"], load.pressure, load.expression_x);
  } else if (item["force"].IsDefined()) {
    load.kind = Load::Kind::force;
    load.force_x = number(item["force"][0]);
    load.force_y = number(item["force"][1]);
  } else {
    load.kind = Load::Kind::body_force;
    read_value(item["body_force"][0], load.body_x, load.expression_x);
    read_value(item["body_force"][1], load.body_y, load.expression_y);
  }
  return load;
}

Loading read_loading(const YAML::Node& l) {
  Loading loading;
  loading.duration = number(l["duration"]);
  loading.increments = whole_long(l["increments"]);
  loading.stop_after_drop = number(l["stop_after_drop"]);
  loading.hold_tolerance = number(l["hold_tolerance"]);
  loading.force_window = number(l["force_window"]);
  loading.rate_control = enumerated<model::RateControl>(l["rate_control"]);
  loading.servo_tolerance = number(l["servo_tolerance"]);
  loading.cascade = enumerated<model::Cascade>(l["cascade"]);
  loading.elastic_start = number(l["elastic_start"]);
  return loading;
}

ExplicitSettings read_explicit(const YAML::Node& x) {
  ExplicitSettings e;
  e.damping = enumerated<model::Damping>(x["damping"]);
  e.damping_coefficient = number(x["damping_coefficient"]);
  e.time_step_safety = number(x["time_step_safety"]);
  e.time_step = number(x["time_step"]);
  e.max_steps = whole_long(x["max_steps"]);
  e.tolerance = number(x["tolerance"]);
  e.check_interval = whole_long(x["check_interval"]);
  return e;
}

EventDrivenSettings read_event_driven(const YAML::Node& ed) {
  EventDrivenSettings ev;
  ev.max_events = whole_long(ed["max_events"]);
  ev.refactor_interval = whole_long(ed["refactor_interval"]);
  ev.pair_tolerance = number(ed["pair_tolerance"]);
  ev.max_pair_iterations = whole_long(ed["max_pair_iterations"]);
  return ev;
}

Solver read_solver(const YAML::Node& s) {
  Solver solver;
  solver.method = enumerated<model::SolverMethod>(s["method"]);
  solver.force_kernel = s["force_kernel"].Scalar();
  solver.threads = static_cast<int>(whole(s["threads"]));
  solver.memory_limit = number(s["memory_limit"]);
  solver.explicit_settings = read_explicit(s["explicit"]);
  solver.event_driven = read_event_driven(s["event_driven"]);
  return solver;
}

FemSettings read_fem(const YAML::Node& fem) {
  FemSettings f;
  f.failure_model = enumerated<model::FailureLaw>(fem["failure_model"]);
  f.linear_solver = enumerated<model::LinearSolver>(fem["linear_solver"]);
  f.direct_max_dofs = whole_long(fem["direct_max_dofs"]);
  f.solver_tolerance = number(fem["solver_tolerance"]);
  f.newton_tolerance = number(fem["newton_tolerance"]);
  f.max_newton_iterations = whole_long(fem["max_newton_iterations"]);
  f.max_cutbacks = whole_long(fem["max_cutbacks"]);
  f.cohesion_softening_modulus = number(fem["cohesion_softening_modulus"]);
  f.tensile_softening_modulus = number(fem["tensile_softening_modulus"]);
  f.sla_teeth = whole_long(fem["sla_teeth"]);
  f.sla_max_events = whole_long(fem["sla_max_events"]);
  f.degree = whole_long(fem["degree"]);
  return f;
}

Probe read_probe(const YAML::Node& item) {
  Probe p;
  p.name = item["name"].Scalar();
  p.on = read_selector(item);
  p.component = enumerated<Probe::Component>(item["component"]);
  if (p.component == Probe::Component::radial) {
    p.center_x = number(item["center"][0]);
    p.center_y = number(item["center"][1]);
  }
  return p;
}

Outputs read_outputs(const YAML::Node& o) {
  Outputs outputs;
  outputs.apparent_moduli = flag(o["apparent_moduli"]);
  outputs.cst_comparison = flag(o["cst_comparison"]);
  outputs.fields = flag(o["fields"]);
  outputs.curve = o["curve"].Scalar();
  outputs.curve_points = whole_long(o["curve_points"]);
  for (const auto& item : o["probes"])
    outputs.probes.push_back(read_probe(item));
  return outputs;
}

Exact read_exact(const YAML::Node& ex) {
  Exact exact;
  if (ex["ux"].IsDefined()) {
    exact.ux = ex["ux"].Scalar(), exact.uy = ex["uy"].Scalar();
    exact.sxx = ex["sxx"].Scalar(), exact.syy = ex["syy"].Scalar();
    exact.sxy = ex["sxy"].Scalar();
  }
  exact.has_stress_point = ex["stress_point"].IsDefined();
  if (exact.has_stress_point) {
    exact.point_x = number(ex["stress_point"][0]);
    exact.point_y = number(ex["stress_point"][1]);
  }
  exact.stress_component = enumerated<Exact::StressComponent>(ex["stress_component"]);
  return exact;
}

std::vector<Sweep> read_sweeps(const YAML::Node& sweeps) {
  std::vector<Sweep> out;
  for (const auto& sweep : sweeps) {
    Sweep sw;
    for (const auto& axis : sweep) {
      std::vector<std::string> values;
      for (const auto& v : axis.second)
        values.push_back(schema::as_written(v));
      sw.axes.emplace_back(axis.first.Scalar(), std::move(values));
    }
    out.push_back(std::move(sw));
  }
  return out;
}

} // namespace

CaseSpec fill(const YAML::Node& n) {
  CaseSpec spec;
  spec.name = n["case"].Scalar();
  spec.description = n["description"].Scalar();
  spec.expected = n["expected"].Scalar();
  spec.geometry = read_geometry(n["geometry"]);
  spec.particles = read_particles(n["particles"]);
  spec.material = read_material(n["material"]);
  for (const auto& item : n["inclusions"])
    spec.inclusions.push_back(read_inclusion(item));
  for (const auto& item : n["regions"])
    spec.regions.push_back(read_region(item));
  spec.model = read_model(n["model"]);
  for (const auto& item : n["boundary_conditions"])
    spec.boundary_conditions.push_back(read_boundary_condition(item));
  for (const auto& item : n["loads"])
    spec.loads.push_back(read_load(item));
  spec.loading = read_loading(n["loading"]);
  spec.solver = read_solver(n["solver"]);
  spec.fem = read_fem(n["fem"]);
  spec.outputs = read_outputs(n["outputs"]);
  spec.exact = read_exact(n["exact"]);
  spec.sweeps = read_sweeps(n["sweeps"]);
  return spec;
}

} // namespace psm::cases::loader

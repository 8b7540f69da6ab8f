// The case schema, declared once: every key with its type, default (taken from the default-
// constructed structs of case_spec.h, so the two cannot drift apart), range or valid names, and
// a help line; the lookup of a dotted key and the Markdown description. The walk that checks a
// tree against it is in schema_check.cpp.
#include "common/cases/schema.h"

#include "common/mesh/distributions.h"

#include <limits>

namespace psm::cases::schema {

Bound above(double v) {
  return {v, true};
}
Bound at_least(double v) {
  return {v, false};
}
Bound below(double v) {
  return {v, true};
}
Bound at_most(double v) {
  return {v, false};
}

Key real_key(std::string name, double def, std::string help, std::optional<Bound> min,
             std::optional<Bound> max) {
  Key k = make_key(std::move(name), Type::real, std::move(help));
  k.default_value = format_double(def);
  k.min = min;
  k.max = max;
  return k;
}

Key int_key(std::string name, long long def, std::string help, std::optional<Bound> min,
            std::optional<Bound> max) {
  Key k = make_key(std::move(name), Type::integer, std::move(help));
  k.default_value = std::to_string(def);
  k.min = min;
  k.max = max;
  return k;
}

Key bool_key(std::string name, bool def, std::string help) {
  Key k = make_key(std::move(name), Type::boolean, std::move(help));
  k.default_value = def ? "true" : "false";
  return k;
}

Key string_key(std::string name, std::string def, std::string help) {
  Key k = make_key(std::move(name), Type::string, std::move(help));
  k.default_value = std::move(def);
  return k;
}

namespace {
/// outputs.curve: a bounding-box side or a name of the geometry (checked when the case is loaded,
/// as a selector).
Key curve_key(std::string def) {
  Key k = string_key("curve", std::move(def),
                     "the particles whose summed reaction force against their mean displacement "
                     "is curve.csv (a static run: one point; docs/results.md): bottom/top in y, "
                     "left/right in x, a named curve or group in the one component its boundary "
                     "conditions prescribe");
  k.range_note = "none, bottom, top, left, right, or a curve, loop or Gmsh line group name";
  return k;
}
} // namespace

Key enum_key(std::string name, std::string def, std::vector<std::string> names, std::string help,
             Names from) {
  Key k = make_key(std::move(name), Type::enumeration, std::move(help));
  k.default_value = std::move(def);
  k.names = std::move(names);
  k.names_from = from;
  return k;
}

Key map_key(std::string name, std::string help, std::vector<Key> children) {
  Key k = make_key(std::move(name), Type::map, std::move(help));
  k.children = std::move(children);
  return k;
}

Key required(Key k) {
  k.default_value.reset();
  k.required = true;
  return k;
}

Key when(Key k, std::string sibling, std::vector<std::string> values, bool only) {
  k.when_key = std::move(sibling);
  k.when_values = std::move(values);
  k.only_when = only;
  return k;
}

Key optional_real(std::string name, std::string help, std::optional<Bound> min,
                  std::optional<Bound> max) {
  Key k = make_key(std::move(name), Type::real, std::move(help));
  k.min = min;
  k.max = max;
  return k;
}

Key expression_key(std::string name, std::string help, std::vector<std::string> variables) {
  Key k = make_key(std::move(name), Type::expression, std::move(help));
  k.variables = std::move(variables);
  return k;
}

Key real_pair(std::string name, std::string help) {
  Key k = make_key(std::move(name), Type::real_list, std::move(help));
  k.n_items = 2;
  k.children = {make_key("item", Type::real, "a component")};
  return k;
}

namespace {

// The deal.II FEM reference's own settings (reference_fem/); the particle solver ignores them.
Key build_fem() {
  const FemSettings f;
  const auto positive = above(0.0);
  return map_key(
      "fem", "the deal.II FEM reference (psm_fem); ignored by the particle solver",
      {enum_key("failure_model", f.failure_model,
                "auto (none for model.features elastic, else mohr-coulomb) | none | mohr-coulomb "
                "(with the tension cut-off sigma_t) | rankine (brittle, sequentially linear)"),
       enum_key("linear_solver", f.linear_solver,
                "auto (direct for failure runs and up to direct_max_dofs) | direct (UMFPACK) | "
                "cg-amg (CG + Trilinos ML AMG; symmetric tangents only)"),
       int_key("direct_max_dofs", f.direct_max_dofs,
               "auto, elastic runs: the direct solver up to this many dofs", at_least(1)),
       real_key("solver_tolerance", f.solver_tolerance, "cg-amg: relative residual", positive,
                below(1)),
       real_key("newton_tolerance", f.newton_tolerance,
                "Newton: |r| on the free dofs / |f| (reactions and loads) that ends an increment",
                positive, below(1)),
       int_key("max_newton_iterations", f.max_newton_iterations,
               "Newton iterations before the increment is cut back", at_least(1)),
       int_key("max_cutbacks", f.max_cutbacks,
               "halvings of a load increment that did not converge, before the run fails",
               at_least(0), at_most(30)),
       real_key("cohesion_softening_modulus", f.cohesion_softening_modulus,
                "mohr-coulomb: linear softening c = c0 - H_c kappa [Pa], kappa the accumulated "
                "plastic multiplier of the shear planes (down to 1e-3 c0; 0: perfect plasticity)",
                at_least(0)),
       real_key("tensile_softening_modulus", f.tensile_softening_modulus,
                "mohr-coulomb: linear softening of the cut-off sigma_t = sigma_t0 - H_t kappa [Pa] "
                "(down to 0; 0: perfect plasticity)",
                at_least(0)),
       int_key("sla_teeth", f.sla_teeth,
               "rankine: saw teeth of the sequentially linear softening law (1: G_ft = 0 drop)",
               at_least(1), at_most(100)),
       int_key("sla_max_events", f.sla_max_events, "rankine: stop after this many critical events",
               at_least(1)),
       int_key("degree", f.degree,
               "the element on the mesh's triangles: 1 deal.II's FE_SimplexP(1) (the CST, the "
               "exact calibration's twin), 2 deal.II's FE_SimplexP(2), 3 the project's own cubic "
               "Lagrange triangle (reference_fem/src/lagrange_triangle.h); 2 and 3: elastic "
               "scenes, loads integrated with the element's own shape functions",
               at_least(1), at_most(3))});
}

Key particles_key() {
  const Particles p;
  const auto positive = above(0.0);
  Key particles = map_key(
      "particles", "how the particles are made",
      {enum_key("distribution", p.distribution, {},
                "the particle distribution (docs/cases.md D1-D5)", Names::distributions),
       real_key("spacing", p.spacing, "particle spacing h [m]", positive),
       int_key("seed", static_cast<long long>(p.seed),
               "seed of the random distributions (same seed, same particles everywhere)",
               at_least(0)),
       enum_key("renumbering", p.renumbering,
                "particle order in memory: in the order of first use by the Hilbert-ordered "
                "triangles, along their own Hilbert curve, or as generated")});
  return particles;
}

Key material_key() {
  const model::Material m;
  const auto positive = above(0.0);
  Key nu = real_key("poissons_ratio", m.poissons_ratio, "Poisson's ratio nu [-]");
  nu.range_note = "plane-strain: (-1, 0.5); plane-stress: (-1, 1)";
  Key material = map_key(
      "material", "linear elastic material (default rock-38, docs/cases.md)",
      {real_key("density", m.density, "density rho [kg/m^3]", positive, at_most(1e6)),
       real_key("youngs_modulus", m.youngs_modulus, "Young's modulus E [Pa]", positive,
                at_most(1e15)),
       nu, enum_key("plane_state", m.plane_state, "the 2D idealisation"),
       real_key("tensile_strength", m.tensile_strength, "sigma_t [Pa] (failure)", at_least(0)),
       real_key("cohesion", m.cohesion, "c [Pa] (failure)", at_least(0)),
       real_key("friction_angle", m.friction_angle,
                "phi [degrees], static / internal friction (failure)", at_least(0), below(90)),
       enum_key("flow_rule", m.flow_rule,
                "FEM plasticity: dilation angle = friction angle, or dilation_angle"),
       real_key("dilation_angle", m.dilation_angle,
                "[degrees], used with flow_rule: non-associated", at_least(0), below(90)),
       real_key("sliding_friction_angle", m.sliding_friction_angle,
                "psi [degrees], Coulomb sliding of a broken spring (Eq. 33)", at_least(0),
                below(90)),
       real_key("tensile_fracture_energy", m.tensile_fracture_energy,
                "G_ft [J/m^2] (0: strength criterion only)", at_least(0)),
       real_key("shear_fracture_energy", m.shear_fracture_energy,
                "G_fc [J/m^2] (0: strength criterion only)", at_least(0))});
  return material;
}

/// An inclusion's or region's elastic constants: E (required), nu and rho (the matrix's by
/// default).
struct ElasticKeys {
  Key e, nu, rho;
};

ElasticKeys elastic_keys() {
  const auto positive = above(0.0);
  ElasticKeys k{
      make_key("youngs_modulus", Type::real, "E of the inclusion [Pa]"),
      make_key("poissons_ratio", Type::real, "nu of the inclusion [-] (default: the matrix's)"),
      make_key("density", Type::real, "rho [kg/m^3] (default: the matrix's)")};
  k.nu.range_note = "as material.poissons_ratio";
  k.rho.min = positive;
  k.rho.max = at_most(1e6);
  k.e.min = positive;
  k.e.max = at_most(1e15);
  k.e.required = true;
  return k;
}

Key inclusions_key() {
  Key inclusions = make_key(
      "inclusions", Type::list,
      "circular inclusions of another elastic material: the triangles whose centroid is inside "
      "take its constants (elastic scenes only; the interface is the mesh's staircase)");
  const ElasticKeys k = elastic_keys();
  Key inclusion_r = make_key("radius", Type::real, "radius [m]");
  inclusion_r.min = above(0.0);
  inclusion_r.required = true;
  inclusions.children = {required(real_pair("center", "[x, y] of the centre [m]")), inclusion_r,
                         k.e, k.nu, k.rho};
  return inclusions;
}

Key regions_key() {
  Key regions =
      make_key("regions", Type::list,
               "gmsh: physical surface groups of another elastic material (elastic scenes only)");
  Key region_group = required(string_key("group", "", "the group's name ($PhysicalNames) or tag"));
  region_group.non_empty = true;
  const ElasticKeys k = elastic_keys();
  Key region_e = k.e;
  region_e.help = "E of the region [Pa]";
  Key region_nu = k.nu;
  region_nu.help = "nu of the region [-] (default: the matrix's)";
  regions.children = {region_group, region_e, region_nu, k.rho};
  return regions;
}

Key model_key() {
  const Model model;
  Key model_key =
      map_key("model", "the particle-spring model",
              {enum_key("calibration", model.calibration, {},
                        "how the nine springs of a triangle are calibrated", Names::calibrations),
               enum_key("features", model.features,
                        "which physics: elastic | failure (springs break; freed particles are "
                        "searched for contact)"),
               enum_key("criterion", model.criterion,
                        "failure: particle-stress (Eq. 28-32) | conventional (Eq. 18)"),
               enum_key("particle_stress", model.particle_stress,
                        "the stress the particle-stress criterion reads: cst-average (area-"
                        "weighted triangle stresses around each particle, exact for uniform "
                        "strain) | intact-average (the intact triangles only) | element (per "
                        "edge, its intact triangles: the FEM's measure) | eq28 (Eq. 28, sign "
                        "fixed); docs/failure.md")});
  return model_key;
}

Key loading_key() {
  const auto positive = above(0.0);
  const Loading l;
  Key loading = map_key(
      "loading", "the history of displacement-controlled cases (conditions with vx / vy)",
      {real_key("duration", l.duration, "[s]: a vx/vy condition ends at v * duration", at_least(0)),
       int_key("increments", l.increments, "load increments of a static incremental solve (FEM)",
               at_least(1)),
       real_key("stop_after_drop", l.stop_after_drop,
                "a fraction of the peak force: after its peak, the run stops once the force falls "
                "below this fraction of the peak (0.3: stop when the force falls below 30 % of "
                "the peak; 0: run the whole duration); the particle-spring solver only once a "
                "spring has broken",
                at_least(0), below(1)),
       real_key("hold_tolerance", l.hold_tolerance,
                "particle-spring: after a spring breaks, hold the prescribed displacements until "
                "the unbalanced-force ratio is below this (0: never hold)",
                at_least(0), below(1)),
       real_key("force_window", l.force_window,
                "particle-spring explicit: the curve's force is the mean reaction over this many "
                "wave round trips 2 L / c_p of the specimen (0: the per-step reaction); "
                "peak_force_raw and peak_force_window (one round trip) are always reported; "
                "docs/failure.md",
                at_least(0), at_most(100)),
       enum_key("rate_control", l.rate_control,
                "particle-spring explicit: fixed (the prescribed velocities throughout) | servo "
                "(the velocities scaled down while the unbalanced-force ratio is above "
                "servo_tolerance, held from each break until it is below; docs/failure.md)"),
       real_key("servo_tolerance", l.servo_tolerance,
                "servo: the unbalanced-force ratio the loading is kept below", positive, below(1)),
       enum_key("cascade", l.cascade,
                "particle-spring explicit: simultaneous (every edge that fails in a step breaks in "
                "it) | sequential (servo only: one edge at a time, the most critical, each break "
                "held to equilibrium before the next check; docs/failure.md)"),
       real_key("elastic_start", l.elastic_start,
                "particle-spring explicit, scenes without loads: start at the static equilibrium "
                "of the intact model at this fraction of its first-failure load, moving at the "
                "quasi-static velocity (the linear part solved statically; 0: from rest); "
                "docs/failure.md",
                at_least(0), below(1))});
  return loading;
}

Key explicit_key() {
  const Solver s;
  const ExplicitSettings& x = s.explicit_settings;
  const auto positive = above(0.0);
  Key explicit_settings = map_key(
      "explicit", "the explicit (dynamic relaxation) solver",
      {enum_key("damping", x.damping, "local (Cundall non-viscous) | viscous | none"),
       real_key("damping_coefficient", x.damping_coefficient,
                "local: alpha; viscous: ratio of critical damping", at_least(0), below(1)),
       real_key("time_step_safety", x.time_step_safety,
                "dt = safety * dt_crit (estimated from the largest eigenvalue)", positive,
                at_most(2)),
       real_key("time_step", x.time_step, "dt [s]; 0 = from the eigenvalue estimate", at_least(0)),
       int_key("max_steps", x.max_steps, "stop (with an error) after this many steps", at_least(1)),
       real_key("tolerance", x.tolerance, "unbalanced-force ratio that declares equilibrium",
                positive, below(1)),
       int_key("check_interval", x.check_interval, "steps between equilibrium checks",
               at_least(1))});
  return explicit_settings;
}

Key event_driven_key() {
  const Solver s;
  const auto positive = above(0.0);
  const EventDrivenSettings& ev = s.event_driven;
  Key event_driven = map_key(
      "event_driven", "the event-driven (sequentially linear) driver of a failure scene",
      {int_key("max_events", ev.max_events,
               "the run ends after this many events (summary stop_reason: max-events)",
               at_least(1)),
       int_key("refactor_interval", ev.refactor_interval,
               "a fresh factorization every this many events (rank updates in between)",
               at_least(1)),
       real_key("pair_tolerance", ev.pair_tolerance,
                "sliding broken pairs: the fixed point is reached at max |du| <= this x max |u|",
                positive, below(1)),
       int_key("max_pair_iterations", ev.max_pair_iterations,
               "solves an event may take to settle its broken pairs (Eq. 33) before it fails",
               at_least(1))});
  return event_driven;
}

Key solver_key() {
  const Solver s;
  Key threads = int_key("threads", s.threads, "OpenMP threads; 0 = OpenMP default", at_least(0),
                        at_most(std::numeric_limits<int>::max()));
  threads.range_note = ">= 0 (and fits an int)";
  Key solver =
      map_key("solver", "how the equilibrium is found",
              {enum_key("method", s.method,
                        "auto (static for an elastic scene, explicit with failure or "
                        "displacement control) | static | explicit | event-driven (failure "
                        "scenes under displacement control: the rate-free sequentially linear "
                        "analysis)"),
               enum_key("force_kernel", s.force_kernel, {},
                        "how the internal forces are evaluated (names: the solver's kernel "
                        "registry; auto picks the fastest that is exact for the calibration)",
                        Names::force_kernels),
               threads,
               real_key("memory_limit", s.memory_limit,
                        "refuse a run whose estimated memory exceeds this [bytes] (0: half of "
                        "the machine's physical memory)",
                        at_least(0)),
               explicit_key(), event_driven_key()});
  return solver;
}

Key outputs_key() {
  const Outputs o;
  Key outputs = map_key("outputs", "what a run writes besides its summary",
                        {bool_key("apparent_moduli", o.apparent_moduli,
                                  "E2, nu2 from the mean side displacements (five-distributions)"),
                         bool_key("cst_comparison", o.cst_comparison,
                                  "u_x against the CST FEM on the same mesh (elastic-block)"),
                         bool_key("fields", o.fields, "VTU + CSV of the displacement field"),
                         curve_key(o.curve),
                         int_key("curve_points", o.curve_points,
                                 "samples of the curve over the loading", at_least(2)),
                         probes_key()});
  return outputs;
}

Key build_root() {
  Key sweeps = make_key("sweeps", Type::sweeps,
                        "each a map: dotted key -> list of values; the variants are the cartesian "
                        "product, last axis fastest");

  Key case_name = required(string_key("case", "", "the case's name (the file's stem)"));
  case_name.non_empty = true;
  return map_key("", "",
                 {case_name, string_key("description", "", "one paragraph: what the case is"),
                  string_key("expected", "", "the expected answer with its derivation and units"),
                  geometry_key(), particles_key(), material_key(), constants_key(),
                  inclusions_key(), regions_key(), model_key(), boundary_conditions_key(),
                  loads_key(), loading_key(), solver_key(), build_fem(), outputs_key(), exact_key(),
                  sweeps});
}

} // namespace

const Key& root() {
  static const Key schema = build_root();
  return schema;
}

std::vector<std::string> valid_names(const Key& key, const Registries* registries) {
  switch (key.names_from) {
  case Names::fixed:
    return key.names;
  case Names::calibrations:
    return registries ? registries->calibrations : std::vector<std::string>{};
  case Names::force_kernels:
    return registries ? registries->force_kernels : std::vector<std::string>{};
  case Names::distributions:
    return mesh::distribution_names();
  }
  return {};
}

const Key* resolve(const std::vector<std::string>& parts, std::string& problem) {
  const Key* key = &root();
  bool in_item = false; // past the index of a list
  std::string path;
  for (const auto& part : parts) {
    const std::string here = path.empty() ? "the top level" : path;
    if (key->type == Type::list && !in_item) {
      if (!is_index(part)) {
        problem = path + " is a list: expected an item index (0, 1, ...), got '" + part + "'";
        return nullptr;
      }
      in_item = true;
    } else if (key->type == Type::point_list) {
      if (!is_index(part)) {
        problem = path + " is a list of points: expected an index (0, 1, ...), got '" + part + "'";
        return nullptr;
      }
      key = &key->children[0];
    } else if (key->type == Type::real_list) {
      if (!is_index(part) || std::stoul(part) >= key->n_items) {
        problem = path + " is a list of " + std::to_string(key->n_items) +
                  " numbers: expected an index 0 to " + std::to_string(key->n_items - 1) +
                  ", got '" + part + "'";
        return nullptr;
      }
      key = &key->children[0];
    } else if (key->type == Type::named_values) {
      key = &key->children[0]; // any name: checked when the value is
    } else if (key->type == Type::map || key->type == Type::list) {
      std::vector<std::string> names;
      const Key* child = nullptr;
      for (const auto& c : key->children) {
        names.push_back(c.name);
        if (c.name == part) child = &c;
      }
      if (!child) {
        problem = "unknown key '" + part + "';" + suggestion(part, names) + " valid keys in " +
                  here + ": " + join(names);
        return nullptr;
      }
      key = child;
      in_item = false;
    } else {
      problem = path + " has no keys or items of its own";
      return nullptr;
    }
    path += (path.empty() ? "" : ".") + part;
  }
  return key;
}

std::string range_text(const Key& k) {
  if (!k.range_note.empty()) return k.range_note;
  const auto v = [](const Bound& b) { return format_double(b.value); };
  if (k.min && k.max)
    return std::string("in ") + (k.min->open ? "(" : "[") + v(*k.min) + ", " + v(*k.max) +
           (k.max->open ? ")" : "]");
  if (k.min) return (k.min->open ? "> " : ">= ") + v(*k.min);
  if (k.max) return (k.max->open ? "< " : "<= ") + v(*k.max);
  return "";
}

// ---- the description -----------------------------------------------------------------------
namespace {

std::string child_path(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

std::string type_name(const Key& k) {
  switch (k.type) {
  case Type::real:
    return "number";
  case Type::integer:
    return "integer";
  case Type::boolean:
    return "bool";
  case Type::string:
    return "string";
  case Type::enumeration:
    return "name";
  case Type::map:
    return "map";
  case Type::list:
    return "list of maps";
  case Type::real_list:
    if (k.children[0].type == Type::expression)
      return "list of " + std::to_string(k.n_items) + " (" + type_name(k.children[0]) + ")";
    return "list of " + std::to_string(k.n_items) + " numbers";
  case Type::point_list:
    return "list of [x, y]";
  case Type::sweeps:
    return "list of {key: [values]}";
  case Type::expression:
    return k.variables.empty() ? "number or expression"
                               : "number or expression of " + join(k.variables);
  case Type::named_values:
    return "map of name: " + type_name(k.children[0]);
  }
  return "";
}

std::string cell(std::string text) {
  std::string out;
  for (char c : text)
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void describe_rows(const Key& k, const std::string& path, const Registries* registries,
                   std::string& out) {
  for (const auto& c : k.children) {
    const std::string p = child_path(path, c.name);
    std::string def = c.required                     ? "*required*"
                      : c.type == Type::map          ? ""
                      : c.type == Type::named_values ? "{}"
                      : c.type == Type::list         ? "[]"
                      : c.type == Type::sweeps       ? "[]"
                      : c.default_value              ? "`" + *c.default_value + "`"
                                                     : "(none)";
    if (c.type == Type::string && c.default_value && c.default_value->empty()) def = "`\"\"`";
    const std::string condition = c.when_key + " = " + join(c.when_values, " or ");
    if (c.only_when && !c.when_required)
      def += "; only when " + condition;
    else if (c.only_when)
      def += "; only when " + condition + ", then required";
    else if (!c.when_key.empty())
      def += "; required when " + condition;
    std::string range = range_text(c);
    if (c.type == Type::enumeration) {
      const auto names = valid_names(c, registries);
      range = names.empty() ? "a name of the solver's registry (`psm describe` lists them)"
                            : join(names);
    }
    if (c.type == Type::list && c.n_items > 0)
      range = "at least " + std::to_string(c.n_items) + " item(s)";
    if (c.type == Type::point_list) range = "at least " + std::to_string(c.n_items) + " points";
    if ((c.type == Type::real_list || c.type == Type::point_list) && !c.children.empty()) {
      const Key& item = c.type == Type::real_list ? c.children[0] : c.children[0].children[0];
      const std::string each = range_text(item);
      if (!each.empty()) range += (range.empty() ? "each " : ", each ") + each;
    }
    if (c.non_empty) range = "not empty";
    out += "| `" + p + "` | " + type_name(c) + " | " + cell(def) + " | " + cell(range) + " | " +
           cell(c.help) + " |\n";
    if (c.type == Type::map) describe_rows(c, p, registries, out);
    if (c.type == Type::list) describe_rows(c, p + ".<i>", registries, out);
    if (c.type == Type::named_values) describe_rows(c, p, registries, out);
  }
}

} // namespace

std::string describe(const Registries* registries) {
  std::string out = "| key | type | default | range / names | help |\n|---|---|---|---|---|\n";
  describe_rows(root(), "", registries, out);
  return out;
}

} // namespace psm::cases::schema

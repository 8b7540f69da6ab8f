// The checks of a case that involve more than one key, on the validated tree (before it fills a
// CaseSpec): the Poisson's ratio against the plane state, what elastic-only and failure-only
// keys need, the conditions against the loads and the solver method.
#include "common/cases/case_loader.h"
#include "common/cases/schema.h"

#include <filesystem>
#include <vector>

namespace psm::cases::loader {
namespace fs = std::filesystem;

namespace {
constexpr double kMaxPlaneStrainNu = 0.4999;
constexpr const char* kPlaneStrainRange = "plane-strain needs -1 < nu <= 0.4999";
constexpr const char* kPlaneStressRange = "plane-stress needs -1 < nu < 1";
} // namespace

namespace {

/// Throws the CaseError of a key with its value as written in the file (or the override), the
/// canonical one where it is a default.
struct Fail {
  const YAML::Node& raw;
  const Source& src;
  [[noreturn]] void operator()(const std::string& key, const std::string& canonical,
                               const std::string& problem) const {
    const std::string value = written(raw, key);
    throw CaseError(src.file, key, value.empty() ? canonical : value, problem);
  }
};

/// The Poisson's ratios against the plane state; inclusions only in elastic scenes.
void check_material(const YAML::Node& n, const Fail& fail) {
  const YAML::Node m = n["material"];
  const double nu = number(m["poissons_ratio"]);
  const bool strain =
      enumerated<model::PlaneState>(m["plane_state"]) == model::PlaneState::plane_strain;
  // Plane strain near nu = 0.5: the bulk modulus outgrows the shear modulus (kappa / mu > 5000
  // at 0.4999) and the stiffness is singular to working precision; the limit is where the
  // static solve still reproduces the apparent moduli to 1e-9.
  if (!(nu > -1.0 && (strain ? nu <= kMaxPlaneStrainNu : nu < 1.0)))
    fail("material.poissons_ratio", m["poissons_ratio"].Scalar(),
         std::string("out of range: ") + (strain ? kPlaneStrainRange : kPlaneStressRange) +
             " (the range in which the elasticity matrix D is positive definite" +
             (strain ? ", and not nearly incompressible)" : ")"));

  // The Poisson's ratios of the inclusions and regions, in the same range.
  for (const std::string list : {"inclusions", "regions"})
    for (std::size_t k = 0; k < n[list].size(); ++k) {
      const YAML::Node nu_k = n[list][k]["poissons_ratio"];
      if (nu_k.IsDefined() && !(number(nu_k) > -1.0 &&
                                (strain ? number(nu_k) <= kMaxPlaneStrainNu : number(nu_k) < 1.0)))
        fail(list + "." + std::to_string(k) + ".poissons_ratio", nu_k.Scalar(),
             std::string("out of range: ") + (strain ? kPlaneStrainRange : kPlaneStressRange));
    }
  const YAML::Node inclusions = n["inclusions"];
  const model::Features features = enumerated<model::Features>(n["model"]["features"]);
  const bool elastic = features == model::Features::elastic;
  if (inclusions.size() > 0 && !elastic)
    fail("inclusions", "",
         "inclusions are for elastic scenes only (valid with model.features = "
         "elastic; here model.features = " +
             n["model"]["features"].Scalar() + ")");
}

/// The geometry's keys against its type and the regions; resolves geometry.mesh_file in `norm`.
void check_geometry(YAML::Node norm, const Fail& fail, const Source& src) {
  const YAML::Node& n = norm;
  const bool elastic =
      enumerated<model::Features>(n["model"]["features"]) == model::Features::elastic;
  const YAML::Node g = n["geometry"];
  const std::string kind = g["type"].Scalar();
  const YAML::Node regions = n["regions"];
  if (g["split_quads"].Scalar() == "true" && kind != model::name_of(Geometry::Kind::gmsh))
    fail("geometry.split_quads", "true",
         "splits the quadrangles of a Gmsh file: valid with geometry.type = gmsh (here " + kind +
             ")");
  if (regions.size() > 0 && kind != model::name_of(Geometry::Kind::gmsh))
    fail("regions", "",
         "regions are Gmsh physical surface groups: valid with geometry.type = "
         "gmsh (here " +
             kind + "); use inclusions for circles");
  if (regions.size() > 0 && !elastic)
    fail("regions", "",
         "regions are for elastic scenes only (valid with model.features = "
         "elastic; here model.features = " +
             n["model"]["features"].Scalar() + ")");
  if (kind == model::name_of(Geometry::Kind::dogbone)) {
    if (!(number(g["gauge_width"]) < number(g["grip_width"])))
      fail("geometry.gauge_width", g["gauge_width"].Scalar(),
           "must be < geometry.grip_width = " + g["grip_width"].Scalar() + " for a dog-bone");
    if (!(number(g["gauge_length"]) < number(g["total_length"])))
      fail("geometry.gauge_length", g["gauge_length"].Scalar(),
           "must be < geometry.total_length = " + g["total_length"].Scalar() + " for a dog-bone");
  }
  if (kind == model::name_of(Geometry::Kind::gmsh)) {
    const std::string file = g["mesh_file"].Scalar();
    if (file.empty())
      throw CaseError(src.file, "geometry.mesh_file", "", "must not be empty for type gmsh");
    std::error_code ec;
    fs::path path = fs::path(file).is_absolute() ? fs::path(file) : src.dir / file;
    path = fs::absolute(path, ec).lexically_normal();
    if (!fs::is_regular_file(path, ec))
      fail("geometry.mesh_file", file, "mesh file not found: " + path.string());
    norm["geometry"]["mesh_file"] = path.string();
  }
}

/// The boundary conditions and the loads; returns whether a condition controls a displacement
/// (vx or vy).
bool check_conditions(const YAML::Node& n, const Fail& fail) {
  const YAML::Node bcs = n["boundary_conditions"];
  bool controlled = false;
  for (std::size_t i = 0; i < bcs.size(); ++i) {
    const std::string key = "boundary_conditions." + std::to_string(i);
    const YAML::Node b = bcs[i];
    if (!b["ux"].IsDefined() && !b["uy"].IsDefined() && !b["vx"].IsDefined() &&
        !b["vy"].IsDefined())
      fail(key, "", "needs at least one of ux, uy, vx, vy (a prescribed displacement)");
    for (const std::string c : {"x", "y"})
      if (b["u" + c].IsDefined() && b["v" + c].IsDefined())
        fail(key + ".v" + c, b["v" + c].Scalar(),
             "conflicts with u" + c + ": a component is either fixed or controlled");
    controlled = controlled || b["vx"].IsDefined() || b["vy"].IsDefined();
  }
  const YAML::Node loading = n["loading"];
  if (controlled && !(number(loading["duration"]) > 0.0))
    fail("loading.duration", loading["duration"].Scalar(),
         "must be > 0 where a boundary condition has vx or vy (displacement control)");
  if (controlled &&
      enumerated<model::SolverMethod>(n["solver"]["method"]) == model::SolverMethod::static_)
    fail("solver.method", "static",
         "a boundary condition with vx or vy (displacement control) is solved by a "
         "driver (valid with vx/vy: auto, explicit, event-driven)");
  const YAML::Node loads = n["loads"];
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const std::string key = "loads." + std::to_string(i);
    const YAML::Node l = loads[i];
    std::vector<std::string> given;
    for (const char* k : {"traction", "pressure", "force", "body_force"})
      if (l[k].IsDefined()) given.push_back(k);
    if (given.size() != 1)
      fail(key, "",
           given.empty() ? "needs one of traction, pressure, force, body_force"
                         : "has " + schema::join(given, " and ") +
                               ": expected exactly one of traction, pressure, force, body_force "
                               "(write two loads for two)");
    const std::string on = l["on"].IsDefined() ? l["on"].Scalar() : "";
    if (given[0] == "body_force" && !on.empty())
      fail(key + ".on", on, "a body_force acts on the whole domain: remove on");
    if (given[0] != "body_force" && on.empty())
      fail(key + ".on", "", "missing required key: which boundary edges, or point for a force");
    if (given[0] == "force" && on != "point")
      fail(key + ".on", on, "a force acts on one particle: expected on: point with point: [x, y]");
    const bool corner =
        on == "bottom-left" || on == "bottom-right" || on == "top-left" || on == "top-right";
    if ((given[0] == "traction" || given[0] == "pressure") && (on == "point" || corner))
      fail(key + ".on", on,
           "a " + given[0] +
               " acts on boundary edges: expected a side, a curve or a group "
               "(for a single particle use force with on: point)");
  }
  return controlled;
}

/// loading.elastic_start: an explicit failure run under displacement control, without loads and
/// with prescribed displacements that start at 0 (the static part scales the velocities only).
void check_elastic_start(const YAML::Node& n, bool controlled, const Fail& fail) {
  const YAML::Node value = n["loading"]["elastic_start"];
  if (number(value) == 0.0) return;
  const std::string why = "starts an explicit failure run from the static state at a fraction of "
                          "its first-failure load: ";
  if (enumerated<model::Features>(n["model"]["features"]) != model::Features::failure ||
      enumerated<model::SolverMethod>(n["solver"]["method"]) == model::SolverMethod::event_driven)
    fail("loading.elastic_start", value.Scalar(),
         why + "needs model.features = failure and solver.method auto or explicit (0 otherwise)");
  if (!controlled)
    fail("loading.elastic_start", value.Scalar(),
         why + "needs displacement control (a boundary condition with vx or vy)");
  if (n["loads"].size() > 0)
    fail("loading.elastic_start", value.Scalar(),
         why + "needs a scene without loads (it scales the prescribed displacements only)");
  const YAML::Node bcs = n["boundary_conditions"];
  for (std::size_t i = 0; i < bcs.size(); ++i)
    for (const char* c : {"ux", "uy"})
      if (bcs[i][c].IsDefined() && number(bcs[i][c]) != 0.0)
        fail("loading.elastic_start", value.Scalar(),
             why + "needs prescribed displacements that start at 0 (boundary_conditions." +
                 std::to_string(i) + "." + c + " = " + bcs[i][c].Scalar() + ")");
}

/// loading.cascade = sequential holds after each break: it needs the servo's holds.
void check_cascade(const YAML::Node& n, const Fail& fail) {
  const YAML::Node cascade = n["loading"]["cascade"];
  if (enumerated<model::Cascade>(cascade) != model::Cascade::sequential) return;
  if (enumerated<model::RateControl>(n["loading"]["rate_control"]) != model::RateControl::servo)
    fail("loading.cascade", cascade.Scalar(),
         "breaks one edge at a time and holds the loading to equilibrium after each: needs "
         "loading.rate_control = servo (it is " +
             n["loading"]["rate_control"].Scalar() + ")");
}

/// The solver method, the failure model and the outputs against the scene.
void check_choices(const YAML::Node& n, bool controlled, const Fail& fail) {
  const model::Features features = enumerated<model::Features>(n["model"]["features"]);
  const bool elastic = features == model::Features::elastic;
  const std::string method = n["solver"]["method"].Scalar();
  using model::SolverMethod;
  const SolverMethod method_id = enumerated<SolverMethod>(n["solver"]["method"]);
  if (features == model::Features::failure && method_id == SolverMethod::static_)
    fail("solver.method", "static",
         "a failure scene is solved by a driver (valid with model.features = failure: auto, "
         "explicit, event-driven)");
  if (method_id == SolverMethod::event_driven && features != model::Features::failure)
    fail("solver.method", method,
         "drives a failure scene: needs model.features = failure (valid with model.features = " +
             n["model"]["features"].Scalar() + ": auto, static, explicit)");
  if (method_id == SolverMethod::event_driven && !controlled)
    fail("solver.method", method,
         "needs displacement control: a boundary condition with vx or vy (the load factor "
         "scales it)");
  if (enumerated<model::ParticleStress>(n["model"]["particle_stress"]) !=
          model::ParticleStress::cst_average &&
      enumerated<model::Criterion>(n["model"]["criterion"]) != model::Criterion::particle_stress)
    fail("model.particle_stress", n["model"]["particle_stress"].Scalar(),
         "is read by the particle-stress criterion only (model.criterion = " +
             n["model"]["criterion"].Scalar() + "); leave it at cst-average");
  const std::string fem_failure = n["fem"]["failure_model"].Scalar();
  const model::FailureLaw law = enumerated<model::FailureLaw>(n["fem"]["failure_model"]);
  if (elastic && law != model::FailureLaw::automatic && law != model::FailureLaw::none)
    fail("fem.failure_model", fem_failure,
         "needs model.features = failure (valid with model.features = elastic: auto, none)");
  if (n["fem"]["degree"].Scalar() != "1") {
    const std::string degree = n["fem"]["degree"].Scalar();
    if (!elastic)
      fail("fem.degree", degree,
           "degree 2 and 3 are for elastic scenes (here model.features = " +
               n["model"]["features"].Scalar() + "; valid: 1)");
    if (n["outputs"]["curve"].Scalar() != "none")
      fail("fem.degree", degree,
           "a force-displacement curve (outputs.curve) is measured at the particles, and an "
           "element of degree 2 or 3 carries reactions between them too (valid with a curve: 1)");
  }
  if (n["outputs"]["curve"].Scalar() != "none" && !controlled && n["loads"].size() == 0)
    fail("outputs.curve", n["outputs"]["curve"].Scalar(),
         "a curve needs a loading: a boundary condition with vx/vy, or a load");
}

} // namespace

void check_cross(YAML::Node norm, const YAML::Node& raw, const Source& src) {
  const Fail fail{raw, src};
  check_material(norm, fail);
  check_geometry(norm, fail, src);
  const bool controlled = check_conditions(norm, fail);
  check_choices(norm, controlled, fail);
  check_elastic_start(norm, controlled, fail);
  check_cascade(norm, fail);
}

} // namespace psm::cases::loader

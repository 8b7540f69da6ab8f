#pragma once
// A case: one YAML file under cases/, read by both solvers through load_case().
// The schema (every key with its default, range and help) is declared once, in schema.cpp;
// `psm describe` prints it as a table; cases/README.md documents the schema with that table.
#include "common/mesh/mesh.h"
#include "common/model/material.h"
#include "common/model/options.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace psm::cases {

/// Bad input in a case file or an override. what() is the full message; the parts are kept
/// for tests and tools. The message always names the file, the key, the value and the valid
/// range or names, as "<file>: <key> = <value>: <problem>" (" = <value>" omitted where there is
/// none, e.g. a missing key), e.g.
///   cases/x.yaml: material.poissons_ratio = 0.5: out of range: plane-strain needs -1 < nu < 0.5
/// An error caused by an override names it in the file part: "cases/x.yaml (--set k=v): ...".
class CaseError : public std::runtime_error {
public:
  CaseError(std::string file, std::string key, std::string value, std::string problem);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& problem() const { return problem_; }

private:
  std::string file_, key_, value_, problem_;
};

/// One curve of a general domain's loop (geometry.type: domain): a segment from -> to, or an arc
/// of a circle from polar angle angles[0] to angles[1] (degrees; counter-clockwise when the
/// second is larger).
struct CurveSpec {
  enum class Kind { segment, arc };
  Kind kind = Kind::segment;
  double from_x = 0, from_y = 0, to_x = 0, to_y = 0; ///< segment [m]
  double center_x = 0, center_y = 0, radius = 0;     ///< arc [m]
  double angle_begin = 0, angle_end = 0;             ///< arc [degrees]
  std::string name;                                  ///< "" : the default name

  bool operator==(const CurveSpec&) const = default;
};
constexpr std::array<std::pair<CurveSpec::Kind, std::string_view>, 2> names_of(CurveSpec::Kind) {
  return {{{CurveSpec::Kind::segment, "segment"}, {CurveSpec::Kind::arc, "arc"}}};
}

/// A hole of a general domain: a circle, a polygon, or a loop of curves.
struct HoleSpec {
  enum class Kind { circle, polygon, curves };
  Kind kind = Kind::circle;
  double center_x = 0, center_y = 0, radius = 0; ///< circle [m]
  std::vector<std::pair<double, double>> points; ///< polygon [m]
  std::vector<CurveSpec> curves;                 ///< curves
  std::string name;                              ///< "" : hole-k

  bool operator==(const HoleSpec&) const = default;
};
constexpr std::array<std::pair<HoleSpec::Kind, std::string_view>, 3> names_of(HoleSpec::Kind) {
  return {{{HoleSpec::Kind::circle, "circle"},
           {HoleSpec::Kind::polygon, "polygon"},
           {HoleSpec::Kind::curves, "curves"}}};
}

struct Geometry {
  enum class Kind { rectangle, dogbone, gmsh, domain, disc };
  Kind kind = Kind::rectangle;
  double width = 0.1;  ///< rectangle [m]
  double height = 0.2; ///< rectangle [m]
  // dog-bone [m]
  double total_length = 0.150;
  double grip_width = 0.050;
  double gauge_width = 0.025;
  double gauge_length = 0.050;
  double fillet_radius = 0.025;
  std::string mesh_file;    ///< gmsh: path, resolved relative to the case file
  bool split_quads = false; ///< gmsh: split quadrangles into two triangles (else an error)
  double center_x = 0.0, center_y = 0.0, radius = 0.0; ///< disc [m]
  std::vector<CurveSpec> outer;                        ///< domain: the outer loop
  std::vector<HoleSpec> holes;                         ///< domain
  double thickness = 1.0;                              ///< t [m]

  bool operator==(const Geometry&) const = default;
};
constexpr std::array<std::pair<Geometry::Kind, std::string_view>, 5> names_of(Geometry::Kind) {
  return {{{Geometry::Kind::rectangle, "rectangle"},
           {Geometry::Kind::dogbone, "dogbone"},
           {Geometry::Kind::gmsh, "gmsh"},
           {Geometry::Kind::domain, "domain"},
           {Geometry::Kind::disc, "disc"}}};
}

struct Particles {
  std::string distribution = "hex"; ///< a name of mesh::distribution_registry()
  double spacing = 0.005;           ///< h [m]
  std::uint64_t seed = 1;
  mesh::Renumbering renumbering = mesh::Renumbering::hilbert;

  bool operator==(const Particles&) const = default;
};

/// A circular inclusion of another linear elastic material (the stiffness-contrast hard case).
/// The triangles whose centroid lies inside the circle are mesh region k + 1 (k: the inclusion's
/// place in the list; later inclusions win where circles overlap) and take its E, and its nu and
/// rho where given (else the matrix's). The interface is the mesh's staircase around the circle:
/// particles are not placed on it. Elastic scenes only.
struct Inclusion {
  double center_x = 0.0, center_y = 0.0; ///< [m]
  double radius = 0.0;                   ///< [m]
  double youngs_modulus = 0.0;           ///< [Pa]
  bool has_poissons_ratio = false, has_density = false;
  double poissons_ratio = 0.0; ///< [-]
  double density = 0.0;        ///< [kg/m^3]

  bool operator==(const Inclusion&) const = default;
};

/// A Gmsh physical surface group given its own linear elastic material: its triangles are mesh
/// region inclusions.size() + k + 1 (k: its place in the list) and take its E, and its nu and
/// rho where given (else the matrix's). Elastic scenes with a gmsh geometry only.
struct RegionMaterial {
  std::string group;           ///< the group's name in $PhysicalNames, or its tag
  double youngs_modulus = 0.0; ///< [Pa]
  bool has_poissons_ratio = false, has_density = false;
  double poissons_ratio = 0.0, density = 0.0;

  bool operator==(const RegionMaterial&) const = default;
};

struct Model {
  std::string calibration = "exact"; ///< a name of the solver's calibration registry
  model::Features features = model::Features::elastic; ///< contact follows failure
  model::Criterion criterion = model::Criterion::particle_stress;
  model::ParticleStress particle_stress = model::ParticleStress::cst_average;

  bool operator==(const Model&) const = default;
};

/// Which particles a condition acts on (cases/README.md, "Selectors"): `where` is a side of the
/// mesh's bounding box (nodes within 1e-9 of the box size of the extreme coordinate), a corner
/// (the node nearest to it), `point` (the node nearest to x, y), the name of a curve or loop of
/// the domain (the nodes on it), or for a Gmsh mesh the name or tag of a physical line group.
struct Selector {
  std::string where = "bottom";
  double x = 0.0, y = 0.0; ///< for `point`

  bool operator==(const Selector&) const = default;
};
/// The selectors that need no name from the geometry.
const std::vector<std::string>& builtin_selectors();

/// Prescribed displacement: a component is constrained when has_ux / has_uy (a fixed value) or
/// has_vx / has_vy (displacement control: u = v t, from 0, over loading.duration).
struct BoundaryCondition {
  Selector on;
  bool has_ux = false, has_uy = false;
  double ux = 0.0, uy = 0.0; ///< [m]
  /// ux, uy as expressions of x, y (evaluated at each particle); "" where given as numbers.
  std::string ux_expression{}, uy_expression{};
  bool has_vx = false, has_vy = false;
  double vx = 0.0, vy = 0.0; ///< [m/s]

  bool operator==(const BoundaryCondition&) const = default;
};

/// The loading history of displacement-controlled cases (boundary conditions with vx / vy).
struct Loading {
  double duration = 0.0;        ///< [s]; a vx/vy condition ends at v * duration
  long increments = 100;        ///< load increments of a static incremental (FEM) solve
  double stop_after_drop = 0.0; ///< stop once the force fell below this fraction of its peak
                                ///< after the peak (0: run the whole duration)
  double hold_tolerance = 0.0;  ///< particle-spring: after a break, hold the loading until the
                                ///< unbalanced-force ratio is below this (0: never hold)
  double force_window = 0.0;    ///< particle-spring explicit: the force measure's window in wave
                                ///< round trips 2 L / c_p (0: the per-step reaction)
  model::RateControl rate_control = model::RateControl::fixed; ///< particle-spring explicit
  double servo_tolerance = 3e-3; ///< servo: the unbalanced-force ratio it keeps below
  model::Cascade cascade = model::Cascade::simultaneous; ///< particle-spring explicit, servo
  double elastic_start = 0.0; ///< particle-spring explicit: start at the static state at this
                              ///< fraction of the first-failure load (0: from rest)

  bool operator==(const Loading&) const = default;
};

/// A load: a uniform traction [Pa] or a normal pressure [Pa] on the boundary edges a selector
/// picks, a force [N] on the particle nearest to a point, or a body force [N/m^3] on the whole
/// domain. Traction: tension positive (outward normal pulling is positive): compression 1 MPa
/// on the top side is traction [0, -1e6]. Pressure: positive pushes on the surface, along the
/// inward normal.
struct Load {
  enum class Kind { traction, pressure, force, body_force };
  Kind kind = Kind::traction;
  Selector on;
  double traction_x = 0.0, traction_y = 0.0;
  double pressure = 0.0;
  double force_x = 0.0, force_y = 0.0;
  double body_x = 0.0, body_y = 0.0;
  /// A traction's or body force's components, or a pressure (expression_x), as expressions of
  /// x, y; "" where given as numbers (then the numbers above hold).
  std::string expression_x{}, expression_y{};
  bool has_expressions() const { return !expression_x.empty() || !expression_y.empty(); }

  bool operator==(const Load&) const = default;
};

/// A quantity of the solution written into the summary under `name`: the mean over the
/// selected particles of u_x, u_y or the radial displacement (u . (x - center) / |x - center|).
struct Probe {
  std::string name;
  Selector on;
  enum class Component { ux, uy, radial };
  Component component = Component::uy;
  double center_x = 0.0, center_y = 0.0;

  bool operator==(const Probe&) const = default;
};
constexpr std::array<std::pair<Probe::Component, std::string_view>, 3> names_of(Probe::Component) {
  return {{{Probe::Component::ux, "ux"},
           {Probe::Component::uy, "uy"},
           {Probe::Component::radial, "radial"}}};
}

/// The closed-form solution of an elastic scene (`exact:`): displacement and stress as
/// expressions of x, y and the case's constants; given, both solvers report the error norms
/// (common/norms, docs/verification.md). Empty strings: no closed form.
struct Exact {
  std::string ux, uy, sxx, syy, sxy;
  bool has_stress_point = false;
  double point_x = 0.0, point_y = 0.0; ///< the point stress error at the particle nearest to it
  enum class StressComponent { sxx, syy, sxy };
  StressComponent stress_component = StressComponent::sxx;
  bool given() const { return !ux.empty(); }

  bool operator==(const Exact&) const = default;
};
constexpr std::array<std::pair<Exact::StressComponent, std::string_view>, 3>
names_of(Exact::StressComponent) {
  return {{{Exact::StressComponent::sxx, "sxx"},
           {Exact::StressComponent::syy, "syy"},
           {Exact::StressComponent::sxy, "sxy"}}};
}

struct ExplicitSettings {
  model::Damping damping = model::Damping::local; ///< local is Cundall's non-viscous damping
  double damping_coefficient = 0.7; ///< local: alpha in [0, 1); viscous: ratio of critical
  double time_step_safety = 0.9;    ///< dt = safety * dt_crit(estimated), (0, 2]
  double time_step = 0.0;           ///< [s]; 0 = from the eigenvalue estimate
  long max_steps = 2000000;
  double tolerance = 1e-9; ///< unbalanced-force ratio that declares equilibrium
  long check_interval = 100;

  bool operator==(const ExplicitSettings&) const = default;
};

/// The event-driven (sequentially linear) driver of a failure scene (docs/failure.md).
struct EventDrivenSettings {
  long max_events = 100000;        ///< the run ends (stop_reason max-events) after this many
  long refactor_interval = 500;    ///< a fresh factorization every this many events
  double pair_tolerance = 1e-8;    ///< sliding pairs: fixed point reached at max|du| <= this max|u|
  long max_pair_iterations = 5000; ///< solves an event may take to settle its broken pairs

  bool operator==(const EventDrivenSettings&) const = default;
};

struct Solver {
  /// auto: static for an elastic scene, explicit with failure or displacement control
  model::SolverMethod method = model::SolverMethod::automatic;
  std::string force_kernel = "auto"; ///< a name of the solver's force-kernel registry
  int threads = 0;                   ///< 0 = OpenMP default
  double memory_limit = 0.0;         ///< [bytes]; 0 = half of the physical memory
  ExplicitSettings explicit_settings;
  EventDrivenSettings event_driven;

  bool operator==(const Solver&) const = default;
};

/// Settings of the deal.II FEM reference (reference_fem/); the particle solver ignores them.
struct FemSettings {
  model::FailureLaw failure_model = model::FailureLaw::automatic;
  model::LinearSolver linear_solver = model::LinearSolver::automatic;
  long direct_max_dofs = 50000;    ///< auto: direct (UMFPACK) up to this many dofs
  double solver_tolerance = 1e-12; ///< cg-amg: relative residual
  double newton_tolerance = 1e-10; ///< relative residual of a Newton iteration
  long max_newton_iterations = 30;
  long max_cutbacks = 8;                   ///< halvings of a load increment that did not converge
  double cohesion_softening_modulus = 0.0; ///< H_c [Pa]: c = c0 - H_c kappa (0: perfect)
  double tensile_softening_modulus = 0.0;  ///< H_t [Pa]: sigma_t = sigma_t0 - H_t kappa
  long sla_teeth = 1;                      ///< rankine: saw teeth of the sequentially linear law
  long sla_max_events = 20000;             ///< rankine: stop after this many critical events
  long degree = 1; ///< FE_SimplexP degree: 1 (the CST), 2 or 3 (elastic scenes only)

  bool operator==(const FemSettings&) const = default;
};

struct Outputs {
  bool apparent_moduli = false; ///< E2, nu2 from the mean side displacements (five-distributions)
  bool cst_comparison = false;  ///< u_x against the CST FEM on the same mesh (elastic-block)
  bool fields = true;           ///< VTU + CSV of the displacement field
  std::string curve = "none";   ///< none | bottom | top | left | right: reaction force on that
                                ///< side against its displacement (y for bottom/top, x else)
  long curve_points = 200;      ///< samples of the curve over the loading
  std::vector<Probe> probes;

  bool operator==(const Outputs&) const = default;
};

/// One sweep: the cartesian product of its axes; each axis is a key and a list of values.
struct Sweep {
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;

  bool operator==(const Sweep&) const = default;
};

struct CaseSpec {
  std::string file; ///< the case file it was read from (for messages)
  std::string name;
  std::string description;
  std::string expected; ///< the expected answer with derivation and units (header text)
  Geometry geometry;
  Particles particles;
  model::Material material;
  /// The named constants of the expressions (`constants:`), resolved in order; the material's E
  /// and nu come before them (expression_constants() in case_expressions.h).
  std::vector<std::pair<std::string, double>> constants;
  std::vector<Inclusion> inclusions;
  std::vector<RegionMaterial> regions;
  Model model;
  std::vector<BoundaryCondition> boundary_conditions;
  std::vector<Load> loads;
  Loading loading;
  Solver solver;
  FemSettings fem;
  Outputs outputs;
  Exact exact;
  std::vector<Sweep> sweeps;
  std::string effective_yaml; ///< every parameter, defaults filled in, overrides applied

  bool operator==(const CaseSpec&) const = default;
};

/// `--set key=value`, e.g. material.poissons_ratio=0.3 or loads.0.traction=[0,-2e6].
struct Override {
  std::string key;
  std::string value;

  bool operator==(const Override&) const = default;
};
Override parse_override(const std::string& text); ///< throws CaseError

/// Names that other components own; the loader checks against them so that messages list the
/// valid names from the registries themselves.
struct Registries {
  std::vector<std::string> calibrations;  ///< empty: calibration names are not checked (the FEM)
  std::vector<std::string> force_kernels; ///< empty: not checked (the FEM)
};

/// Reads, applies the overrides to the YAML tree, then validates (so an override is checked exactly
/// like the file) and checks every value of every sweep axis. Throws CaseError.
CaseSpec load_case(const std::string& path, const std::vector<Override>& overrides,
                   const Registries& registries);
/// Same, from text; `file` is the name used in messages.
CaseSpec load_case_from_string(const std::string& yaml_text, const std::string& file,
                               const std::vector<Override>& overrides,
                               const Registries& registries);

/// The variants of a case: one override list per point of each sweep (in file order, last axis
/// fastest), with a short id such as "distribution=hex,calibration=exact,spacing=0.005".
struct Variant {
  std::string id;
  std::vector<Override> overrides;

  bool operator==(const Variant&) const = default;
};
std::vector<Variant> expand_sweeps(const CaseSpec& spec);

/// Every key with type, default, range and help, as Markdown.
std::string describe_schema();
/// Same, listing the calibration names of `registries`.
std::string describe_schema(const Registries& registries);

/// The material of mesh region r: 0 the matrix (`material`), k + 1 inclusion k, then the
/// `regions`. Throws CaseError (key `inclusions`) for a region the case does not define.
model::Material material_of_region(const CaseSpec& spec, int region);
/// One material per region 0 ... inclusions.size().
std::vector<model::Material> region_materials(const CaseSpec& spec);

} // namespace psm::cases

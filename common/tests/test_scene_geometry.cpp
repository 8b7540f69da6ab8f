// Scenes a user writes: general domains and discs in case files, selectors by curve name and
// by Gmsh physical group, pressures, point and body forces, probes; and the inputs that must be
// an error (exit 2 in the programs): conflicting conditions, pieces without support, a bad
// Gmsh mesh, too many sweep variants, a run beyond the memory limit.
#include "common/cases/scene.h"
#include "common/mesh/mesh.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <unistd.h>

namespace psm::cases {
namespace {

namespace fs = std::filesystem;
constexpr double pi = std::numbers::pi;

const Registries kRegistries{{"exact"}, {"auto"}};

/// `text` with `from` replaced by `to` (a test failure when `from` is not in it).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

CaseSpec load(const std::string& yaml, const std::string& file = "cases/s.yaml") {
  return load_case_from_string(yaml, file, {}, kRegistries);
}

/// The CaseError of `f`; a test failure when there is none. Checks that it names the key and
/// each of `parts`.
void expect_case_error(const std::function<void()>& f, const std::string& key,
                       std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no CaseError, expected one at " << key;
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "'" << p << "' not in " << e.what();
  }
}

// A quarter ring (a = 0.05, b = 0.1) with named curves, as cases/lame-ring.yaml.
const std::string ring = R"(case: ring
geometry:
  type: domain
  outer:
    - {type: segment, from: [0.05, 0], to: [0.1, 0], name: symmetry-x}
    - {type: arc, center: [0, 0], radius: 0.1, angles: [0, 90], name: outer-arc}
    - {type: segment, from: [0, 0.1], to: [0, 0.05], name: symmetry-y}
    - {type: arc, center: [0, 0], radius: 0.05, angles: [90, 0], name: bore}
particles: {distribution: mesh, spacing: 0.005}
boundary_conditions:
  - {on: symmetry-x, uy: 0}
  - {on: symmetry-y, ux: 0}
loads:
  - {on: bore, pressure: 1.0e7}
)";

// A plate with a circular hole and a half-disc-shaped hole, both unnamed.
const std::string plate = R"(case: plate
geometry:
  type: domain
  outer:
    - {type: segment, from: [0, 0], to: [0.2, 0]}
    - {type: segment, from: [0.2, 0], to: [0.2, 0.1]}
    - {type: segment, from: [0.2, 0.1], to: [0, 0.1]}
    - {type: segment, from: [0, 0.1], to: [0, 0]}
  holes:
    - {type: circle, center: [0.05, 0.05], radius: 0.02}
    - type: curves
      curves:
        - {type: arc, center: [0.14, 0.04], radius: 0.03, angles: [0, 180], name: dome}
        - {type: segment, from: [0.11, 0.04], to: [0.17, 0.04], name: floor}
particles: {distribution: hex, spacing: 0.004}
boundary_conditions:
  - {on: left, ux: 0, uy: 0}
loads:
  - {on: hole-1, pressure: 1.0e6}
)";

TEST(SceneGeometry, DomainAreaAndNames) {
  const CaseSpec spec = load(plate);
  const mesh::Domain d = build_domain(spec.geometry);
  EXPECT_NEAR(d.area(), 0.02 - pi * 0.02 * 0.02 - pi * 0.03 * 0.03 / 2, 1e-15);
  const std::vector<std::string> names = d.names();
  for (const char* n : {"outer", "hole-1", "hole-2", "outer-3", "hole-1-0", "dome", "floor"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

// Requirement: a selector by curve name picks exactly the particles on that curve.
TEST(SceneGeometry, SelectorByNamePicksTheCurvesParticles) {
  const CaseSpec spec = load(ring);
  const mesh::Mesh m = build_mesh(spec);
  const std::vector<int> bore = select_nodes(m, {"bore"}, spec.file, "x");
  int on_bore = 0;
  for (const mesh::Point& p : m.points)
    on_bore += std::abs(std::hypot(p.x, p.y) - 0.05) < 1e-12;
  EXPECT_EQ(static_cast<int>(bore.size()), on_bore);
  for (int n : bore)
    EXPECT_NEAR(std::hypot(m.points[n].x, m.points[n].y), 0.05, 1e-12);
  for (int n : select_nodes(m, {"symmetry-x"}, spec.file, "x"))
    EXPECT_EQ(m.points[n].y, 0.0);
  // The loop's name picks all its curves.
  EXPECT_EQ(select_nodes(m, {"outer"}, spec.file, "x").size(),
            static_cast<std::size_t>(mesh::boundary_edges(m).size()));
}

// Requirement: a pressure on a full circular hole has zero resultant; on a half circle (an arc of
// radius R) it is p 2 R t, normal to the chord.
TEST(SceneGeometry, PressureResultants) {
  const CaseSpec spec = load(plate);
  const mesh::Mesh m = build_mesh(spec);
  std::vector<double> f = build_load_vector(spec, m);
  double fx = 0, fy = 0;
  for (std::size_t i = 0; i < f.size(); i += 2)
    fx += f[i], fy += f[i + 1];
  EXPECT_NEAR(fx, 0.0, 1e-9);
  EXPECT_NEAR(fy, 0.0, 1e-9);
  CaseSpec dome = spec;
  dome.loads[0].on.where = "dome";
  f = build_load_vector(dome, m);
  fx = fy = 0;
  for (std::size_t i = 0; i < f.size(); i += 2)
    fx += f[i], fy += f[i + 1];
  // The dome is the roof of the hole: the pressure pushes the material up, away from the hole.
  EXPECT_NEAR(fx, 0.0, 1e-9);
  EXPECT_NEAR(fy, 1e6 * 2 * 0.03, 1e-6);
  // A traction on an arc is uniform: total = traction x chord-polygon length x t.
  CaseSpec drag = spec;
  drag.loads[0] = Load{Load::Kind::traction, {"hole-1"}, 1e6, 0.0};
  f = build_load_vector(drag, m);
  double total = 0, length = 0;
  for (std::size_t i = 0; i < f.size(); i += 2)
    total += f[i];
  for (const mesh::BoundaryEdge& e : select_edges(m, {"hole-1"}, spec.file, "x"))
    length += std::hypot(m.points[e.b].x - m.points[e.a].x, m.points[e.b].y - m.points[e.a].y);
  EXPECT_NEAR(total, 1e6 * length, 1e-6);
  EXPECT_NEAR(length, 2 * pi * 0.02, 0.01 * 2 * pi * 0.02);
}

// Requirement: a point force lands on the particle nearest to its point (distance in the
// summary quantities); a point away from the mesh is an error naming the load's point.
TEST(SceneGeometry, PointForceOnTheNearestParticle) {
  const CaseSpec spec = load(replaced(plate, "{on: hole-1, pressure: 1.0e6}",
                                      "{on: point, point: [0.2, 0.0501], force: [0, -1000]}"));
  const mesh::Mesh m = build_mesh(spec);
  const std::vector<double> f = build_load_vector(spec, m);
  const int n = nearest_node(m, 0.2, 0.0501);
  EXPECT_EQ(f[2 * n + 1], -1000.0);
  double sum = 0;
  for (double v : f)
    sum += v;
  EXPECT_EQ(sum, -1000.0);
  const auto q = scene_quantities(spec, m);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[1].first, "point_load_distance");
  EXPECT_NEAR(q[1].second, std::hypot(m.points[n].x - 0.2, m.points[n].y - 0.0501), 1e-15);
  CaseSpec far = spec;
  far.loads[0].on.x = 0.5;
  expect_case_error([&] { build_load_vector(far, m); }, "loads.0.point",
                    {"[0.5, 0.0501]", "within the mean edge length"});
}

// Requirement: a body force gives b A t in total (consistent P1 forces).
TEST(SceneGeometry, BodyForceTotal) {
  CaseSpec spec =
      load(replaced(plate, "{on: hole-1, pressure: 1.0e6}", "{body_force: [0, -24525]}"));
  spec.geometry.thickness = 0.5;
  const mesh::Mesh m = build_mesh(spec);
  const std::vector<double> f = build_load_vector(spec, m);
  double fy = 0, area = 0;
  for (std::size_t i = 1; i < f.size(); i += 2)
    fy += f[i];
  for (int t = 0; t < m.n_triangles(); ++t)
    area += m.signed_area(t);
  EXPECT_NEAR(fy, -24525 * area * 0.5, 1e-9);
}

TEST(SceneGeometry, DiscAndProbes) {
  const CaseSpec spec = load(R"(case: disc
geometry: {type: disc, center: [0, 0], radius: 0.05}
particles: {distribution: packed, spacing: 0.005}
boundary_conditions:
  - {on: outer, ux: 0, uy: 0}
outputs:
  probes:
    - {name: u_r, on: outer, component: radial, center: [0, 0]}
    - {name: top_uy, on: top, component: uy}
)");
  const mesh::Mesh m = build_mesh(spec);
  std::vector<double> u(2 * m.n_points());
  for (int i = 0; i < m.n_points(); ++i) // a uniform expansion u = 1e-3 x
    u[2 * i] = 1e-3 * m.points[i].x, u[2 * i + 1] = 1e-3 * m.points[i].y;
  const auto q = probe_quantities(spec, m, u);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0].first, "u_r");
  EXPECT_NEAR(q[0].second, 1e-3 * 0.05, 1e-15);
  double top = 0.0; // the particles with the largest y
  const std::vector<int> nodes = select_nodes(m, {"top"}, spec.file, "x");
  for (int n : nodes)
    top += 1e-3 * m.points[n].y / static_cast<double>(nodes.size());
  EXPECT_NEAR(q[1].second, top, 1e-18);
}

// Requirement: bad geometry and unknown names are errors when the case is loaded.
TEST(SceneGeometry, BadGeometryAndNamesAreLoadErrors) {
  expect_case_error([&] { load(replaced(plate, "[0.05, 0.05]", "[0.35, 0.05]")); },
                    "geometry.holes", {"not inside the outer loop"});
  expect_case_error([&] { load(replaced(ring, "to: [0, 0.05]", "to: [0, 0.06]")); },
                    "geometry.outer", {"expected a closed loop"});
  expect_case_error([&] { load(replaced(ring, "on: bore", "on: boer")); }, "loads.0.on",
                    {"boer", "unknown selector", "symmetry-x", "did you mean 'bore'"});
  expect_case_error([&] { load(replaced(ring, "name: bore", "name: top")); }, "geometry",
                    {"built-in selector"});
  expect_case_error(
      [&] {
        load("case: d\ngeometry: {type: disc, center: [0, 0]}\n"
             "boundary_conditions: [{on: outer, ux: 0}]\n");
      },
      "geometry.radius", {"missing required key"});
  expect_case_error([&] { load(replaced(ring, "pressure: 1.0e7", "force: [1, 0]")); }, "loads.0.on",
                    {"expected on: point"});
  expect_case_error(
      [&] { load(replaced(ring, "pressure: 1.0e7", "pressure: 1.0e7, traction: [1, 0]")); },
      "loads.0", {"traction and pressure", "exactly one"});
}

// Requirement: conflicting conditions on one particle are an error naming both; the same value
// twice is fine.
TEST(SceneGeometry, ConflictingConditions) {
  const std::string head = "case: c\ngeometry: {width: 0.1, height: 0.1}\n"
                           "particles: {spacing: 0.02}\nboundary_conditions:\n";
  const CaseSpec same = load(head + "  - {on: bottom, ux: 0, uy: 0}\n  - {on: left, ux: 0}\n");
  const mesh::Mesh m = build_mesh(same);
  EXPECT_NO_THROW(build_constraints(same, m));
  const CaseSpec differ = load(head + "  - {on: left, ux: 0}\n  - {on: left, ux: 0.001}\n");
  expect_case_error([&] { build_constraints(differ, m); }, "boundary_conditions.1",
                    {"ux = 0.001", "conflicts with boundary_conditions.0 (ux = 0)"});
  const CaseSpec corner =
      load(head + "  - {on: bottom, uy: 0}\n  - {on: left, ux: 0}\n  - {on: top, uy: 0.001}\n"
                  "  - {on: right, uy: 0.002}\n");
  expect_case_error(
      [&] { build_constraints(corner, m); }, "boundary_conditions.3",
      {"uy = 0.002", "conflicts with boundary_conditions.2 (uy = 0.001)", "(0.1, 0.1)"});
  const CaseSpec mixed =
      load(head + "  - {on: bottom, uy: 0}\n  - {on: bottom-left, ux: 0}\n  - {on: top, vy: 1}\n"
                  "  - {on: top-left, uy: 0}\nloading: {duration: 1}\n");
  expect_case_error([&] { build_constraints(mixed, m); }, "boundary_conditions.3",
                    {"conflicts with boundary_conditions.2 (vy = 1)"});
}

// Requirement: a static solve of a displacement-controlled scene is an error, not the explicit
// driver in disguise.
TEST(SceneGeometry, StaticWithVelocityIsAnError) {
  expect_case_error(
      [] {
        load("case: v\ngeometry: {width: 0.1, height: 0.1}\nboundary_conditions:\n"
             "  - {on: bottom, uy: 0}\n  - {on: bottom-left, ux: 0}\n  - {on: top, vy: -1}\n"
             "loading: {duration: 1}\nsolver: {method: static}\n");
      },
      "solver.method", {"vx or vy", "valid with vx/vy: auto, explicit"});
}

// Requirement: the number of sweep variants is bounded before any is made, and two axes whose
// keys end alike give distinct ids.
TEST(SceneGeometry, SweepVariantsBoundedAndIdsUnique) {
  const std::string head = "case: w\ngeometry: {width: 0.1, height: 0.1}\nboundary_conditions:\n"
                           "  - {on: bottom, ux: 0, uy: 0}\nloads:\n"
                           "  - {on: top, traction: [0, -1]}\n  - {on: right, traction: [1, 0]}\n";
  std::string many = "[";
  for (int i = 0; i < 200; ++i)
    many += (i ? ", " : "") + std::to_string(1 + i % 5);
  many += "]";
  expect_case_error(
      [&] {
        load(head + "sweeps:\n  - {solver.threads: " + many + ", particles.seed: " + many + "}\n");
      },
      "sweeps", {"40000 variants", "at most 10000"});
  const CaseSpec two = load(head + "sweeps:\n  - {loads.0.traction: [[0, -1], [0, -2]], "
                                   "loads.1.traction: [[1, 0], [2, 0]]}\n");
  const std::vector<Variant> v = expand_sweeps(two);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[1].id, "loads.0.traction=[0, -1],loads.1.traction=[2, 0]");
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_NE(v[i].id, v[j].id);
  const std::vector<Variant> twice = expand_sweeps(
      load(head + "sweeps:\n  - {particles.seed: [1, 2]}\n  - {particles.seed: [2, 3]}\n"));
  ASSERT_EQ(twice.size(), 4u);
  EXPECT_EQ(twice[2].id, "seed=2,sweep=1");
}

// Requirement: a run whose estimated memory exceeds the limit is refused before meshing, naming
// the key, the estimate and the limit.
TEST(SceneGeometry, MemoryLimit) {
  const std::string head = "case: m\ngeometry: {width: 0.1, height: 0.2}\nboundary_conditions:\n"
                           "  - {on: bottom, ux: 0, uy: 0}\n";
  expect_case_error(
      [&] { build_mesh(load(head + "particles: {spacing: 3.0e-5}\n")); }, "particles.spacing",
      {"3.0e-05", "particles", "GB of memory", "solver.memory_limit", "half the physical memory"});
  expect_case_error(
      [&] {
        build_mesh(load(head + "particles: {spacing: 0.001}\nsolver: {memory_limit: 1e6}\n"));
      },
      "particles.spacing", {"above solver.memory_limit = 0.001 GB"});
  EXPECT_NO_THROW(build_mesh(load(head + "particles: {spacing: 0.01}\n")));
}

} // namespace
} // namespace psm::cases

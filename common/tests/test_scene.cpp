// From a case to the discretised scene: selectors, constraints, the rigid-mode check, loads.
#include "common/cases/scene.h"
#include "common/measure/apparent_moduli.h"

#include <cmath>

#include <gtest/gtest.h>

namespace psm::cases {
namespace {

const Registries kRegistries{{"exact", "paper", "paper-fit8"},
                             {"auto", "element", "springs", "cst"}};

CaseSpec five_distributions(std::vector<Override> overrides = {}) {
  return load_case(std::string(PSM_CASES_DIR) + "/five-distributions.yaml", overrides, kRegistries);
}

// Requirement: boundary conditions that leave a rigid-body mode shall be rejected naming the key
// and the free mode.
TEST(Scene, RigidModesAreDetected) {
  CaseSpec spec = five_distributions();
  const mesh::Mesh m = build_mesh(spec);
  EXPECT_NO_THROW(check_rigid_modes(spec, m, build_constraints(spec, m)));

  spec.boundary_conditions.resize(1); // bottom uy only: x translation free
  try {
    check_rigid_modes(spec, m, build_constraints(spec, m));
    FAIL() << "rigid mode not detected";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "boundary_conditions");
    EXPECT_NE(std::string(e.what()).find("translation in x"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("five-distributions.yaml"), std::string::npos);
  }
  // A single fully fixed corner leaves the rotation free.
  spec.boundary_conditions = {BoundaryCondition{{"bottom-left"}, true, true, 0.0, 0.0}};
  try {
    check_rigid_modes(spec, m, build_constraints(spec, m));
    FAIL() << "rotation not detected";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("rotation"), std::string::npos) << e.what();
  }
}

// Requirement: a uniform traction shall become consistent nodal forces whose sum is traction x
// length x thickness (1 MPa on the 0.1 m top edge: 1e5 N per metre of thickness).
TEST(Scene, TractionBecomesConsistentNodalForces) {
  for (const char* d : {"hex", "packed", "mesh"}) {
    const CaseSpec spec = five_distributions({{"particles.distribution", d}});
    const mesh::Mesh m = build_mesh(spec);
    const std::vector<double> f = build_load_vector(spec, m);
    double fx = 0, fy = 0;
    for (size_t i = 0; i < f.size(); i += 2)
      fx += f[i], fy += f[i + 1];
    EXPECT_NEAR(fx, 0.0, 1e-9);
    EXPECT_NEAR(fy, -1e6 * 0.1, 1e-6) << d;
  }
}

// Requirement: selectors pick the sides of the bounding box; a selector that picks no edge for a
// traction is an error naming the load.
TEST(Scene, SelectorsPickSidesAndCorners) {
  const CaseSpec spec = five_distributions();
  const mesh::Mesh m = build_mesh(spec);
  for (int n : select_nodes(m, {"top"}, spec.file, "x"))
    EXPECT_NEAR(m.points[n].y, 0.2, 1e-12);
  const std::vector<int> corner = select_nodes(m, {"bottom-left"}, spec.file, "x");
  ASSERT_EQ(corner.size(), 1u);
  EXPECT_NEAR(m.points[corner[0]].x, 0.0, 1e-12);
  EXPECT_NEAR(m.points[corner[0]].y, 0.0, 1e-12);
  try {
    select_edges(m, {"bottom-left"}, spec.file, "loads.0");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "loads.0.on");
  }
  const model::Constraints c = build_constraints(spec, m);
  EXPECT_TRUE(std::is_sorted(c.dofs.begin(), c.dofs.end()));
  EXPECT_EQ(c.dofs.size(), select_nodes(m, {"bottom"}, spec.file, "x").size() + 1);
}

} // namespace
} // namespace psm::cases

namespace psm::cases {
namespace {

CaseSpec contrast(std::vector<Override> overrides = {}) {
  return load_case(std::string(PSM_CASES_DIR) + "/hard-stiffness-contrast.yaml", overrides,
                   kRegistries);
}

// Requirement: the triangles whose centroid is inside an inclusion shall be its region (1), the
// others the matrix (0); the inclusion's area fraction is near pi r^2 / (W H).
TEST(Scene, InclusionRegionsByCentroid) {
  const CaseSpec spec = contrast();
  const mesh::Mesh m = build_mesh(spec);
  double area = 0.0, inside = 0.0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const mesh::Point &p = m.points[tri[0]], &q = m.points[tri[1]], &r = m.points[tri[2]];
    const double cx = (p.x + q.x + r.x) / 3, cy = (p.y + q.y + r.y) / 3;
    const double a = 0.5 * std::abs((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y));
    const bool in = std::hypot(cx - 0.05, cy - 0.1) < 0.025;
    EXPECT_EQ(m.region[t], in ? 1 : 0) << "triangle " << t;
    area += a;
    inside += in ? a : 0.0;
  }
  EXPECT_NEAR(inside / area, M_PI * 0.025 * 0.025 / 0.02, 0.01); // staircase of h = 5 mm
  // The Reuss bound of the measurement uses the same area fraction.
  std::vector<double> u(2 * m.n_points(), 0.0);
  for (int i = 0; i < m.n_points(); ++i)
    u[2 * i + 1] = -1e-6 * m.points[i].y / 0.2;
  const measure::ApparentModuli a = measure::apparent_moduli(spec, m, u);
  EXPECT_NEAR(a.inclusion_area_fraction, inside / area, 1e-12);
  const double e2m = 38e9 / (1 - 0.23 * 0.23), e2i = 1000 * e2m;
  EXPECT_NEAR(a.e2_reuss,
              1.0 / ((1 - a.inclusion_area_fraction) / e2m + a.inclusion_area_fraction / e2i),
              1e-9 * e2m);
}

// Requirement: an inclusion that holds no triangle shall be an error naming its radius.
TEST(Scene, InclusionOutsideTheDomainIsAnError) {
  const CaseSpec spec = contrast({{"inclusions.0.center", "[1.0, 1.0]"}});
  try {
    build_mesh(spec);
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "inclusions.0.radius");
    EXPECT_NE(std::string(e.what()).find("no triangle"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace psm::cases

// The FEM at fem.degree 2 (FE_SimplexP<2>(2)): a quadratic field reproduced to round-off (P1 is
// not), the loads integrated with the element's shape functions, and degree 3 refused where the
// installed deal.II cannot build it.
#include "common/case/case_spec.h"
#include "reference_fem/src/fem_problem.h"

#include <deal.II/base/config.h>
#include <gtest/gtest.h>
#include <string>

namespace psm::fem {
namespace {

// A 1 m square of rock-38 in plane strain, the quadratic field u = A (x^2 + x y, y^2): its
// strain A (2x + y, 2y, x), its stress D eps (linear), its body force -div sigma
// = -A (2 (lam + 2 mu), 3 lam + 5 mu) (uniform); the displacements on the left and bottom
// sides, the tractions of the stress on the right and top ones. The run checks the closed form
// (D eps, equilibrium, the prescribed values) before it measures against it.
const std::string kQuadratic = R"yaml(case: quadratic
geometry: {width: 1.0, height: 1.0}
particles: {distribution: mesh, spacing: 0.25}
material: {plane_state: plane-strain}
constants:
  A: 1.0e-4
  lam: "E * nu / ((1 + nu) * (1 - 2 * nu))"
  mu: "E / (2 * (1 + nu))"
exact:
  ux: &ux "A * (x^2 + x * y)"
  uy: &uy "A * y^2"
  sxx: &sxx "(lam + 2 * mu) * A * (2 * x + y) + lam * 2 * A * y"
  syy: &syy "lam * A * (2 * x + y) + (lam + 2 * mu) * 2 * A * y"
  sxy: &sxy "mu * A * x"
  stress_point: [0.5, 0.5]
  stress_component: sxx
boundary_conditions:
  - {on: left, ux: *ux, uy: *uy}
  - {on: bottom, ux: *ux, uy: *uy}
loads:
  - {on: right, traction: [*sxx, *sxy]}
  - {on: top, traction: [*sxy, *syy]}
  - {body_force: ["-2 * A * (lam + 2 * mu)", "-A * (3 * lam + 5 * mu)"]}
)yaml";

Summary run(const std::vector<cases::Override>& o) {
  FemProblem p(cases::load_case_from_string(kQuadratic, "quadratic.yaml", o, {}));
  p.run();
  return p.summary();
}

// Requirement: P2 shall reproduce a quadratic displacement field to round-off in both norms and
// at the stated point (the loads, the prescribed edge values and the norms all of degree 2),
// where P1 on the same triangles has a visible error.
TEST(FemHighOrder, P2ReproducesAQuadraticField) {
  const Summary p2 = run({{"fem.degree", "2"}});
  EXPECT_LT(p2.number("l2_error_relative"), 1e-10);
  EXPECT_LT(p2.number("energy_error_relative"), 1e-9);
  EXPECT_LT(p2.number("point_stress_error"), 1e-9);
  EXPECT_LT(p2.number("static_relative_residual"), 1e-10);
  EXPECT_EQ(std::get<std::string>(*p2.find("element")), "FE_SimplexP<2>(2)^2, QGaussSimplex<2>(3)");
  const Summary p1 = run({});
  EXPECT_GT(p1.number("l2_error_relative"), 1e-3);
  EXPECT_GT(p1.number("energy_error_relative"), 1e-2);
  // the same particles: P2 has the vertices' and the edges' dofs
  EXPECT_EQ(p1.number("n_particles"), p2.number("n_particles"));
  EXPECT_GT(p2.number("n_dofs"), 3 * p1.number("n_dofs"));
}

// Requirement: a degree the installed deal.II cannot build shall be refused naming fem.degree,
// not crash (9.4.1's FE_SimplexP<2>(3) dies in its constructor).
TEST(FemHighOrder, DegreeThreeNeedsDealII95) {
#if DEAL_II_VERSION_GTE(9, 5, 0)
  GTEST_SKIP() << "deal.II " DEAL_II_PACKAGE_VERSION " builds FE_SimplexP<2>(3)";
#else
  try {
    run({{"fem.degree", "3"}});
    ADD_FAILURE() << "no error";
  } catch (const cases::CaseError& e) {
    EXPECT_EQ(e.key(), "fem.degree") << e.what();
    EXPECT_NE(std::string(e.what()).find("degrees 1 and 2"), std::string::npos) << e.what();
  }
#endif
}

} // namespace
} // namespace psm::fem

// The FEM at fem.degree 2 (deal.II's FE_SimplexP<2>(2)) and 3 (our own Lagrange triangle): a
// quadratic field reproduced to round-off by P2 (P1 is not), a cubic one by P3 (P2 is not), our
// own P2 equal to deal.II's, and the reactions of the supports at degree 2 and 3.
#include "common/cases/case_spec.h"
#include "reference_fem/src/fem_problem.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace psm::reference_fem {
namespace {

// A 1 m square of rock-38 in plane strain under a polynomial field u(x, y) with its stress
// sigma = D eps(u) and body force b = -div sigma given: the displacements on the left and bottom
// sides, the tractions of the stress on the right and top ones. The run checks the closed form
// (D eps, equilibrium, the prescribed values) before it measures against it.
struct Field {
  std::string ux, uy, sxx, syy, sxy, bx, by;
};
std::string square_case(const Field& f) {
  return R"yaml(case: polynomial
geometry: {width: 1.0, height: 1.0}
particles: {distribution: mesh, spacing: 0.25}
material: {plane_state: plane-strain}
constants:
  A: 1.0e-4
  lam: "E * nu / ((1 + nu) * (1 - 2 * nu))"
  mu: "E / (2 * (1 + nu))"
exact:
  ux: &ux ")yaml" +
         f.ux + "\"\n  uy: &uy \"" + f.uy + "\"\n  sxx: &sxx \"" + f.sxx + "\"\n  syy: &syy \"" +
         f.syy + "\"\n  sxy: &sxy \"" + f.sxy + R"yaml("
  stress_point: [0.5, 0.5]
  stress_component: sxx
boundary_conditions:
  - {on: left, ux: *ux, uy: *uy}
  - {on: bottom, ux: *ux, uy: *uy}
loads:
  - {on: right, traction: [*sxx, *sxy]}
  - {on: top, traction: [*sxy, *syy]}
  - {body_force: [")yaml" +
         f.bx + "\", \"" + f.by + "\"]}\n";
}

// The quadratic field u = A (x^2 + x y, y^2): strain A (2x + y, 2y, x), stress linear, body
// force -A (2 (lam + 2 mu), 3 lam + 5 mu) (uniform).
const Field kQuadratic = {"A * (x^2 + x * y)",
                          "A * y^2",
                          "(lam + 2 * mu) * A * (2 * x + y) + lam * 2 * A * y",
                          "lam * A * (2 * x + y) + (lam + 2 * mu) * 2 * A * y",
                          "mu * A * x",
                          "-2 * A * (lam + 2 * mu)",
                          "-A * (3 * lam + 5 * mu)"};

// The cubic field u = A (x^3 + x^2 y, x y^2 - y^3): strain A (3x^2 + 2xy, 2xy - 3y^2, x^2 + y^2),
// stress quadratic, body force linear:
//   b_x = -2 A ((3 lam + 6 mu) x + (2 lam + 3 mu) y), b_y = -2 A ((2 lam + 3 mu) x - (3 lam + 6 mu)
//   y).
const Field kCubic = {"A * (x^3 + x^2 * y)",
                      "A * (x * y^2 - y^3)",
                      "A * ((lam + 2 * mu) * (3 * x^2 + 2 * x * y) + lam * (2 * x * y - 3 * y^2))",
                      "A * (lam * (3 * x^2 + 2 * x * y) + (lam + 2 * mu) * (2 * x * y - 3 * y^2))",
                      "mu * A * (x^2 + y^2)",
                      "-2 * A * ((3 * lam + 6 * mu) * x + (2 * lam + 3 * mu) * y)",
                      "-2 * A * ((2 * lam + 3 * mu) * x - (3 * lam + 6 * mu) * y)"};

io::Summary run(const Field& field, const std::vector<cases::Override>& o) {
  FemProblem p(cases::load_case_from_string(square_case(field), "polynomial.yaml", o, {}));
  p.run();
  return p.summary();
}

// Requirement: P2 shall reproduce a quadratic displacement field to round-off in both norms and
// at the stated point (the loads, the prescribed edge values and the norms all of degree 2),
// where P1 on the same triangles has a visible error.
TEST(FemHighOrder, P2ReproducesAQuadraticField) {
  const io::Summary p2 = run(kQuadratic, {{"fem.degree", "2"}});
  EXPECT_LT(p2.number("l2_error_relative"), 1e-10);
  EXPECT_LT(p2.number("energy_error_relative"), 1e-9);
  EXPECT_LT(p2.number("point_stress_error"), 1e-9);
  EXPECT_LT(p2.number("static_relative_residual"), 1e-10);
  EXPECT_EQ(std::get<std::string>(*p2.find("element")), "FE_SimplexP<2>(2)^2, QGaussSimplex<2>(3)");
  const io::Summary p1 = run(kQuadratic, {});
  EXPECT_GT(p1.number("l2_error_relative"), 1e-3);
  EXPECT_GT(p1.number("energy_error_relative"), 1e-2);
  // the same particles: P2 has the vertices' and the edges' dofs
  EXPECT_EQ(p1.number("n_particles"), p2.number("n_particles"));
  EXPECT_GT(p2.number("n_dofs"), 3 * p1.number("n_dofs"));
}

// Requirement: P3 (our own element) shall reproduce a cubic displacement field to round-off in
// both norms and at the stated point, where P2 on the same triangles has a visible error.
TEST(FemHighOrder, P3ReproducesACubicField) {
  const io::Summary p3 = run(kCubic, {{"fem.degree", "3"}});
  EXPECT_LT(p3.number("l2_error_relative"), 1e-10);
  EXPECT_LT(p3.number("energy_error_relative"), 1e-9);
  EXPECT_LT(p3.number("point_stress_error"), 1e-9);
  EXPECT_LT(p3.number("static_relative_residual"), 1e-10);
  EXPECT_EQ(std::get<std::string>(*p3.find("element")),
            "Lagrange P3^2 (lagrange_triangle.h), Dunavant degree 6");
  const io::Summary p2 = run(kCubic, {{"fem.degree", "2"}});
  EXPECT_GT(p2.number("l2_error_relative"), 1e-5);
  EXPECT_GT(p2.number("energy_error_relative"), 1e-4);
  // vertices, two nodes per edge and one per triangle: n_dofs = 2 (V + 2 E + T)
  const double v = p3.number("n_particles"), t = p3.number("n_triangles");
  EXPECT_EQ(p3.number("n_dofs"), 2 * (v + 2 * (v + t - 1) + t)); // Euler: E = V + T - 1
}

// Requirement: our own P2 (the element of fem.degree 3 at degree 2) shall give deal.II's
// FE_SimplexP<2>(2) solution on a smooth field it does not reproduce: the particles'
// displacements to 1e-10 relative, the same dofs and the same error norms.
TEST(FemHighOrder, OwnP2EqualsDealIIP2) {
  const std::vector<cases::Override> o = {{"sweeps", "[]"},
                                          {"particles.distribution", "jitter"},
                                          {"particles.spacing", "0.1"},
                                          {"fem.degree", "2"}};
  const cases::CaseSpec spec = cases::load_case(PSM_CASES_DIR "/manufactured-square.yaml", o, {});
  FemProblem dealii_p2(spec);
  dealii_p2.run();
  FemProblem own_p2(spec);
  own_p2.use_own_element();
  own_p2.run();
  EXPECT_EQ(std::get<std::string>(*own_p2.summary().find("element")),
            "Lagrange P2^2 (lagrange_triangle.h), Dunavant degree 6");
  EXPECT_EQ(own_p2.summary().number("n_dofs"), dealii_p2.summary().number("n_dofs"));
  const std::vector<double>& a = dealii_p2.displacement();
  const std::vector<double>& b = own_p2.displacement();
  ASSERT_EQ(a.size(), b.size());
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff += (a[i] - b[i]) * (a[i] - b[i]), norm += a[i] * a[i];
  EXPECT_LT(std::sqrt(diff / norm), 1e-10);
  for (const char* key : {"l2_error", "energy_error", "point_stress_error"})
    EXPECT_NEAR(own_p2.summary().number(key), dealii_p2.summary().number(key),
                1e-8 * dealii_p2.summary().number(key))
        << key;
  EXPECT_GT(dealii_p2.summary().number("energy_error_relative"), 1e-4); // not reproduced
}

// A 2 m x 1 m plate, left side held in x, its bottom-left corner in y, the uniform tension
// sigma = 1 MPa on the right side and the weight b = 2e4 N/m^3 downwards.
const std::string kPlate = R"yaml(case: plate
geometry: {width: 2.0, height: 1.0, thickness: 0.5}
particles: {distribution: jitter, spacing: 0.25}
boundary_conditions:
  - {on: left, ux: 0}
  - {on: bottom-left, uy: 0}
loads:
  - {on: right, traction: [1.0e6, 0]}
  - {body_force: [0, -2.0e4]}
)yaml";

// The same plate held on its whole left side and pulled by 0.1 mm on its right one, under its
// weight: no reaction is known alone in x, but those of the two sides cancel.
const std::string kPulledPlate = R"yaml(case: pulled-plate
geometry: {width: 2.0, height: 1.0, thickness: 0.5}
particles: {distribution: jitter, spacing: 0.25}
boundary_conditions:
  - {on: left, ux: 0, uy: 0}
  - {on: right, ux: 1.0e-4}
loads:
  - {body_force: [0, -2.0e4]}
)yaml";

// Requirement: at degree 2 and 3 (deal.II's P2, our own P2 and P3) the reactions shall be the
// sum of K u - f over every dof a condition prescribes, the edge nodes' included: under uniform
// tension the left side's -sigma H t to 1e-10 relative and the corner's the whole weight
// b W H t; and the reactions plus the applied loads sum to zero where no single reaction is
// known (the pulled plate: left and right in x cancel, the left side carries the weight).
TEST(FemHighOrder, ReactionsAtDegreeTwoAndThree) {
  const double sigma = 1e6, h = 1.0, w = 2.0, t = 0.5, weight = 2e4 * w * h * t;
  for (const auto& [degree, own] : {std::pair{2, false}, std::pair{2, true}, std::pair{3, false}}) {
    const std::string at = "degree " + std::to_string(degree) + (own ? " (own)" : "");
    const std::vector<cases::Override> o = {{"fem.degree", std::to_string(degree)}};
    FemProblem p(cases::load_case_from_string(kPlate, "plate.yaml", o, {}));
    if (own) p.use_own_element();
    p.run();
    const io::Summary& s = p.summary();
    EXPECT_NEAR(s.number("reaction_left_x"), -sigma * h * t, 1e-10 * sigma * h * t) << at;
    EXPECT_NEAR(s.number("reaction_bottom-left_y"), weight, 1e-10 * weight) << at;
    EXPECT_FALSE(s.find("reaction_left_y")) << "the left side holds x only";

    FemProblem q(cases::load_case_from_string(kPulledPlate, "pulled-plate.yaml", o, {}));
    if (own) q.use_own_element();
    q.run();
    const io::Summary& r = q.summary();
    const double left = r.number("reaction_left_x"), right = r.number("reaction_right_x");
    EXPECT_LT(left, -1e5) << at; // it pulls: E A delta / W is 4.75e5 N without Poisson
    EXPECT_NEAR(left + right, 0.0, 1e-10 * right) << at;
    EXPECT_NEAR(r.number("reaction_left_y"), weight, 1e-10 * weight) << at;
  }
}

} // namespace
} // namespace psm::reference_fem

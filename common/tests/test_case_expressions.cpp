// Expressions in a case (constants, tractions, pressures, body forces, prescribed displacements,
// the exact solution): loading, the messages of a bad one, the nodal forces they give, and the
// checks that an exact solution belongs to its scene.
#include "common/cases/exact.h"
#include "common/cases/scene.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace psm::cases {
namespace {

const Registries kRegistries{{"exact", "paper", "paper-fit8"},
                             {"auto", "element", "springs", "cst"}};
const std::string kFile = "cases/e.yaml";

// A 0.2 m x 0.1 m plate, left side fixed in x, bottom-left corner in y.
const std::string kBase = R"(case: e
geometry: {width: 0.2, height: 0.1}
particles: {distribution: hex, spacing: 0.02}
material: {plane_state: plane-stress}
boundary_conditions:
  - {on: left, ux: 0}
  - {on: bottom-left, uy: 0}
)";

CaseSpec load(const std::string& extra, const std::vector<Override>& overrides = {}) {
  return load_case_from_string(kBase + extra, kFile, overrides, kRegistries);
}

CaseError error_of(const std::string& extra, const std::vector<Override>& overrides = {}) {
  try {
    load(extra, overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << extra;
  return CaseError("", "", "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Requirement: constants shall resolve in order, from numbers and expressions of E, nu and the
// constants before them, and be usable in the loads.
TEST(CaseExpressions, ConstantsResolveInOrder) {
  const CaseSpec s = load("constants: {p: 2.0e6, q: \"2 * p\", G: \"E / (2 * (1 + nu))\"}\n"
                          "loads: [{on: right, traction: [q, \"p * y\"]}]\n");
  ASSERT_EQ(s.constants.size(), 3u);
  EXPECT_EQ(s.constants[1].first, "q");
  EXPECT_EQ(s.constants[1].second, 4.0e6);
  EXPECT_DOUBLE_EQ(s.constants[2].second, 38e9 / 2.46);
  EXPECT_EQ(s.loads[0].expression_x, "q");
  EXPECT_EQ(s.loads[0].expression_y, "p * y");
  // the effective parameters load again to the same case, expressions quoted
  EXPECT_EQ(load_case_from_string(s.effective_yaml, kFile, {}, kRegistries), s);
  EXPECT_TRUE(contains(s.effective_yaml, "\"p * y\"")) << s.effective_yaml;
  // an override of a constant is checked and used
  const CaseSpec t = load("constants: {p: 2.0e6, q: \"2 * p\"}\n", {{"constants.p", "1"}});
  EXPECT_EQ(t.constants[1].second, 2.0);
}

// Requirement: a bad expression shall be an error naming the file, the dotted key, the
// expression and the parser's message (an unknown variable, a syntax error), and a constant's
// bad name or a later constant used early shall say so.
TEST(CaseExpressions, BadExpressionsNameTheKey) {
  CaseError e = error_of("loads: [{on: right, traction: [0, \"1e6 * z\"]}]\n");
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.key(), "loads.0.traction.1");
  EXPECT_EQ(e.value(), "1e6 * z");
  EXPECT_TRUE(contains(e.problem(), "unknown name 'z'")) << e.what();
  EXPECT_TRUE(contains(e.problem(), "variables: x, y")) << e.what();

  e = error_of("loads: [{on: right, traction: [\"(x\", 0]}]\n");
  EXPECT_EQ(e.key(), "loads.0.traction.0");
  EXPECT_TRUE(contains(e.problem(), "bad expression: ")) << e.what();
  EXPECT_TRUE(contains(e.problem(), "parenthesis")) << e.what();

  e = error_of("constants: {a: \"2 * b\", b: 1}\n");
  EXPECT_EQ(e.key(), "constants.a");
  EXPECT_TRUE(contains(e.problem(), "unknown name 'b'")) << e.what();
  EXPECT_TRUE(contains(e.problem(), "the constants before it")) << e.what();

  e = error_of("constants: {x: 1}\n");
  EXPECT_EQ(e.key(), "constants.x");
  EXPECT_TRUE(contains(e.problem(), "reserved")) << e.what();
  EXPECT_EQ(error_of("constants: {2a: 1}\n").key(), "constants.2a");
  EXPECT_EQ(error_of("constants: {a: \"1 / 0\"}\n").key(), "constants.a"); // not finite

  // a constant is not a function of x
  e = error_of("constants: {a: \"x + 1\"}\n");
  EXPECT_TRUE(contains(e.problem(), "unknown name 'x'")) << e.what();

  // an override that makes it bad is named as the override
  e = error_of("loads: [{on: right, traction: [0, 1]}]\n", {{"loads.0.traction", "[0, \"y +\"]"}});
  EXPECT_TRUE(contains(e.file(), "--set loads.0.traction")) << e.what();
  EXPECT_EQ(e.key(), "loads.0.traction.1");

  // prescribed displacements and the exact solution are checked the same way
  EXPECT_EQ(error_of("loads: []\n", {{"boundary_conditions.0.ux", "\"1e-3 * q\""}}).key(),
            "boundary_conditions.0.ux");
  // numbers keep their ranges
  EXPECT_TRUE(
      contains(error_of("loads: [{on: right, traction: [0, 1e16]}]\n").problem(), "out of range"));
}

// Requirement: an exact solution shall give all of ux, uy, sxx, syy, sxy, and be refused for a
// failure scene; its stress point needs it.
TEST(CaseExpressions, ExactSectionIsComplete) {
  CaseError e = error_of("exact: {ux: \"x\", uy: 0, sxx: 0, syy: 0}\n");
  EXPECT_EQ(e.key(), "exact.sxy");
  EXPECT_TRUE(contains(e.problem(), "ux, uy, sxx, syy and sxy")) << e.what();
  EXPECT_EQ(error_of("exact: {stress_point: [0, 0]}\n").key(), "exact.stress_point");
  EXPECT_EQ(error_of("exact: {ux: 0, uy: 0, sxx: \"E * w\", syy: 0, sxy: 0}\n").key(), "exact.sxx");
  const CaseSpec s = load("exact: {ux: \"1e-3 * x\", uy: 0, sxx: 1, syy: 0, sxy: 0}\n");
  EXPECT_TRUE(s.exact.given());
  EXPECT_EQ(s.exact.ux, "1e-3 * x");
  EXPECT_EQ(s.exact.sxx, "1");
  EXPECT_FALSE(s.exact.has_stress_point);
}

// Requirement: a traction linear in y on a side shall give nodal forces whose resultant and
// moment are those of the traction (int t ds and int t y ds, exact for the Gauss rule), and an
// expression without x, y the same forces, to the bit, as its number.
TEST(CaseExpressions, VaryingTractionGivesConsistentForces) {
  const CaseSpec s = load("loads: [{on: right, traction: [\"1e6 * (1 + 10 * y)\", 0]}]\n");
  const mesh::Mesh m = build_mesh(s);
  const std::vector<double> f = build_load_vector(s, m);
  double fx = 0.0, moment = 0.0;
  for (int i = 0; i < m.n_points(); ++i)
    fx += f[2 * i], moment += f[2 * i] * m.points[i].y;
  // int_0^0.1 1e6 (1 + 10 y) dy = 1e6 (0.1 + 0.05) = 1.5e5; int y t = 1e6 (0.005 + 10 / 3e3)
  EXPECT_NEAR(fx, 1.5e5, 1e-6);
  EXPECT_NEAR(moment, 1e6 * (0.005 + 10.0 / 3000.0), 1e-7);

  const CaseSpec number = load("loads: [{on: right, traction: [2.0e6, 0]}]\n");
  const CaseSpec text =
      load("constants: {p: 1.0e6}\nloads: [{on: right, traction: [\"2 * p\", 0]}]\n");
  EXPECT_EQ(build_load_vector(number, m), build_load_vector(text, m));
}

// Requirement: a body force given as an expression shall sum to its integral over the mesh (a
// polynomial of degree 2: exact for the degree-6 rule), and a pressure expression shall push
// along the inward normal.
TEST(CaseExpressions, VaryingBodyForceAndPressure) {
  const CaseSpec s = load("loads: [{body_force: [\"1e6 * x * y\", \"-2e6 * x^2\"]}]\n");
  const mesh::Mesh m = build_mesh(s);
  const std::vector<double> f = build_load_vector(s, m);
  double fx = 0.0, fy = 0.0;
  for (std::size_t i = 0; i < f.size(); i += 2)
    fx += f[i], fy += f[i + 1];
  // int x y = (0.2^2 / 2)(0.1^2 / 2) = 1e-4; int x^2 = (0.2^3 / 3)(0.1)
  EXPECT_NEAR(fx, 1e6 * 1e-4, 1e-8);
  EXPECT_NEAR(fy, -2e6 * 0.008 / 3.0 * 0.1, 1e-8);

  const CaseSpec p = load("loads: [{on: right, pressure: \"1e6 * y\"}]\n");
  const std::vector<double> g = build_load_vector(p, m);
  double gx = 0.0, gy = 0.0;
  for (std::size_t i = 0; i < g.size(); i += 2)
    gx += g[i], gy += g[i + 1];
  EXPECT_NEAR(gx, -1e6 * 0.005, 1e-8); // pushes on the right side: -x
  EXPECT_NEAR(gy, 0.0, 1e-8);
}

// Requirement: the load samples (for elements of any order) integrated against the P1 hat
// functions shall give build_load_vector's nodal forces: varying and uniform tractions, a
// pressure, a body force and a point force; each sample inside (or on) its triangle.
TEST(CaseExpressions, LoadSamplesGiveTheP1NodalForces) {
  const CaseSpec s = load("loads:\n"
                          "  - {on: right, traction: [\"1e6 * (1 + 10 * y^2)\", 2.0e5]}\n"
                          "  - {on: top, pressure: \"3e5 * x\"}\n"
                          "  - {body_force: [\"1e6 * x * y\", -2.0e4]}\n"
                          "  - {on: point, point: [0.1, 0.05], force: [10, -20]}\n");
  const mesh::Mesh m = build_mesh(s);
  const std::vector<double> f = build_load_vector(s, m);
  std::vector<double> g(f.size(), 0.0);
  for (const model::LoadSample& p : load_samples(s, m, 5, 6)) {
    ASSERT_GE(p.triangle, 0);
    const std::array<int, 3>& n = m.triangles[p.triangle];
    const mesh::Point &a = m.points[n[0]], &b = m.points[n[1]], &c = m.points[n[2]];
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
    const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
    const std::array<double, 3> l = {1.0 - l1 - l2, l1, l2};
    for (int i = 0; i < 3; ++i) {
      EXPECT_GT(l[i], -1e-12);
      g[2 * n[i]] += l[i] * p.fx, g[2 * n[i] + 1] += l[i] * p.fy;
    }
  }
  double scale = 0.0;
  for (double v : f)
    scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_NEAR(g[i], f[i], 1e-12 * scale) << i;
}

// Requirement: a prescribed displacement given as an expression shall take its value at each
// particle it acts on.
TEST(CaseExpressions, PrescribedDisplacementExpression) {
  const CaseSpec s = load("loads: []\n", {{"boundary_conditions.0.ux", "\"1e-3 * y\""}});
  const mesh::Mesh m = build_mesh(s);
  const model::Constraints c = build_constraints(s, m);
  int n_left = 0;
  for (std::size_t k = 0; k < c.dofs.size(); ++k)
    if (c.dofs[k] % 2 == 0) {
      EXPECT_DOUBLE_EQ(c.values[k], 1e-3 * m.points[c.dofs[k] / 2].y);
      ++n_left;
    }
  EXPECT_GT(n_left, 3);
}

// Requirement: fem.degree shall be 1 to 3, and 2 or 3 only for an elastic scene without a
// force-displacement curve, each refusal naming fem.degree.
TEST(CaseExpressions, FemDegreeIsForElasticScenes) {
  EXPECT_EQ(load("loads: []\n", {{"fem.degree", "2"}}).fem.degree, 2);
  EXPECT_EQ(load("loads: []\n").fem.degree, 1);
  CaseError e = error_of("loads: []\n", {{"fem.degree", "4"}});
  EXPECT_EQ(e.key(), "fem.degree");
  EXPECT_TRUE(contains(e.problem(), "out of range")) << e.what();
  e = error_of("loads: [{on: right, traction: [1.0e6, 0]}]\noutputs: {curve: right}\n",
               {{"fem.degree", "2"}});
  EXPECT_EQ(e.key(), "fem.degree");
  EXPECT_TRUE(contains(e.problem(), "outputs.curve")) << e.what();
  e = error_of("loads: [{on: right, traction: [1.0e6, 0]}]\nmodel: {features: failure}\n",
               {{"fem.degree", "2"}});
  EXPECT_EQ(e.key(), "fem.degree");
  EXPECT_TRUE(contains(e.problem(), "elastic scenes")) << e.what();
}

// A uniform tension s_xx = 1 MPa: its exact solution, and three wrong ones.
const std::string kTension = R"(loads: [{on: right, traction: [1.0e6, 0]}]
constants: {s: 1.0e6}
exact:
  ux: "s / E * x"
  uy: "-nu * s / E * y"
  sxx: s
  syy: 0
  sxy: 0
  stress_point: [0.1, 0.05]
)";

// Requirement: the norms of a field the elements hold exactly shall be round-off, the same
// through the case as through common/norms, with the point stress at the nearest particle.
TEST(CaseExpressions, NormQuantitiesOfAnExactField) {
  const CaseSpec s = load(kTension);
  const mesh::Mesh m = build_mesh(s);
  std::vector<double> u;
  for (const mesh::Point& p : m.points)
    u.push_back(1e6 / 38e9 * p.x), u.push_back(-0.23 * 1e6 / 38e9 * p.y);
  const auto q = norm_quantities(s, m, u);
  std::map<std::string, double> v(q.begin(), q.end());
  EXPECT_LT(v.at("l2_error_relative"), 1e-14);
  EXPECT_LT(v.at("energy_error_relative"), 1e-12);
  EXPECT_LT(v.at("point_stress_error"), 1e-10);
  EXPECT_DOUBLE_EQ(v.at("point_stress_exact"), 1e6);
  EXPECT_LE(v.at("point_stress_distance"), 0.02);
  EXPECT_EQ(q.size(), 8u);
}

// Requirement: an exact solution that is not the scene's shall be refused before anything is
// measured against it, naming the key: a stress that is not D eps(u), a stress out of
// equilibrium with the body force, a displacement that is not the prescribed one.
TEST(CaseExpressions, ExactSolutionMustBeTheScenes) {
  const auto refused = [](const std::string& text, const std::string& key,
                          const std::string& words) {
    const CaseSpec s = load(text);
    const mesh::Mesh m = build_mesh(s);
    try {
      check_exact_solution(s, m);
      ADD_FAILURE() << "accepted: " << key;
    } catch (const CaseError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_TRUE(contains(e.problem(), words)) << e.what();
    }
  };
  EXPECT_NO_THROW(check_exact_solution(load(kTension), build_mesh(load(kTension))));
  std::string wrong = kTension;
  wrong.replace(wrong.find("-nu * s"), 7, "-0.3 * s"); // not plane stress with nu = 0.23
  refused(wrong, "exact.sxx", "is not D eps");         // s_xx is the first it meets
  // u = (s x^2 / E, 0) with its stress D eps(u) = s / (1 - nu^2) (2 x, 2 nu x, 0): a consistent
  // pair, but div s = (2 s / (1 - nu^2), 0) and the scene has no body force to balance it
  wrong = kTension;
  wrong.replace(wrong.find("ux: \"s / E * x\""), 15, "ux: \"s / E * x^2\"");
  wrong.replace(wrong.find("uy: \"-nu * s / E * y\""), 21, "uy: 0");
  wrong.replace(wrong.find("sxx: s"), 6, "sxx: \"2 * s / (1 - nu^2) * x\"");
  wrong.replace(wrong.find("syy: 0"), 6, "syy: \"2 * nu * s / (1 - nu^2) * x\"");
  refused(wrong, "exact", "not in equilibrium");
  // a rigid shift of u: the left side's ux = 0 is no longer the exact solution's
  wrong = kTension;
  wrong.replace(wrong.find("ux: \"s / E * x\""), 15, "ux: \"s / E * x + 1e-6\"");
  refused(wrong, "exact.ux", "differs from the prescribed displacement");
}

} // namespace
} // namespace psm::cases

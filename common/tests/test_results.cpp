// The results both solvers write (common/cases/results.h): stresses of a triangle under a
// uniform strain checked by hand, principal values, particle means, reactions of a scene.
#include "common/cases/results.h"
#include "common/cases/scene.h"
#include "common/io/curve.h"
#include "common/tests/temp_dir.h"

#include <cmath>

#include <gtest/gtest.h>

namespace psm::cases {
namespace {

/// One triangle (0,0), (2,0), (0,1) with u = eps x (uniform strain exx, eyy, gxy).
mesh::Mesh one_triangle() {
  mesh::Mesh m;
  m.points = {{0.0, 0.0}, {2.0, 0.0}, {0.0, 1.0}};
  m.triangles = {{0, 1, 2}};
  m.region = {0};
  return m;
}
std::vector<double> uniform_strain(const mesh::Mesh& m, double exx, double eyy, double gxy) {
  std::vector<double> u;
  for (const mesh::Point& p : m.points)
    u.push_back(exx * p.x + 0.5 * gxy * p.y), u.push_back(eyy * p.y + 0.5 * gxy * p.x);
  return u;
}

// Requirement: a triangle under a uniform stress has the CST stress of that state to 1e-12, with
// sigma_zz of the plane state (plane stress 0; plane strain nu (sxx + syy)).
TEST(Results, OneTriangleUnderUniformStress) {
  CaseSpec spec;
  spec.material.youngs_modulus = 38e9;
  spec.material.poissons_ratio = 0.25;
  const double e = 38e9, nu = 0.25, sxx = 2e6, syy = -1e6, sxy = 0.5e6;
  const mesh::Mesh m = one_triangle();

  // Plane stress: eps = C sigma with C the plane-stress compliance (by hand).
  spec.material.plane_state = model::PlaneState::plane_stress;
  std::vector<StressState> s = cst_stresses(
      spec, m,
      uniform_strain(m, (sxx - nu * syy) / e, (syy - nu * sxx) / e, 2 * (1 + nu) * sxy / e));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].sxx, sxx, 1e-12 * sxx);
  EXPECT_NEAR(s[0].syy, syy, 1e-12 * sxx);
  EXPECT_NEAR(s[0].sxy, sxy, 1e-12 * sxx);
  EXPECT_EQ(s[0].szz, 0.0);
  // Mohr: centre 0.5e6, radius sqrt(1.5e6^2 + 0.5e6^2)
  const double r = std::sqrt(1.5e6 * 1.5e6 + 0.5e6 * 0.5e6);
  EXPECT_NEAR(s[0].s1, 0.5e6 + r, 1e-12 * sxx);
  EXPECT_NEAR(s[0].s2, 0.5e6 - r, 1e-12 * sxx);

  // Plane strain: eps_zz = 0, szz = nu (sxx + syy); in-plane strains of the 3-D compliance.
  spec.material.plane_state = model::PlaneState::plane_strain;
  const double szz = nu * (sxx + syy);
  s = cst_stresses(spec, m,
                   uniform_strain(m, (sxx - nu * (syy + szz)) / e, (syy - nu * (sxx + szz)) / e,
                                  2 * (1 + nu) * sxy / e));
  EXPECT_NEAR(s[0].sxx, sxx, 1e-12 * sxx);
  EXPECT_NEAR(s[0].syy, syy, 1e-12 * sxx);
  EXPECT_NEAR(s[0].sxy, sxy, 1e-12 * sxx);
  EXPECT_NEAR(s[0].szz, 0.25e6, 1e-12 * sxx);
  // The particle means of a uniform stress are that stress.
  for (const StressState& p : particle_average(m, s)) {
    EXPECT_NEAR(p.sxx, sxx, 1e-12 * sxx);
    EXPECT_NEAR(p.szz, 0.25e6, 1e-12 * sxx);
    EXPECT_NEAR(p.s1, 0.5e6 + r, 1e-12 * sxx);
  }
}

// Requirement: principal stresses s1 >= s2 by Mohr's circle; pure shear gives +-tau.
TEST(Results, PrincipalStressesByHand) {
  const StressState shear = stress_state(0.0, 0.0, 3.0, 0.0);
  EXPECT_DOUBLE_EQ(shear.s1, 3.0);
  EXPECT_DOUBLE_EQ(shear.s2, -3.0);
  const StressState axes = stress_state(-1.0, 4.0, 0.0, 7.0);
  EXPECT_DOUBLE_EQ(axes.s1, 4.0);
  EXPECT_DOUBLE_EQ(axes.s2, -1.0);
  EXPECT_DOUBLE_EQ(axes.szz, 7.0);
}

// Requirement: a particle's stress is the area-weighted mean of its triangles' (cst-average).
TEST(Results, ParticleMeanIsAreaWeighted) {
  mesh::Mesh m;
  m.points = {{0, 0}, {1, 0}, {0, 1}, {3, 1}}; // triangle 0 area 1/2, triangle 1 area 3/2
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  std::vector<StressState> t = {stress_state(4.0, 0.0, 0.0, 0.0), stress_state(8.0, 0.0, 0.0, 0.0)};
  const std::vector<StressState> p = particle_average(m, t);
  EXPECT_DOUBLE_EQ(p[0].sxx, 4.0);                           // triangle 0 only
  EXPECT_DOUBLE_EQ(p[3].sxx, 8.0);                           // triangle 1 only
  EXPECT_DOUBLE_EQ(p[1].sxx, (0.5 * 4.0 + 1.5 * 8.0) / 2.0); // both: 7
}

/// A 20 mm x 10 mm grid plate held on its left side and at its bottom-left corner (`corner`),
/// pulled by 2 MPa on its right side; `more` is appended.
std::string plate_yaml(const std::string& corner, const std::string& more) {
  return "case: plate\ngeometry: {width: 0.02, height: 0.01}\n"
         "particles: {spacing: 0.005, distribution: grid}\n"
         "boundary_conditions:\n  - {on: left, ux: 0}\n  - {on: bottom-left, " +
         corner +
         "}\n"
         "loads:\n  - {on: right, traction: [2.0e6, 0]}\n" +
         more;
}

// Requirement: the reactions are f_int - f_ext summed over each condition's constrained
// components, a dof shared by two conditions counted once (for the first), keys named by the
// selector; with f_int = f_ext + r they return the sums of r.
TEST(Results, ReactionsPerSelector) {
  psm::testing::TempDir dir("results_reactions");
  const std::string file = dir.write("plate.yaml", plate_yaml("ux: 0, uy: 0", ""));
  const CaseSpec spec = load_case(file, {}, Registries{});
  const mesh::Mesh m = build_mesh(spec);
  const std::vector<double> f_ext = build_load_vector(spec, m);
  std::vector<double> f_int = f_ext;
  const std::vector<int> left = select_nodes(m, spec.boundary_conditions[0].on, file, "x");
  for (int n : left)
    f_int[2 * n] += 1.0, f_int[2 * n + 1] += 100.0; // r at the left side
  const int corner = select_nodes(m, spec.boundary_conditions[1].on, file, "x").at(0);
  const auto q = reaction_quantities(spec, m, f_int, f_ext);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0].first, "reaction_left_x");
  EXPECT_DOUBLE_EQ(q[0].second, static_cast<double>(left.size())); // the corner's x too
  EXPECT_EQ(q[1].first, "reaction_bottom-left_x");
  EXPECT_DOUBLE_EQ(q[1].second, 0.0); // counted for the left side
  EXPECT_EQ(q[2].first, "reaction_bottom-left_y");
  EXPECT_DOUBLE_EQ(q[2].second, f_int[2 * corner + 1] - f_ext[2 * corner + 1]);
  EXPECT_DOUBLE_EQ(q[2].second, 100.0);
}

// Requirement: a static run's curve is one point: the curve side's mean displacement and the
// sum of its internal forces; the curve keys are those of io::curve_stats.
TEST(Results, StaticCurvePointAndKeys) {
  psm::testing::TempDir dir("results_curve");
  const std::string file =
      dir.write("plate.yaml", plate_yaml("uy: 0", "outputs: {curve: right}\n"));
  const CaseSpec spec = load_case(file, {}, Registries{});
  const mesh::Mesh m = build_mesh(spec);
  std::vector<double> u(2 * m.points.size()), f(u.size());
  for (std::size_t i = 0; i < m.points.size(); ++i)
    u[2 * i] = 1e-6 * m.points[i].x / 0.02;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    f[2 * i] = m.points[i].x == 0.02 ? 5.0 : 1.0;
  const io::CurvePoint p = static_curve_point(spec, m, u, f);
  EXPECT_EQ(p.step, 1);
  EXPECT_NEAR(p.displacement, 1e-6, 1e-18);
  EXPECT_DOUBLE_EQ(p.force, 5.0 * 3); // three particles on the right side of a grid of h/2
  const auto q = curve_quantities(spec, m, {p});
  ASSERT_GE(q.size(), 5u);
  EXPECT_EQ(q[1].first, "peak_force");
  EXPECT_DOUBLE_EQ(std::get<double>(q[1].second), 15.0);
  EXPECT_EQ(q[3].first, "peak_stress"); // 15 N over the right side's 0.01 m x 1 m
  EXPECT_DOUBLE_EQ(std::get<double>(q[3].second), 1500.0);
}

// Requirement: a force that rises again after a drop (something broke, the force fell below 75 %
// of the largest so far) does not move the first peak; the elastic stiffness is the
// least-squares slope over the points before the peak within 10-50 % of it (by hand).
TEST(Results, FirstPeakSurvivesALaterRise) {
  const std::vector<io::CurvePoint> curve = {{0, 0.0, 0.0, 0.0, 0},  {1, 0.0, 1.0, 20.0, 0},
                                             {2, 0.0, 2.0, 40.0, 0}, {3, 0.0, 3.0, 100.0, 0},
                                             {4, 0.0, 4.0, 50.0, 3}, {5, 0.0, 5.0, 300.0, 3},
                                             {6, 0.0, 6.0, 30.0, 9}};
  const io::CurveStats c = io::curve_stats(curve);
  EXPECT_EQ(c.peak_index, 3);
  EXPECT_DOUBLE_EQ(c.peak_force, 100.0); // not the 300 after the drop to 50
  EXPECT_DOUBLE_EQ(c.displacement_at_peak, 3.0);
  EXPECT_DOUBLE_EQ(c.elastic_stiffness, 20.0); // points (1, 20) and (2, 40): 10-50 % of 100
  EXPECT_DOUBLE_EQ(c.final_force_ratio, 0.3);
  EXPECT_DOUBLE_EQ(c.final_displacement_ratio, 2.0);
}

// Requirement: the curve's reaction columns follow its header; a point without them is refused
// (never a row of another length).
TEST(Results, CurveReactionColumns) {
  psm::testing::TempDir dir("results_curve_columns");
  const std::string path = (dir.path / "curve.csv").string();
  std::vector<io::CurvePoint> curve = {{1, 0.5, 2.0, 3.0, 0, {-3.0, 0.25}}};
  io::write_curve(path, curve, {"reaction_left_x", "reaction_bottom_y"});
  const io::Table t = io::read_table(path);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][t.column("reaction_left_x")], -3.0);
  EXPECT_EQ(t.rows[0][t.column("reaction_bottom_y")], 0.25);
  EXPECT_EQ(t.rows[0][t.column("force")], 3.0);
  curve.push_back({2, 1.0, 4.0, 6.0, 0});
  EXPECT_THROW(io::write_curve(path, curve, {"reaction_left_x", "reaction_bottom_y"}),
               std::logic_error);
}

} // namespace
} // namespace psm::cases

// The FEM reference's linear elasticity: patch test, convergence on a manufactured solution, the
// apparent moduli of five-distributions, the two linear solvers.
#include "common/cases/case_spec.h"
#include "common/cases/scene.h"
#include "reference_fem/src/fem_problem.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

namespace psm::reference_fem {
namespace {

const double pi = std::numbers::pi;

cases::CaseSpec load(const std::string& name, const std::vector<cases::Override>& o = {}) {
  return cases::load_case(std::string(PSM_CASES_DIR) + "/" + name + ".yaml", o, {});
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    m = std::max(m, std::abs(x));
  return m;
}

/// Every boundary node constrained to u(x) in both directions.
model::Constraints
boundary_constraints(const mesh::Mesh& m,
                     const std::function<std::array<double, 2>(double, double)>& u) {
  std::vector<bool> on(m.points.size(), false);
  for (const mesh::BoundaryEdge& e : mesh::boundary_edges(m))
    on[e.a] = on[e.b] = true;
  model::Constraints c;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (on[i]) {
      const auto v = u(m.points[i].x, m.points[i].y);
      for (int k = 0; k < 2; ++k) {
        c.dofs.push_back(static_cast<int>(2 * i + k));
        c.values.push_back(v[k]);
        c.velocities.push_back(0.0);
      }
    }
  return c;
}

void patch_test(const std::string& distribution, const std::string& solver, double tol) {
  cases::CaseSpec spec = load("five-distributions", {{"particles.distribution", distribution},
                                                     {"fem.linear_solver", solver}});
  MeshWithLoads scene;
  scene.mesh = cases::build_mesh(spec);
  const auto exact = [](double x, double y) {
    return std::array<double, 2>{1e-4 * x + 3e-5 * y + 1e-6, -2e-5 * x - 7e-5 * y};
  };
  scene.constraints = boundary_constraints(scene.mesh, exact);
  scene.f_ext.assign(2 * scene.mesh.points.size(), 0.0);
  FemProblem p(spec, "", "patch", scene);
  p.run();
  const std::vector<double>& u = p.displacement();
  double err = 0.0;
  for (std::size_t i = 0; i < scene.mesh.points.size(); ++i) {
    const auto e = exact(scene.mesh.points[i].x, scene.mesh.points[i].y);
    err = std::max({err, std::abs(u[2 * i] - e[0]), std::abs(u[2 * i + 1] - e[1])});
  }
  // shall reproduce a uniform strain at every node: max |u - u_exact| <= tol max |u|
  EXPECT_LE(err, tol * max_abs(u)) << distribution << " " << solver;
}

TEST(FemElasticity, PatchTestDirect) {
  for (const char* d : {"hex", "grid", "mesh", "packed", "jitter"})
    patch_test(d, "direct", 1e-12);
}

TEST(FemElasticity, PatchTestCgAmg) {
  patch_test("packed", "cg-amg", 1e-9);
}

TEST(FemElasticity, FiveDistributionsApparentModuliExact) {
  for (const char* d : {"hex", "grid", "mesh", "packed", "jitter"}) {
    FemProblem p(load("five-distributions", {{"particles.distribution", d}}));
    p.run();
    // shall give the exact plane-strain E2 and nu2 under uniform stress: error <= 1e-10
    EXPECT_LE(p.summary().number("E2_error"), 1e-10) << d;
    EXPECT_LE(p.summary().number("nu2_error"), 1e-10) << d;
  }
}

TEST(FemElasticity, DirectAndCgAmgAgree) {
  FemProblem a(load("five-distributions", {{"particles.distribution", "mesh"},
                                           {"particles.spacing", "0.0025"},
                                           {"fem.linear_solver", "direct"}}));
  FemProblem b(load("five-distributions", {{"particles.distribution", "mesh"},
                                           {"particles.spacing", "0.0025"},
                                           {"fem.linear_solver", "cg-amg"}}));
  a.run();
  b.run();
  double d = 0.0;
  for (std::size_t i = 0; i < a.displacement().size(); ++i)
    d = std::max(d, std::abs(a.displacement()[i] - b.displacement()[i]));
  // shall give the same displacements with UMFPACK and with CG + AMG: 1e-8 relative
  EXPECT_LE(d, 1e-8 * max_abs(a.displacement()));
  EXPECT_GT(b.summary().number("cg_iterations"), 0.0);
}

// ---- convergence: a manufactured solution on the unit square -----------------------------------

mesh::Mesh unit_square(int n) {
  mesh::Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.points.push_back({double(i) / n, double(j) / n});
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  m.region.assign(m.triangles.size(), 0);
  m.origin = "unit square n=" + std::to_string(n);
  return m;
}

// u_x = u_y = s = sin(pi x) sin(pi y), zero on the boundary; f = -div sigma(u).
struct Manufactured {
  double lambda, mu;
  std::array<double, 2> u(double x, double y) const {
    const double s = std::sin(pi * x) * std::sin(pi * y);
    return {s, s};
  }
  std::array<double, 3> strain(double x, double y) const { // eps_xx, eps_yy, gamma_xy
    const double sx = pi * std::cos(pi * x) * std::sin(pi * y);
    const double sy = pi * std::sin(pi * x) * std::cos(pi * y);
    return {sx, sy, sy + sx};
  }
  std::array<double, 2> f(double x, double y) const {
    const double s = std::sin(pi * x) * std::sin(pi * y);
    const double c = std::cos(pi * x) * std::cos(pi * y);
    // Eq. div sigma = mu lap u + (lambda + mu) grad div u
    const double div = -2 * pi * pi * mu * s + (lambda + mu) * pi * pi * (c - s);
    return {-div, -div};
  }
};

// Strang-Fix 6-point rule (degree 4) on the reference triangle: barycentric points, weights.
const std::array<std::array<double, 4>, 6> kRule = {{
    {0.445948490915965, 0.445948490915965, 0.108103018168070, 0.223381589678011},
    {0.445948490915965, 0.108103018168070, 0.445948490915965, 0.223381589678011},
    {0.108103018168070, 0.445948490915965, 0.445948490915965, 0.223381589678011},
    {0.091576213509771, 0.091576213509771, 0.816847572980459, 0.109951743655322},
    {0.091576213509771, 0.816847572980459, 0.091576213509771, 0.109951743655322},
    {0.816847572980459, 0.091576213509771, 0.091576213509771, 0.109951743655322},
}};

std::array<double, 2> errors(int n) {
  cases::CaseSpec spec;
  spec.material.youngs_modulus = 1.0;
  spec.material.poissons_ratio = 0.3;
  const double e = 1.0, nu = 0.3;
  const Manufactured ms{e * nu / ((1 + nu) * (1 - 2 * nu)), e / (2 * (1 + nu))};
  MeshWithLoads scene;
  scene.mesh = unit_square(n);
  const mesh::Mesh& m = scene.mesh;
  scene.constraints = boundary_constraints(m, [&](double x, double y) { return ms.u(x, y); });
  scene.f_ext.assign(2 * m.points.size(), 0.0);
  for (int t = 0; t < m.n_triangles(); ++t) {
    const auto& tri = m.triangles[t];
    const double area = m.signed_area(t);
    for (const auto& q : kRule) {
      double x = 0, y = 0;
      for (int v = 0; v < 3; ++v)
        x += q[v] * m.points[tri[v]].x, y += q[v] * m.points[tri[v]].y;
      const auto f = ms.f(x, y);
      for (int v = 0; v < 3; ++v)
        for (int k = 0; k < 2; ++k)
          scene.f_ext[2 * tri[v] + k] += q[3] * area * f[k] * q[v];
    }
  }
  FemProblem p(spec, "", "mms", scene);
  p.run();
  const std::vector<double>& u = p.displacement();
  double l2 = 0.0, en = 0.0;
  for (int t = 0; t < m.n_triangles(); ++t) {
    const auto& tri = m.triangles[t];
    const double area = m.signed_area(t);
    // P1 gradients: dN_v/dx = (y_{v+1} - y_{v+2}) / 2A, dN_v/dy = (x_{v+2} - x_{v+1}) / 2A
    std::array<double, 3> eh{0, 0, 0};
    for (int v = 0; v < 3; ++v) {
      const auto& p1 = m.points[tri[(v + 1) % 3]];
      const auto& p2 = m.points[tri[(v + 2) % 3]];
      const double bx = (p1.y - p2.y) / (2 * area), by = (p2.x - p1.x) / (2 * area);
      eh[0] += bx * u[2 * tri[v]];
      eh[1] += by * u[2 * tri[v] + 1];
      eh[2] += by * u[2 * tri[v]] + bx * u[2 * tri[v] + 1];
    }
    for (const auto& q : kRule) {
      double x = 0, y = 0, uh = 0, vh = 0;
      for (int v = 0; v < 3; ++v) {
        x += q[v] * m.points[tri[v]].x, y += q[v] * m.points[tri[v]].y;
        uh += q[v] * u[2 * tri[v]], vh += q[v] * u[2 * tri[v] + 1];
      }
      const auto ue = ms.u(x, y);
      l2 += q[3] * area * ((ue[0] - uh) * (ue[0] - uh) + (ue[1] - vh) * (ue[1] - vh));
      const auto ee = ms.strain(x, y);
      const double dxx = ee[0] - eh[0], dyy = ee[1] - eh[1], dg = ee[2] - eh[2];
      // Eq. energy density eps : sigma with plane-strain D
      en += q[3] * area *
            (ms.lambda * (dxx + dyy) * (dxx + dyy) + 2 * ms.mu * (dxx * dxx + dyy * dyy) +
             ms.mu * dg * dg);
    }
  }
  return {std::sqrt(l2), std::sqrt(en)};
}

TEST(FemElasticity, ManufacturedSolutionConverges) {
  std::vector<std::array<double, 2>> e;
  for (int n : {4, 8, 16, 32, 64})
    e.push_back(errors(n));
  for (std::size_t k = 1; k < e.size(); ++k) {
    const double rate_l2 = std::log2(e[k - 1][0] / e[k][0]);
    const double rate_en = std::log2(e[k - 1][1] / e[k][1]);
    // shall converge at rate 2 in L2 and 1 in the energy norm, within +-0.1, every refinement
    EXPECT_NEAR(rate_l2, 2.0, 0.1) << "refinement " << k << " L2 " << e[k][0];
    EXPECT_NEAR(rate_en, 1.0, 0.1) << "refinement " << k << " energy " << e[k][1];
    std::cout << "refinement " << k << ": L2 " << e[k][0] << " (rate " << rate_l2 << "), energy "
              << e[k][1] << " (rate " << rate_en << ")\n";
  }
}

TEST(FemElasticity, BadInputNamesTheKey) {
  // shall refuse the FEM Mohr-Coulomb model in plane stress, naming material.plane_state
  FemProblem p(load("ucs-compression",
                    {{"particles.spacing", "0.01"}, {"material.plane_state", "plane-stress"}}));
  try {
    p.run();
    ADD_FAILURE() << "no error";
  } catch (const cases::CaseError& e) {
    EXPECT_EQ(e.key(), "material.plane_state") << e.what();
  }
}

} // namespace
} // namespace psm::reference_fem

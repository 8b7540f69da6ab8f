// One triangle checked by hand: the calibrations against the CST (docs/spring-model.md).
#include "solver/model/calibration.h"
#include "solver/model/cst_kernel.h"
#include "solver/model/elasticity.h"
#include "solver/model/triangle_springs.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace psm::solver {
namespace {

using model::PlaneState;

// Small portable generator for reproducible random triangles.
struct Rng {
  std::uint64_t s;
  double next() {
    s += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

Corners random_triangle(Rng& rng) {
  while (true) {
    Corners x;
    for (mesh::Point& p : x)
      p = {rng.next() * 2 - 1, rng.next() * 2 - 1};
    // Non-degenerate: every angle above 1 degree.
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const double c = cot_opposite(x, i);
      if (!(std::abs(c) < 1.0 / std::tan(M_PI / 180.0))) ok = false;
    }
    if (ok) return x;
  }
}

double rel_frobenius(const Matrix6& a, const Matrix6& b) {
  return (a - b).norm() / b.norm();
}

Corners equilateral(double side, double angle, bool clockwise) {
  Corners x;
  for (int i = 0; i < 3; ++i) {
    const double phi = angle + (clockwise ? -1 : 1) * 2.0 * M_PI * i / 3.0;
    x[i] = {0.3 + side / std::sqrt(3.0) * std::cos(phi),
            -0.2 + side / std::sqrt(3.0) * std::sin(phi)};
  }
  return x;
}

// Requirement: the exact calibration shall equal t A B^T D B to 1e-12 (relative) on 1000 random
// non-degenerate triangles, both plane states and either node order.
TEST(Triangle, ExactEqualsCstOnRandomTriangles) {
  Rng rng{42};
  for (PlaneState state : {PlaneState::plane_stress, PlaneState::plane_strain}) {
    const Elasticity d = make_elasticity(38e9, 0.23, state);
    double worst = 0.0;
    for (int k = 0; k < 1000; ++k) {
      Corners x = random_triangle(rng);
      if (k % 2) std::swap(x[1], x[2]); // clockwise half of the time
      const double t = 0.5 + rng.next();
      worst = std::max(worst,
                       rel_frobenius(stiffness(calibrate_exact(x, d, t)), cst_stiffness(x, d, t)));
    }
    EXPECT_LT(worst, 1e-12) << model::to_string(state);
  }
}

// Requirement: Eq. 15 (the paper calibration on an equilateral triangle) shall be exact in any
// orientation and node order.
TEST(Triangle, PaperIsExactOnEquilateralTriangles) {
  Rng rng{7};
  const Elasticity d = make_elasticity(38e9, 0.23, PlaneState::plane_strain);
  for (int k = 0; k < 50; ++k) {
    const Corners x = equilateral(0.01 + rng.next(), 2 * M_PI * rng.next(), k % 2 == 1);
    EXPECT_LT(rel_frobenius(stiffness(calibrate_paper(x, d, 1.0)), cst_stiffness(x, d, 1.0)),
              1e-12);
    EXPECT_LT(rel_frobenius(stiffness(calibrate_paper_fit8(x, d, 1.0)), cst_stiffness(x, d, 1.0)),
              1e-10);
  }
}

// Eq. 15 in closed form: kn = Et h / (3 d (1 - nu^2)), ks = Et h / (6 d (1 + nu)),
// Kp = nu E t / (6 (1 - nu^2)), Ks = E t / (12 (1 + nu)) (plane stress).
TEST(Triangle, ExactReducesToEquation15) {
  const double e = 38e9, nu = 0.23, t = 1.0;
  const Elasticity d = make_elasticity(e, nu, PlaneState::plane_stress);
  const TriangleSprings s = calibrate_exact(equilateral(0.02, 0.3, false), d, t);
  const double h_over_d = std::sqrt(3.0) / 2.0;
  for (const SpringPair& p : s.pair) {
    EXPECT_NEAR(p.kn, e * t * h_over_d / (3 * (1 - nu * nu)), 1e-6 * p.kn);
    EXPECT_NEAR(p.ks, e * t * h_over_d / (6 * (1 + nu)), 1e-6 * p.ks);
    EXPECT_NEAR(p.kp, nu * e * t / (6 * (1 - nu * nu)), 1e-6 * p.kp);
    EXPECT_NEAR(p.ksh, e * t / (12 * (1 + nu)), 1e-6 * p.ksh);
  }
}

Vector6 rigid_mode(const Corners& x, int mode) {
  Vector6 u = Vector6::Zero();
  for (int i = 0; i < 3; ++i) {
    if (mode == 0) u[2 * i] = 1.0;
    if (mode == 1) u[2 * i + 1] = 1.0;
    if (mode == 2) u[2 * i] = -x[i].y, u[2 * i + 1] = x[i].x;
  }
  return u;
}

// Requirement: translations and the rotation shall be zero-energy modes of the exact calibration;
// the paper's Eq. 16 shall make rotation cost energy off the equilateral triangle.
TEST(Triangle, RigidModesCostNoEnergy) {
  Rng rng{3};
  const Elasticity d = make_elasticity(38e9, 0.23, PlaneState::plane_strain);
  for (int k = 0; k < 200; ++k) {
    const Corners x = random_triangle(rng);
    const TriangleSprings s = calibrate_exact(x, d, 1.0);
    const Matrix6 kk = stiffness(s);
    for (int mode = 0; mode < 3; ++mode) {
      const Vector6 u = rigid_mode(x, mode);
      EXPECT_LT((kk * u).norm(), 1e-12 * kk.norm() * u.norm()) << "mode " << mode;
    }
  }
  const Corners right = {mesh::Point{0, 0}, mesh::Point{1, 0}, mesh::Point{0, 1}};
  const Matrix6 kp = stiffness(calibrate_paper(right, d, 1.0));
  const Vector6 r = rigid_mode(right, 2);
  EXPECT_GT(r.dot(kp * r), 1e-3 * kp.norm() * r.squaredNorm());
  for (int mode = 0; mode < 2; ++mode)
    EXPECT_LT((kp * rigid_mode(right, mode)).norm(), 1e-12 * kp.norm());
}

// Requirement: dem-normal shall be dem's normal springs with ks = 0 (and no Kp, Ks): a central
// network, rigid modes free of energy; dem's tangential springs shall make rotation cost energy.
TEST(Triangle, DemNormalIsDemWithoutTangentialSprings) {
  Rng rng{5};
  const Elasticity d = make_elasticity(38e9, 0.23, PlaneState::plane_strain);
  for (int k = 0; k < 200; ++k) {
    const Corners x = random_triangle(rng);
    const TriangleSprings dem = calibrate_dem(x, d, 0.7), normal = calibrate_dem_normal(x, d, 0.7);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(normal.pair[i].kn, dem.pair[i].kn);
      EXPECT_GT(dem.pair[i].ks, 0.0); // nu2 = 0.2987 < 1/3
      EXPECT_EQ(normal.pair[i].ks, 0.0);
      EXPECT_EQ(normal.pair[i].kp, 0.0);
      EXPECT_EQ(normal.pair[i].ksh, 0.0);
    }
    const Matrix6 kn = stiffness(normal), kd = stiffness(dem);
    for (int mode = 0; mode < 3; ++mode)
      EXPECT_LT((kn * rigid_mode(x, mode)).norm(), 1e-12 * kn.norm() * rigid_mode(x, mode).norm());
    const Vector6 r = rigid_mode(x, 2);
    EXPECT_GT(r.dot(kd * r), 1e-4 * kd.norm() * r.squaredNorm());
  }
  EXPECT_EQ(calibrate(Calibration::dem_normal, equilateral(1.0, 0.3, false), d, 1.0).pair[1].kn,
            calibrate_dem(equilateral(1.0, 0.3, false), d, 1.0).pair[1].kn);
}

// Requirement: the internal forces shall equal a central finite difference of the energy.
TEST(Triangle, ForcesAreTheEnergyGradient) {
  Rng rng{11};
  const Elasticity d = make_elasticity(38e9, 0.3, PlaneState::plane_stress);
  for (Calibration c : {Calibration::exact, Calibration::paper, Calibration::paper_fit8}) {
    for (int k = 0; k < 20; ++k) {
      const Corners x = random_triangle(rng);
      const TriangleSprings s = calibrate(c, x, d, 1.0);
      Vector6 u;
      for (int i = 0; i < 6; ++i)
        u[i] = 1e-3 * (rng.next() - 0.5);
      const Vector6 g = energy_gradient(s, u);
      EXPECT_LT((g - stiffness(s) * u).norm(), 1e-12 * g.norm() + 1e-300);
      const double h = 1e-7;
      for (int i = 0; i < 6; ++i) {
        Vector6 up = u, um = u;
        up[i] += h, um[i] -= h;
        const double fd = (strain_energy(s, up) - strain_energy(s, um)) / (2 * h);
        EXPECT_NEAR(g[i], fd, 1e-6 * g.cwiseAbs().maxCoeff()) << "calibration " << name_of(c);
      }
    }
  }
}

// docs/spring-model.md on Eq. 16, measured: relative Frobenius error 0.26 on 45-45-90,
// 0.61 on 30-30-120 and 1.97 on a 10 degree needle; indefinite on right and obtuse triangles.
TEST(Triangle, PaperEquation16IsApproximate) {
  const Elasticity d = make_elasticity(1.0, 0.25, PlaneState::plane_stress);
  const Corners right = {mesh::Point{0, 0}, mesh::Point{1, 0}, mesh::Point{0, 1}};
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  const Corners obtuse = {mesh::Point{0, 0}, mesh::Point{2 * c30, 0}, mesh::Point{c30, s30}};
  const double err_right =
      rel_frobenius(stiffness(calibrate_paper(right, d, 1)), cst_stiffness(right, d, 1));
  const double err_obtuse =
      rel_frobenius(stiffness(calibrate_paper(obtuse, d, 1)), cst_stiffness(obtuse, d, 1));
  const double s5 = std::sin(M_PI / 36), c5 = std::cos(M_PI / 36);
  const Corners needle = {mesh::Point{0, 0}, mesh::Point{2 * s5, 0}, mesh::Point{s5, c5}};
  const double err_needle =
      rel_frobenius(stiffness(calibrate_paper(needle, d, 1)), cst_stiffness(needle, d, 1));
  EXPECT_NEAR(err_right, 0.26, 0.01);
  EXPECT_NEAR(err_obtuse, 0.61, 0.01);
  EXPECT_NEAR(err_needle, 1.97, 0.01);
  std::printf("Eq. 16 relative Frobenius error: 45-45-90 %.3f, 30-30-120 %.3f\n", err_right,
              err_obtuse);
  const Eigen::VectorXd ev =
      Eigen::SelfAdjointEigenSolver<Matrix6>(stiffness(calibrate_paper(obtuse, d, 1)))
          .eigenvalues();
  EXPECT_LT(ev[0], -1e-6); // indefinite
  // The exact calibration is positive semi-definite with exactly three zero modes.
  const Eigen::VectorXd ee =
      Eigen::SelfAdjointEigenSolver<Matrix6>(stiffness(calibrate_exact(obtuse, d, 1)))
          .eigenvalues();
  EXPECT_GT(ee[0], -1e-12);
  EXPECT_GT(ee[3], 1e-3);
}

// docs/spring-model.md: on an obtuse triangle the exact fit puts negative kn, ks, Ks on the edge
// opposite the obtuse angle; zero on the hypotenuse of a right triangle.
TEST(Triangle, ExactSpringsOppositeObtuseAngleAreNegative) {
  const Elasticity d = make_elasticity(1.0, 0.25, PlaneState::plane_stress);
  const Corners obtuse = {mesh::Point{0, 0}, mesh::Point{2, 0}, mesh::Point{1, 0.3}};
  const TriangleSprings s = calibrate_exact(obtuse, d, 1);
  EXPECT_LT(s.pair[0].kn, 0); // edge 0-1 is opposite vertex 2, the obtuse one
  EXPECT_LT(s.pair[0].ks, 0);
  EXPECT_LT(s.pair[0].ksh, 0);
  EXPECT_GT(s.pair[1].kn, 0);
  const Corners right = {mesh::Point{0, 0}, mesh::Point{1, 0}, mesh::Point{0, 1}};
  EXPECT_NEAR(calibrate_exact(right, d, 1).pair[1].kn, 0.0, 1e-15); // hypotenuse 1-2
}

// paper-fit8 keeps rotation free of energy wherever its constraints are consistent, and is
// exact on isosceles triangles (docs/spring-model.md: 8 coefficients suffice there).
TEST(Triangle, Fit8IsExactOnIsoscelesAndBetterThanEq16) {
  const Elasticity d = make_elasticity(38e9, 0.23, PlaneState::plane_strain);
  const Corners iso = {mesh::Point{0, 0}, mesh::Point{1, 0}, mesh::Point{0.5, 0.3}};
  EXPECT_LT(rel_frobenius(stiffness(calibrate_paper_fit8(iso, d, 1)), cst_stiffness(iso, d, 1)),
            1e-9);
  Rng rng{5};
  for (int k = 0; k < 100; ++k) {
    const Corners x = random_triangle(rng);
    const double e_fit =
        rel_frobenius(stiffness(calibrate_paper_fit8(x, d, 1)), cst_stiffness(x, d, 1));
    const double e_16 = rel_frobenius(stiffness(calibrate_paper(x, d, 1)), cst_stiffness(x, d, 1));
    EXPECT_LE(e_fit, e_16 + 1e-12);
    const Matrix6 kf = stiffness(calibrate_paper_fit8(x, d, 1));
    const Vector6 r = rigid_mode(x, 2);
    EXPECT_LT(std::abs(r.dot(kf * r)), 1e-12 * kf.norm() * r.squaredNorm());
  }
}

// paper-fit8 is not positive semi-definite on every triangle: at nu = 0.45 the mesh, packed and
// jitter distributions have 4 to 255 indefinite triangles. Requirement: of 2000 random triangles
// (every angle above 1 degree) none shall give an indefinite fit (lowest eigenvalue below -1e-10
// of the largest diagonal entry, the spring model's own test) at nu = 0.23 and more than 100 at
// nu = 0.45 (plane strain), as the README states; no isosceles one at any nu; the rotation free
// of energy on every one.
int indefinite_fits(double nu, int n, std::uint64_t seed, int& checked) {
  const Elasticity d = make_elasticity(38e9, nu, PlaneState::plane_strain);
  Rng rng{seed};
  int count = 0;
  checked = 0;
  for (int k = 0; k < n; ++k) {
    const Corners x = random_triangle(rng);
    const Matrix6 kf = stiffness(calibrate_paper_fit8(x, d, 1));
    const Vector6 r = rigid_mode(x, 2);
    if (std::abs(r.dot(kf * r)) < 1e-9 * kf.norm() * r.squaredNorm()) ++checked;
    if (Eigen::SelfAdjointEigenSolver<Matrix6>(kf, Eigen::EigenvaluesOnly).eigenvalues()[0] <
        -1e-10 * kf.diagonal().cwiseAbs().maxCoeff())
      ++count;
  }
  return count;
}

TEST(Triangle, Fit8IsIndefiniteOnSomeTrianglesAtHighPoissonsRatio) {
  int rotation_free = 0;
  const int at_023 = indefinite_fits(0.23, 2000, 11, rotation_free);
  EXPECT_EQ(rotation_free, 2000);
  const int at_045 = indefinite_fits(0.45, 2000, 11, rotation_free);
  EXPECT_EQ(rotation_free, 2000);
  std::printf(
      "paper-fit8 indefinite on %d (nu = 0.23) and %d (nu = 0.45) of 2000 random triangles\n",
      at_023, at_045);
  EXPECT_EQ(at_023, 0);   // measured: 0 of 2000
  EXPECT_GT(at_045, 100); // measured: 336 of 2000
  // Isosceles triangles (apex angles 20 to 160 degrees): fit8 is the CST there, so never.
  for (double nu : {0.23, 0.45, 0.49}) {
    const Elasticity d = make_elasticity(38e9, nu, PlaneState::plane_strain);
    for (int deg = 20; deg <= 160; deg += 10) {
      const double h = 0.5 / std::tan(deg * M_PI / 360.0);
      const Corners iso = {mesh::Point{0, 0}, mesh::Point{1, 0}, mesh::Point{0.5, h}};
      const Matrix6 kf = stiffness(calibrate_paper_fit8(iso, d, 1));
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(kf, Eigen::EigenvaluesOnly).eigenvalues()[0],
                -1e-10 * kf.diagonal().cwiseAbs().maxCoeff())
          << "nu " << nu << ", apex " << deg;
    }
  }
}

// Requirement: each lane of the two-triangle cst kernel shall give the bits of the one-triangle
// evaluation, for inputs over 60 decades of magnitude, of both signs, with signed zeros, and for
// two different triangles in the two lanes (cst_kernel.h).
TEST(CstKernel, EachLaneOfAPairHasTheScalarBits) {
  Rng rng{17};
  const auto value = [&rng]() {
    const double r = rng.next();
    if (r < 0.05) return r < 0.025 ? 0.0 : -0.0;
    const double m = (rng.next() < 0.5 ? -1.0 : 1.0) * (0.5 + rng.next());
    return std::ldexp(m, static_cast<int>(200.0 * rng.next()) - 100);
  };
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (int trial = 0; trial < 20000; ++trial) {
    double g[2][7], ux[2][3], uy[2][3], d[3];
    for (int lane = 0; lane < 2; ++lane) {
      for (double& x : g[lane])
        x = value();
      for (int c = 0; c < 3; ++c)
        ux[lane][c] = value(), uy[lane][c] = value();
    }
    for (double& x : d)
      x = value();
    cst::Pair pg[7], pux[3], puy[3];
    for (int k = 0; k < 7; ++k)
      pg[k] = cst::Pair{g[0][k], g[1][k]};
    for (int c = 0; c < 3; ++c)
      pux[c] = cst::Pair{ux[0][c], ux[1][c]}, puy[c] = cst::Pair{uy[0][c], uy[1][c]};
    const cst::TriangleResult<cst::Pair> pair = cst::triangle_forces(
        pg, pux, puy, cst::Pair{d[0], d[0]}, cst::Pair{d[1], d[1]}, cst::Pair{d[2], d[2]});
    for (int lane = 0; lane < 2; ++lane) {
      const cst::TriangleResult<double> one =
          cst::triangle_forces(g[lane], ux[lane], uy[lane], d[0], d[1], d[2]);
      ASSERT_EQ(bits(pair.sxx[lane]), bits(one.sxx)) << "trial " << trial << " lane " << lane;
      ASSERT_EQ(bits(pair.syy[lane]), bits(one.syy)) << "trial " << trial << " lane " << lane;
      ASSERT_EQ(bits(pair.sxy[lane]), bits(one.sxy)) << "trial " << trial << " lane " << lane;
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(bits(pair.fx[c][lane]), bits(one.fx[c])) << "trial " << trial << " corner " << c;
        ASSERT_EQ(bits(pair.fy[c][lane]), bits(one.fy[c])) << "trial " << trial << " corner " << c;
      }
    }
  }
}

} // namespace
} // namespace psm::solver

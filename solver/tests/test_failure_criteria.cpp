// Failure criteria (Eq. 18, 30-32), the Coulomb law of a broken pair (Eq. 33) and contact, each
// on the smallest system that shows it.
#include "solver/failure/contact.h"
#include "solver/failure/failure_criteria.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

Strength rock() {
  model::Material m; // rock-38 with its default strengths (docs/cases.md)
  m.tensile_strength = 3e6;
  m.cohesion = 3e6;
  m.friction_angle = 30.0;
  m.sliding_friction_angle = 20.0;
  return make_strength(m);
}

// Requirement: the conventional criterion (Eq. 18) shall break a spring in tension at
// fn = sigma_t A_c and not at fn = (1 - 1e-9) sigma_t A_c; in shear at |fs| = c A_c - fn tan(phi)
// and not 1e-9 (relative) below it.
TEST(FailureCriteria, ConventionalBreaksAtItsThresholdAndNotBelow) {
  const Strength s = rock();
  const double ac = 2e-3;
  EXPECT_EQ(conventional_criterion(s.tensile_strength * ac, 0.0, ac, s), FailureMode::tension);
  EXPECT_EQ(conventional_criterion((1 - 1e-9) * s.tensile_strength * ac, 0.0, ac, s),
            FailureMode::none);
  const double fn = -4e3; // compression
  const double limit = s.cohesion * ac - fn * std::tan(s.friction);
  EXPECT_EQ(conventional_criterion(fn, limit, ac, s), FailureMode::shear);
  EXPECT_EQ(conventional_criterion(fn, -limit, ac, s), FailureMode::shear);
  EXPECT_EQ(conventional_criterion(fn, (1 - 1e-9) * limit, ac, s), FailureMode::none);
}

// Requirement: principal stresses shall be ordered sigma_1 >= sigma_2 >= sigma_3 with sigma_zz =
// nu (sxx + syy) in plane strain and 0 in plane stress (exact to 1e-9 Pa on a 1 MPa state).
TEST(FailureCriteria, PrincipalStressesIncludeTheOutOfPlaneStress) {
  Strength s = rock();
  const Eigen::Vector3d p = principal_stresses(-1e6, -1e6, 0.0, s);
  EXPECT_NEAR(p[0], -0.46e6, 1e-9); // sigma_zz = 0.23 (-2 MPa)
  EXPECT_NEAR(p[2], -1e6, 1e-9);
  s.plane_strain = false;
  const Eigen::Vector3d q = principal_stresses(2e6, 0.0, 1e6, s);
  EXPECT_NEAR(q[0], 1e6 + std::sqrt(2.0) * 1e6, 1e-9);
  EXPECT_NEAR(q[1], 0.0, 1e-9);
  EXPECT_NEAR(q[2], 1e6 - std::sqrt(2.0) * 1e6, 1e-9);
}

// Requirement: the particle-stress criterion shall give tension (Eq. 30) for sigma_1 = (1 + 1e-9)
// sigma_t and nothing for (1 - 1e-9) sigma_t; shear (Eq. 31) in uniaxial compression above
// 2 c tan(45 + phi/2) = 10.392 MPa and nothing 1e-9 (relative) below it.
TEST(FailureCriteria, ParticleStressBreaksAtItsThresholdAndNotBelow) {
  const Strength s = rock();
  const double st = s.tensile_strength;
  EXPECT_EQ(particle_stress_criterion(Eigen::Vector3d((1 + 1e-9) * st, 0, 0), 1e-3, s),
            FailureMode::tension);
  EXPECT_EQ(particle_stress_criterion(Eigen::Vector3d((1 - 1e-9) * st, 0, 0), 1e-3, s),
            FailureMode::none);
  const double k = std::tan(std::numbers::pi / 4 + s.friction / 2);
  const double ucs = 2 * s.cohesion * k;
  EXPECT_NEAR(ucs, 10.392e6, 1e3);
  EXPECT_EQ(particle_stress_criterion(Eigen::Vector3d(0, 0, -(1 + 1e-9) * ucs), 1e-3, s),
            FailureMode::shear);
  EXPECT_EQ(particle_stress_criterion(Eigen::Vector3d(0, 0, -(1 - 1e-9) * ucs), 1e-3, s),
            FailureMode::none);
}

// Requirement: with G_ft > 0 a spring shall break in tension only when sigma_1 eps_1 d / 2 > G_ft
// as well (Eq. 30, 32): not at 0.99 of the energy threshold, yes at 1.01.
TEST(FailureCriteria, TensileEnergyConditionIsRequiredWhenSet) {
  Strength s = rock();
  s.cohesion = 1e9; // keep Mohr-Coulomb (Eq. 31) out of the way
  const double sigma = 4e6, d = 1e-3;
  const double eps1 = sigma / s.youngs_modulus; // uniaxial: Eq. 32
  s.g_ft = 1.01 * sigma * eps1 * d / 2;
  EXPECT_EQ(particle_stress_criterion(Eigen::Vector3d(sigma, 0, 0), d, s), FailureMode::none);
  s.g_ft = 0.99 * sigma * eps1 * d / 2;
  EXPECT_EQ(particle_stress_criterion(Eigen::Vector3d(sigma, 0, 0), d, s), FailureMode::tension);
}

// Requirement: a broken pair (Eq. 33) shall carry no force when open (no tension); stick with
// fs = ks ds below fn tan(phi); slip at fn tan(phi) and then slide with |fs| = fn tan(psi), the
// cap staying tan(psi) afterwards (exact to 1e-12 relative).
TEST(FailureCriteria, CoulombLawOnTwoParticles) {
  const Strength s = rock();
  const double kn = 1e9, ks = 5e8;
  CoulombState st;
  CoulombForces f = coulomb_update(1e-6, 0.0, kn, ks, s, st); // open
  EXPECT_EQ(f.fn, 0.0);
  EXPECT_EQ(f.fs, 0.0);
  const double dn = -1e-6; // closed: fn = 1000 N, tan(phi) cap 577.35 N, tan(psi) cap 363.97 N
  f = coulomb_update(dn, 0.0, kn, ks, s, st);
  EXPECT_NEAR(f.fn, 1000.0, 1e-9);
  f = coulomb_update(dn, 1e-6, kn, ks, s, st); // trial 500 N < 577 N: stick
  EXPECT_NEAR(f.fs, 500.0, 1e-9);
  EXPECT_FALSE(f.sliding);
  f = coulomb_update(dn, 1.2e-6, kn, ks, s, st); // trial 600 N >= 577 N: slip, cap tan(psi)
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(f.fs, 1000.0 * std::tan(s.sliding_friction), 1e-9);
  f = coulomb_update(dn, 1.1e-6, kn, ks, s, st); // back by 50 N: sticks again below tan(psi)
  EXPECT_NEAR(f.fs, 1000.0 * std::tan(s.sliding_friction) - 50.0, 1e-9);
  f = coulomb_update(dn, 1.3e-6, kn, ks, s, st); // forward: capped by tan(psi), not tan(phi)
  EXPECT_NEAR(f.fs, 1000.0 * std::tan(s.sliding_friction), 1e-9);
  f = coulomb_update(2e-7, 1.3e-6, kn, ks, s, st); // opens: nothing, no tension
  EXPECT_EQ(f.fn, 0.0);
  EXPECT_EQ(f.fs, 0.0);
}

// Requirement: linear momentum shall be conserved through an oblique frictional collision of two
// free particles (|sum p(t) - sum p(0)| <= 1e-12 |p(0)|), and they shall separate afterwards.
TEST(FailureCriteria, MomentumIsConservedThroughContact) {
  ContactSet contacts({1e9, 5e8, std::tan(0.3)});
  contacts.add_particle(0, 0.5e-3);
  contacts.add_particle(1, 0.5e-3);
  const std::vector<mesh::Point> x0 = {{0.0, 0.0}, {1.2e-3, 0.3e-3}};
  const double m[2] = {2e-3, 3e-3};
  std::vector<double> u(4, 0.0), v = {1.0, 0.2, -0.5, 0.0}, f(4, 0.0);
  const double px0 = m[0] * v[0] + m[1] * v[2], py0 = m[0] * v[1] + m[1] * v[3];
  const double dt = 1e-8;
  bool touched = false;
  for (int step = 0; step < 40000; ++step) {
    std::fill(f.begin(), f.end(), 0.0);
    contacts.add_forces(x0, u.data(), f.data());
    touched = touched || contacts.n_contacts() > 0;
    for (int i = 0; i < 4; ++i) {
      v[i] -= dt * f[i] / m[i / 2];
      u[i] += dt * v[i];
    }
  }
  const double px = m[0] * v[0] + m[1] * v[2], py = m[0] * v[1] + m[1] * v[3];
  EXPECT_TRUE(touched);
  EXPECT_EQ(contacts.n_contacts(), 0);
  EXPECT_NEAR(px, px0, 1e-12 * std::hypot(px0, py0));
  EXPECT_NEAR(py, py0, 1e-12 * std::hypot(px0, py0));
  EXPECT_GT(v[2] - v[0], 0.0); // separating along x
}

} // namespace
} // namespace psm::solver

namespace psm::solver {
namespace {
// Requirement: the screen of the fused failure check shall never drop a pair that fails: for
// random pairs of stresses (tension to compression, 2e5 pairs), whenever neither stress may
// fail at a mean (may_fail_at_a_mean false for both), Eq. 30-31 do not hold at their mean; and
// the screen shall drop most pairs well below the criteria (it is not "always true").
TEST(FailureCriteria, ScreenNeverDropsAFailingPair) {
  Strength s;
  s.tensile_strength = 1e6, s.cohesion = 3e6, s.friction = 30.0 * std::numbers::pi / 180.0;
  s.youngs_modulus = 38e9, s.poissons_ratio = 0.23;
  std::uint64_t state = 99;
  const auto uniform = [&state](double lo, double hi) { // portable LCG
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  long dropped = 0, failing_at_mean = 0;
  for (int i = 0; i < 200000; ++i) {
    double a[3], b[3];
    for (int k = 0; k < 3; ++k)
      a[k] = uniform(-1.2e7, 1.5e6), b[k] = uniform(-1.2e7, 1.5e6);
    a[2] *= 0.3, b[2] *= 0.3;
    const bool may = may_fail_at_a_mean(principal_stresses(a[0], a[1], a[2], s), s) ||
                     may_fail_at_a_mean(principal_stresses(b[0], b[1], b[2], s), s);
    const Eigen::Vector3d mean =
        principal_stresses(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]), s);
    const bool fails = particle_stress_criterion(mean, 0.001, s) != FailureMode::none;
    failing_at_mean += fails;
    if (!may) {
      ++dropped;
      ASSERT_FALSE(fails) << i;
    }
  }
  EXPECT_GT(dropped, 20000);
  EXPECT_GT(failing_at_mean, 5000);
}
} // namespace
} // namespace psm::solver

namespace psm::solver {
namespace {
std::uint64_t lcg_state = 2024;
double uniform(double lo, double hi) { // portable LCG
  lcg_state = lcg_state * 6364136223846793005ull + 1442695040888963407ull;
  return lo + (hi - lo) * static_cast<double>(lcg_state >> 11) / 9007199254740992.0;
}

Strength rock_strength(bool plane_strain, double friction_deg) {
  Strength s;
  s.tensile_strength = 1e6, s.cohesion = 3e6, s.friction = friction_deg * std::numbers::pi / 180.0;
  s.youngs_modulus = 38e9, s.poissons_ratio = 0.23, s.plane_strain = plane_strain;
  return s;
}

// Requirement: the inlined screen of the fused step (MeanScreen::may_fail) shall give the answer
// of may_fail_at_a_mean(principal_stresses(...)) on every stress, in plane strain and stress,
// for friction angles 0 to 50 degrees, including stresses right at the criteria (where the
// slack decides).
TEST(FailureCriteria, InlinedScreenEqualsTheReference) {
  long n_true = 0, n = 0;
  for (bool plane_strain : {true, false})
    for (double phi : {0.0, 20.0, 30.0, 50.0}) {
      const Strength s = rock_strength(plane_strain, phi);
      const MeanScreen screen(s);
      for (int i = 0; i < 50000; ++i) {
        double a[3];
        for (double& v : a)
          v = uniform(-1.5e7, 2e6);
        if (i % 2) { // onto Eq. 30's surface, where the slack decides
          const double scale = s.tensile_strength / principal_stresses(a[0], a[1], a[2], s)[0];
          if (scale > 0)
            for (double& v : a)
              v *= scale;
        }
        const bool ref = may_fail_at_a_mean(principal_stresses(a[0], a[1], a[2], s), s);
        ASSERT_EQ(screen.may_fail(a[0], a[1], a[2]), ref) << a[0] << " " << a[1] << " " << a[2];
        n_true += ref, ++n;
      }
    }
  EXPECT_GT(n_true, n / 10); // both answers occur
  EXPECT_LT(n_true, n - n / 10);
}

// Requirement: the triangles' wide screen shall never miss a particle: for random particles of
// 2 to 8 triangle stresses with random positive weights (spread over six decades, slivers
// included) near the criteria, whenever no triangle passes may_fail_wide, the weighted mean
// does not pass may_fail; the wide screen shall pass every stress may_fail passes; and it shall
// still drop most triangles well inside the criteria.
TEST(FailureCriteria, WideScreenNeverMissesAParticle) {
  long n_quiet = 0, n_mean_true = 0;
  for (bool plane_strain : {true, false})
    for (double phi : {0.0, 30.0, 50.0}) {
      const Strength s = rock_strength(plane_strain, phi);
      const MeanScreen screen(s);
      for (int i = 0; i < 40000; ++i) {
        const int n_tri = 2 + i % 7;
        const double level = uniform(0.5, 1.05); // how close to the criteria
        double sum[3] = {0, 0, 0}, w_sum = 0;
        bool any_wide = false;
        for (int t = 0; t < n_tri; ++t) {
          double a[3];
          for (double& v : a)
            v = uniform(-1.5e7, 2e6);
          const double s1 = principal_stresses(a[0], a[1], a[2], s)[0];
          if (s1 > 0)
            for (double& v : a)
              v *= level * s.tensile_strength / s1;
          const double w = std::pow(10.0, uniform(-6, 0));
          ASSERT_TRUE(!screen.may_fail(a[0], a[1], a[2]) || screen.may_fail_wide(a[0], a[1], a[2]));
          any_wide = any_wide || screen.may_fail_wide(a[0], a[1], a[2]);
          for (int k = 0; k < 3; ++k)
            sum[k] += w * a[k];
          w_sum += w;
        }
        const bool mean_may = screen.may_fail(sum[0] / w_sum, sum[1] / w_sum, sum[2] / w_sum);
        n_mean_true += mean_may;
        if (!any_wide) {
          ++n_quiet;
          ASSERT_FALSE(mean_may) << i;
        }
      }
    }
  EXPECT_GT(n_quiet, 10000);
  EXPECT_GT(n_mean_true, 10000);
}
// Requirement: the block test of the force pass (the wide excess at the eight corners of the
// box of a block's stresses, below minus its round-off) shall never pass a box that holds a
// stress the narrow screen passes: random boxes (tension to compression, narrow and wide),
// random stresses inside each; and it shall pass most boxes well inside the criteria.
TEST(FailureCriteria, BoxTestNeverPassesANearStress) {
  long n_passed = 0, n_boxes = 0;
  for (bool plane_strain : {true, false})
    for (double phi : {0.0, 30.0, 50.0}) {
      const Strength s = rock_strength(plane_strain, phi);
      const MeanScreen screen(s);
      for (int i = 0; i < 20000; ++i, ++n_boxes) {
        double lo[3], hi[3];
        const double width = std::pow(10.0, uniform(2, 6.5)); // [Pa]
        for (int k = 0; k < 3; ++k) {
          lo[k] = uniform(-1.2e7, 1.2e6);
          hi[k] = lo[k] + (k == 2 ? 0.5 : 1.0) * width * uniform(0, 1);
        }
        double box = -INFINITY;
        for (int c = 0; c < 8; ++c)
          box = std::max(box, screen.wide_excess(c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1],
                                                 c & 4 ? hi[2] : lo[2]));
        const double size =
            std::max(-lo[0], hi[0]) + std::max(-lo[1], hi[1]) + std::max(-lo[2], hi[2]);
        if (!(box <= -screen.round_off(size))) continue;
        ++n_passed;
        for (int j = 0; j < 20; ++j) {
          const double a = uniform(lo[0], hi[0]), b = uniform(lo[1], hi[1]),
                       c = uniform(lo[2], hi[2]);
          ASSERT_FALSE(screen.may_fail_wide(a, b, c)) << i;
          ASSERT_FALSE(screen.may_fail(a, b, c)) << i;
        }
      }
    }
  EXPECT_GT(n_passed, n_boxes / 5);
  EXPECT_LT(n_passed, n_boxes - n_boxes / 5);
}
} // namespace
} // namespace psm::solver

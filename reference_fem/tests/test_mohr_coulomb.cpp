// The single-point stress driver of the Mohr-Coulomb / tension cut-off return mapping.
#include "reference_fem/src/mohr_coulomb.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace psm::reference_fem {
namespace {

MohrCoulombParameters ucs_rock() {
  MohrCoulombParameters
      p; // docs/cases.md, ucs-compression: c = 3 MPa, phi = 30 deg, sigma_t = 1 MPa
  p.cohesion = 3e6;
  p.friction_angle = 30.0;
  p.dilation_angle = 30.0;
  p.tensile_strength = 1e6;
  return p;
}

std::array<double, 3> principal(const Vec4& s) {
  const double m = 0.5 * (s[0] + s[1]), r = std::hypot(0.5 * (s[0] - s[1]), s[3]);
  return {m + r, m - r, s[2]};
}

// The uniaxial compressive strength of the face: 2 c cos(phi) / (1 - sin(phi)) = 10.392 MPa.
TEST(MohrCoulomb, UniaxialStrengthLiesOnTheFace) {
  const MohrCoulomb mc(ucs_rock());
  const double sigma_c = 2.0 * 3e6 * std::tan((45.0 + 15.0) * std::numbers::pi / 180.0);
  const auto f = mc.yield_values({0.0, -0.5 * sigma_c, -sigma_c});
  // shall put uniaxial compression sigma_c on the Mohr-Coulomb plane (0, 2), to 1e-12 relative
  EXPECT_NEAR(f[1], 0.0, 1e-12 * sigma_c);
  EXPECT_NEAR(sigma_c, 10.392e6, 0.001e6);
}

struct Sample {
  Vec4 strain;
  StressUpdate u;
};

// Random strains in every direction and at several magnitudes, with an out-of-plane strain (as a
// plastic zz strain would give), so that every region is reached.
std::vector<Sample> drive(const MohrCoulomb& mc, int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::vector<Sample> out;
  for (int k = 0; k < n; ++k) {
    const double mag = std::pow(10.0, -5.0 + 3.0 * (k % 7) / 6.0);
    Vec4 e = {g(rng), g(rng), g(rng), g(rng)};
    const double norm = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
    for (double& v : e)
      v *= mag / norm;
    if (k % 11 == 0) e = {mag, mag, mag, 0.0};        // hydrostatic tension: the apex
    if (k % 13 == 0) e = {mag, mag, -0.2 * mag, 0.0}; // the cut-off edge sigma_1 = sigma_2
    out.push_back({e, mc.update(e, {0, 0, 0, 0})});
  }
  return out;
}

TEST(MohrCoulomb, ReturnedStressLiesOnTheYieldSurface) {
  const MohrCoulomb mc(ucs_rock());
  std::map<Region, int> hits;
  for (const Sample& s : drive(mc, 20000)) {
    hits[s.u.region]++;
    const auto p = principal(s.u.stress);
    const double scale = std::max({3e6, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    const auto f = mc.yield_values(p);
    double fmax = -1e300;
    for (double v : f)
      fmax = std::max(fmax, v);
    // shall return an admissible stress: every f <= 1e-10 relative
    ASSERT_LE(fmax, 1e-10 * scale) << to_string(s.u.region);
    // shall return onto the surface: the largest f is 0 within 1e-10 relative
    if (s.u.region != Region::elastic) {
      ASSERT_NEAR(fmax, 0.0, 1e-10 * scale) << to_string(s.u.region);
    }
  }
  // shall reach every region: face, both edges, the cut-off, its edge and corners, the apex
  for (Region r : {Region::elastic, Region::face, Region::edge_compression, Region::edge_extension,
                   Region::tension, Region::tension_edge, Region::tension_corner, Region::apex})
    EXPECT_GT(hits[r], 0) << to_string(r);
}

TEST(MohrCoulomb, ConsistentTangentMatchesFiniteDifferences) {
  const MohrCoulomb mc(ucs_rock());
  std::map<Region, int> checked;
  for (const Sample& s : drive(mc, 3000)) {
    double emax = 0.0;
    for (double v : s.strain)
      emax = std::max(emax, std::abs(v));
    const double h = 1e-7 * emax;
    Mat4 fd{};
    bool same_region = true;
    for (int j = 0; j < 4; ++j) {
      Vec4 ep = s.strain, em = s.strain;
      ep[j] += h;
      em[j] -= h;
      const StressUpdate up = mc.update(ep, {0, 0, 0, 0}), um = mc.update(em, {0, 0, 0, 0});
      same_region = same_region && up.region == s.u.region && um.region == s.u.region;
      for (int i = 0; i < 4; ++i)
        fd[i][j] = (up.stress[i] - um.stress[i]) / (2 * h);
    }
    if (!same_region) continue; // too near a region boundary, where the tangent jumps
    double dmax = mc.elastic_tangent()[0][0], err = 0.0; // the apex tangent is 0
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        dmax = std::max(dmax, std::abs(s.u.tangent[i][j]));
        err = std::max(err, std::abs(s.u.tangent[i][j] - fd[i][j]));
      }
    // shall give the consistent tangent: |D - D_fd| <= 1e-6 max(|D|, lambda + 2 mu)
    ASSERT_LE(err, 1e-6 * dmax) << to_string(s.u.region);
    checked[s.u.region]++;
  }
  for (Region r : {Region::elastic, Region::face, Region::edge_compression, Region::edge_extension,
                   Region::tension, Region::tension_corner})
    EXPECT_GT(checked[r], 0) << to_string(r);
}

TEST(MohrCoulomb, PlasticStrainGivesTheReturnedStress) {
  const MohrCoulomb mc(ucs_rock());
  const Mat4 d = mc.elastic_tangent();
  for (const Sample& s : drive(mc, 500)) {
    Vec4 sig{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        sig[i] += d[i][j] * (s.strain[j] - s.u.plastic_strain[j]);
    // shall keep stress = D (strain - plastic strain), to 1e-9 relative
    for (int i = 0; i < 4; ++i)
      ASSERT_NEAR(sig[i], s.u.stress[i], 1e-9 * (3e6 + std::abs(sig[i])));
  }
}

// Linear softening of c and sigma_t: the same checks from a softened state (kappa_old > 0).
TEST(MohrCoulomb, SofteningReturnAndTangent) {
  MohrCoulombParameters p = ucs_rock();
  p.cohesion_softening = 1e9; // c drops by 1 MPa per 1e-3 of accumulated multiplier
  p.tensile_softening = 1e9;
  const MohrCoulomb mc(p);
  std::map<Region, int> checked;
  int n_softened = 0;
  const std::vector<Sample> samples = drive(MohrCoulomb(ucs_rock()), 4000);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vec4& e = samples[k].strain;
    const double ks = 1e-3 * (k % 5) * 0.4, kt = 1e-4 * (k % 3) * 0.4;
    const StressUpdate u = mc.update(e, {0, 0, 0, 0}, ks, kt);
    const auto pr = principal(u.stress);
    const double scale = std::max({3e6, std::abs(pr[0]), std::abs(pr[1]), std::abs(pr[2])});
    double fmax = -1e300;
    for (double v : mc.yield_values(pr, u.kappa_shear, u.kappa_tension))
      fmax = std::max(fmax, v);
    // shall return onto the softened surface (updated kappa): max f = 0 within 1e-10 relative
    ASSERT_LE(fmax, 1e-10 * scale);
    if (u.region != Region::elastic) {
      ASSERT_NEAR(fmax, 0.0, 1e-10 * scale) << to_string(u.region);
      // shall only soften: kappa never decreases
      ASSERT_GE(u.kappa_shear, ks);
      ASSERT_GE(u.kappa_tension, kt);
      if (u.kappa_shear > ks || u.kappa_tension > kt) ++n_softened;
    }
    double emax = 0.0;
    for (double v : e)
      emax = std::max(emax, std::abs(v));
    const double h = 1e-7 * emax;
    bool same = true;
    double err = 0.0;
    for (int j = 0; j < 4; ++j) {
      Vec4 ep = e, em = e;
      ep[j] += h;
      em[j] -= h;
      const StressUpdate up = mc.update(ep, {0, 0, 0, 0}, ks, kt);
      const StressUpdate um = mc.update(em, {0, 0, 0, 0}, ks, kt);
      // the softened-to-residual switch is a kink too
      same = same && up.region == u.region && um.region == u.region &&
             (up.kappa_shear > ks) == (u.kappa_shear > ks) &&
             std::abs(3e6 - 1e9 * up.kappa_shear) > 1e3 &&
             std::abs(3e6 - 1e9 * um.kappa_shear) > 1e3 &&
             std::abs(1e6 - 1e9 * up.kappa_tension) > 1e3 &&
             std::abs(1e6 - 1e9 * um.kappa_tension) > 1e3 &&
             (up.kappa_tension > kt) == (u.kappa_tension > kt);
      for (int i = 0; i < 4; ++i)
        err = std::max(err, std::abs(u.tangent[i][j] - (up.stress[i] - um.stress[i]) / (2 * h)));
    }
    if (!same) continue;
    // shall give the consistent softening tangent: within 1e-6 of the elastic stiffness
    ASSERT_LE(err, 1e-6 * mc.elastic_tangent()[0][0])
        << to_string(u.region) << " strain " << e[0] << " " << e[1] << " " << e[2] << " " << e[3]
        << " ks " << ks << " kt " << kt << " kappa " << u.kappa_shear << " " << u.kappa_tension
        << " stress " << u.stress[0] << " " << u.stress[1] << " " << u.stress[2] << " "
        << u.stress[3] << " D00 " << u.tangent[0][0] << " D11 " << u.tangent[1][1];
    checked[u.region]++;
  }
  EXPECT_GT(n_softened, 100);
  for (Region r : {Region::face, Region::edge_compression, Region::tension})
    EXPECT_GT(checked[r], 0) << to_string(r);
}

TEST(MohrCoulomb, BadParametersAreRejected) {
  MohrCoulombParameters p = ucs_rock();
  p.friction_angle = 95.0;
  // shall refuse a friction angle outside [0, 90)
  EXPECT_THROW(MohrCoulomb{p}, std::invalid_argument);
}

} // namespace
} // namespace psm::reference_fem

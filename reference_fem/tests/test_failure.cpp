// The FEM reference's failure models on whole cases: Mohr-Coulomb (ucs-compression) and Rankine
// brittle failure by sequentially linear analysis (tension-bar).
#include "common/cases/case_spec.h"
#include "reference_fem/src/fem_problem.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace psm::reference_fem {
namespace {

cases::CaseSpec load(const std::string& name, const std::vector<cases::Override>& o = {}) {
  return cases::load_case(std::string(PSM_CASES_DIR) + "/" + name + ".yaml", o, {});
}

// docs/cases.md, ucs-compression: sigma_c = 2 c tan(45 deg + phi / 2), c = 3 MPa, phi = 30 deg.
const double kSigmaC = 2.0 * 3e6 * std::tan(60.0 * std::numbers::pi / 180.0);

double ucs_peak(const std::vector<cases::Override>& o) {
  FemProblem p(load("ucs-compression", o));
  p.run();
  // shall follow the curve through the peak: the last point is past the peak displacement
  EXPECT_GT(p.curve().back().displacement, p.summary().number("displacement_at_peak") * 1.001);
  // shall converge quadratically: few Newton iterations per increment, no cutback needed
  EXPECT_LE(p.summary().number("max_newton_iterations_per_increment"), 8.0);
  return p.summary().number("peak_stress");
}

TEST(FemMohrCoulomb, UcsPeakQuick) {
  const double peak = ucs_peak({{"particles.spacing", "0.005"}, {"loading.increments", "40"}});
  // shall give the Mohr-Coulomb uniaxial strength 2c tan(45 + phi/2) = 10.392 MPa within 0.5 %
  EXPECT_NEAR(peak, kSigmaC, 0.005 * kSigmaC);
}

TEST(FemMohrCoulomb, UcsPeakIndependentOfTheLoadStep) {
  const double coarse = ucs_peak({{"particles.spacing", "0.01"}, {"loading.increments", "20"}});
  const double fine = ucs_peak({{"particles.spacing", "0.01"}, {"loading.increments", "80"}});
  // shall give the same peak with a 4x smaller load increment, within 0.1 %
  EXPECT_NEAR(coarse, fine, 1e-3 * fine);
}

TEST(FemMohrCoulomb, UcsPeakFull) {
  const double peak = ucs_peak({});
  // shall give 10.392 MPa within 0.5 % on the case's own mesh (h = 1.4 mm)
  EXPECT_NEAR(peak, kSigmaC, 0.005 * kSigmaC);
}

TEST(FemMohrCoulomb, UcsSofteningKeepsThePeakAndDrops) {
  FemProblem p(load("ucs-compression", {{"particles.spacing", "0.01"},
                                        {"loading.increments", "100"},
                                        {"fem.cohesion_softening_modulus", "1e9"}}));
  p.run();
  const double peak = p.summary().number("peak_stress");
  // shall keep the strength 10.392 MPa (0.5 %) with linear cohesion softening
  EXPECT_NEAR(peak, kSigmaC, 0.005 * kSigmaC);
  // shall follow the softening branch: the last force is below 90 % of the peak
  EXPECT_LT(std::abs(p.curve().back().force), 0.9 * std::abs(p.summary().number("peak_force")));
}

// tension-bar: F_peak = sigma_t W t = 3 MPa x 0.025 m x 1 m = 75 kN.
constexpr double kBarPeak = 3e6 * 0.025 * 1.0;

TEST(FemRankine, TensionBarPeakAndDrop) {
  FemProblem p(load("tension-bar"));
  p.run();
  // shall reach the peak force sigma_t A within 1 %
  EXPECT_NEAR(p.summary().number("peak_force"), kBarPeak, 0.01 * kBarPeak);
  // shall follow the brittle drop: the last force is below 5 % of the peak
  EXPECT_LT(std::abs(p.curve().back().force), 0.05 * kBarPeak);
  EXPECT_GT(p.summary().number("n_open_cracks"), 0.0);
}

// Regression (issue: baselines that depend on the machine's BLAS): under uniform stress every
// triangle reaches sigma_t at the same load factor, so round-off (UMFPACK on the reference BLAS
// or on OpenBLAS) picked the first crack. The rule of docs/failure.md picks the lowest index.
TEST(FemRankine, UniformStressTieBrokenByTheLowestIndex) {
  FemProblem p(load("tension-bar"));
  p.run();
  const mesh::Mesh& m = p.mesh();
  double cx = 0.0, cy = 0.0;
  for (int v : m.triangles[0])
    cx += m.points[v].x / 3, cy += m.points[v].y / 3;
  // shall crack triangle 0 first (all triangles tie within 1e-9)
  EXPECT_NEAR(p.summary().number("first_crack_x"), cx, 1e-12);
  EXPECT_NEAR(p.summary().number("first_crack_y"), cy, 1e-12);
  // shall give the same events when the load is scaled by 1 + 1e-12 (round-off-sized change)
  FemProblem q(load("tension-bar", {{"boundary_conditions.2.vy", "0.0000200000000000200"}}));
  q.run();
  EXPECT_EQ(q.summary().number("sla_events"), p.summary().number("sla_events"));
  EXPECT_EQ(q.summary().number("first_crack_x"), p.summary().number("first_crack_x"));
  EXPECT_NEAR(q.summary().number("sla_last_load_factor"),
              p.summary().number("sla_last_load_factor"), 1e-9);
}

TEST(FemRankine, CrackBandTeethKeepThePeak) {
  FemProblem p(
      load("tension-bar", {{"material.tensile_fracture_energy", "50"}, {"fem.sla_teeth", "5"}}));
  p.run();
  // shall keep the peak sigma_t A (1 %) with a crack-band saw-tooth law (G_ft = 50 J/m^2)
  EXPECT_NEAR(p.summary().number("peak_force"), kBarPeak, 0.01 * kBarPeak);
}

TEST(FemRankine, SamePeakWithASmallerLoadStep) {
  // The cut-off as incremental plasticity (Newton): the same peak for 20 and 80 increments as the
  // sequentially linear analysis, which has no load step at all.
  const auto peak = [](const char* n) {
    FemProblem p(load("tension-bar", {{"fem.failure_model", "mohr-coulomb"},
                                      {"loading.increments", n},
                                      {"loading.stop_after_drop", "0"}}));
    p.run();
    return p.summary().number("peak_force");
  };
  const double coarse = peak("20"), fine = peak("80");
  // shall give sigma_t A within 1 % for both load steps
  EXPECT_NEAR(coarse, kBarPeak, 0.01 * kBarPeak);
  EXPECT_NEAR(fine, kBarPeak, 0.01 * kBarPeak);
}

TEST(FemRankine, ZeroStrengthIsRefused) {
  FemProblem p(load("tension-bar", {{"material.tensile_strength", "0"}}));
  try {
    p.run();
    ADD_FAILURE() << "no error";
  } catch (const cases::CaseError& e) {
    // shall refuse sigma_t = 0 for the Rankine model, naming material.tensile_strength
    EXPECT_EQ(e.key(), "material.tensile_strength") << e.what();
  }
}

} // namespace
} // namespace psm::reference_fem

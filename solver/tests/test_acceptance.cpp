// Issue acceptance on the real case files (cases/): Table 1 with the exact calibration, the
// elastic-block comparison, and explicit against static.
#include "solver/drivers/run_case.h"

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

io::Summary run(const std::string& file, std::vector<cases::Override> overrides) {
  const std::string path = std::string(PSM_CASES_DIR) + "/" + file;
  CaseRun r(cases::load_case(path, overrides, solver_registries()), "");
  r.run();
  return r.summary();
}

// Requirement: with the exact calibration E2 and nu2 shall be reproduced within 1e-6 on all five
// distributions (five-distributions, h = 5 mm; exact E2 = E/(1 - nu^2) = 40.1225 GPa, nu2 =
// 0.29870).
TEST(Acceptance, ExactCalibrationReproducesE2AndNu2OnEveryDistribution) {
  for (const char* d : {"hex", "grid", "mesh", "packed", "jitter"}) {
    const io::Summary s = run("five-distributions.yaml", {{"particles.distribution", d}});
    EXPECT_LT(s.number("E2_error"), 1e-6) << d;
    EXPECT_LT(s.number("nu2_error"), 1e-6) << d;
    EXPECT_NEAR(s.number("E2_exact"), 40.1225e9, 0.0001e9); // 38 GPa / 0.9471
    EXPECT_NEAR(s.number("nu2_exact"), 0.29870, 1e-5);
  }
}

// Requirement: damped explicit shall agree with static within 1e-4 relative (five-distributions,
// h = 5 mm, local damping).
TEST(Acceptance, ExplicitAgreesWithStaticOnEveryDistribution) {
  for (const char* d : {"hex", "grid", "mesh", "packed", "jitter"}) {
    const io::Summary s = run("five-distributions.yaml",
                              {{"particles.distribution", d}, {"solver.method", "explicit"}});
    EXPECT_LT(s.number("explicit_vs_static"), 1e-4) << d;
  }
}

// Requirement: on elastic-block (190 triangles, 115 particles) the exact calibration shall equal
// the CST FEM on the same mesh to round-off; Eq. 15/16 shall differ (the side half triangles are
// 30-60-90, where Eq. 16 is approximate).
TEST(Acceptance, ElasticBlockMatchesTheCst) {
  const io::Summary exact = run("elastic-block.yaml", {});
  EXPECT_EQ(exact.number("n_triangles"), 190);
  EXPECT_EQ(exact.number("n_particles"), 115);
  EXPECT_LT(exact.number("ux_max_diff_rel"), 1e-10);
  const io::Summary paper = run("elastic-block.yaml", {{"model.calibration", "paper"}});
  EXPECT_GT(paper.number("ux_max_diff_rel"), 1e-4);
}

} // namespace
} // namespace psm::solver

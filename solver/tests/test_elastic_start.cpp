// The elastic start of the quasi-static explicit driver (elastic_start.h) on the snap-back bar
// (cases/hard-snap-back.yaml), whose answer is known by hand: a 25 mm x 400 mm bar on rollers,
// pulled at v = 2.5 mm/s, plane strain, E2 = E / (1 - nu^2) = 38 GPa / 0.9471 = 40.1225 GPa,
// sigma_t = 3 MPa. Until the first break the stress is uniform and uniaxial (the CST is exact),
// so the force is F = k delta with k = E2 W t / H = 40.1225e9 x 0.025 / 0.4 = 2.5077e9 N/m, the
// first edge fails at delta1 = sigma_t H / E2 = 29.9 um, i.e. at t1 = delta1 / v = 11.963 ms, and
// the peak is sigma_t W t = 75 kN.
#include "solver/drivers/run_case.h"

#include <cmath>

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

constexpr double kE2 = 38.0e9 / (1.0 - 0.23 * 0.23);
constexpr double kW = 0.025, kH = 0.4, kV = 2.5e-3, kSigmaT = 3.0e6;

CaseRun bar(const std::string& fraction) {
  return CaseRun(cases::load_case(std::string(PSM_CASES_DIR) + "/hard-snap-back.yaml",
                                  {{"loading.elastic_start", fraction}, {"solver.threads", "1"}},
                                  solver_registries()),
                 "");
}

// Requirement: the elastic start shall find the first-failure time of the intact model's static
// path, t1 = sigma_t H / (E2 v) = 11.963 ms on the bar, to 1e-9, and start the explicit steps
// at 0.9 t1 on the step grid.
TEST(ElasticStart, FindsTheFirstFailureTimeOfTheStaticPath) {
  CaseRun r = bar("0.9");
  r.run();
  const io::Summary& s = r.summary();
  const double t1 = kSigmaT * kH / (kE2 * kV);
  EXPECT_NEAR(s.number("first_failure_time_static"), t1, 1e-9 * t1);
  const double dt = s.number("explicit_time_step");
  EXPECT_LE(s.number("elastic_start_time"), 0.9 * t1);
  EXPECT_GT(s.number("elastic_start_time"), 0.9 * t1 - dt);
}

// Requirement: a run from the elastic start shall stay on the static path F = k delta until the
// first break (to 1e-4 of the force: the start is in equilibrium and moves at the quasi-static
// velocity, so no start-up wave; measured 1.3e-9, and from rest up to 1.6 % of the peak), reach the
// bar's peak 75 kN within 0.5 %, and take fewer than a quarter of the steps to the first break that
// a run from rest needs (t1 / dt).
TEST(ElasticStart, StaysOnTheStaticPathAndReachesThePeakInAQuarterOfTheSteps) {
  CaseRun r = bar("0.9");
  r.run();
  const io::Summary& s = r.summary();
  const double k = kE2 * kW / kH;
  int n_checked = 0;
  for (const io::CurvePoint& p : r.quasi_static().curve) {
    if (p.broken > 0) break;
    EXPECT_NEAR(p.force, k * p.displacement, 1e-4 * k * p.displacement + 1e-9) << "time " << p.time;
    ++n_checked;
  }
  EXPECT_GT(n_checked, 150); // the static part (0 ... 0.9 t1) and the explicit one to the break
  EXPECT_NEAR(s.number("peak_force"), kSigmaT * kW, 0.005 * kSigmaT * kW);
  const double t1 = kSigmaT * kH / (kE2 * kV);
  const QuasiStaticResult& qs = r.quasi_static();
  ASSERT_FALSE(qs.breaks.empty());
  EXPECT_LT(qs.breaks.front().step, 0.25 * t1 / s.number("explicit_time_step"));
  EXPECT_TRUE(qs.stopped_after_drop);
}

// Requirement: from rest (elastic_start 0) the same bar shall leave the static path by more
// than 1e-4 before the first break (the check above can fail), and its first break shall come
// after t1 / dt steps at the least.
TEST(ElasticStart, FromRestTheStartUpWaveLeavesTheStaticPath) {
  CaseRun r = bar("0");
  r.run();
  const double k = kE2 * kW / kH;
  double worst = 0.0;
  for (const io::CurvePoint& p : r.quasi_static().curve)
    if (p.broken == 0 && p.displacement > 0.0)
      worst = std::max(worst, std::abs(p.force - k * p.displacement) / (k * p.displacement));
  EXPECT_GT(worst, 1e-4);
  const double t1 = kSigmaT * kH / (kE2 * kV);
  ASSERT_FALSE(r.quasi_static().breaks.empty());
  EXPECT_GT(r.quasi_static().breaks.front().step,
            0.9 * t1 / r.summary().number("explicit_time_step"));
}

} // namespace
} // namespace psm::solver

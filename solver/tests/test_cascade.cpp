// The sequential cascade of the explicit driver (loading.cascade, docs/failure.md "Cascade") on
// the snap-back bar (cases/hard-snap-back.yaml): under a uniform stress every edge across the
// bar meets the criterion in the same step, so the simultaneous rule breaks many at once, while
// the sequential one breaks one edge a step, the most critical (ties: the lowest edge index, as
// the event-driven driver), and the next only once the hold reached equilibrium. (The bar's
// first edge is a tie: the rate-free driver's choice there is decided by its 1e-12 ground
// springs, so the order is compared on the dog-bone.)
#include "solver/drivers/run_case.h"

#include <set>

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

CaseRun bar(std::vector<cases::Override> extra) {
  std::vector<cases::Override> o = {{"solver.threads", "1"}, {"loading.elastic_start", "0.9"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return CaseRun(
      cases::load_case(std::string(PSM_CASES_DIR) + "/hard-snap-back.yaml", o, solver_registries()),
      "");
}

// Requirement: the simultaneous cascade shall break several edges in the step the uniform
// stress reaches the criterion (the check below can tell the two rules apart).
TEST(Cascade, SimultaneousBreaksTheUniformBarManyEdgesAtOnce) {
  CaseRun r = bar({{"loading.rate_control", "servo"}});
  r.run();
  const std::vector<BreakEvent>& breaks = r.quasi_static().breaks;
  ASSERT_GT(breaks.size(), 1u);
  EXPECT_EQ(breaks[0].step, breaks[1].step);
}

// Requirement: the sequential cascade shall break at most one edge a step and reach the bar's
// peak sigma_t W t = 75 kN within 0.5 % and the drop below 5 % of it.
TEST(Cascade, SequentialBreaksOneEdgeAStep) {
  CaseRun r = bar({{"loading.rate_control", "servo"}, {"loading.cascade", "sequential"}});
  r.run();
  const QuasiStaticResult& qs = r.quasi_static();
  ASSERT_GT(qs.breaks.size(), 1u);
  std::set<long> steps;
  for (const BreakEvent& b : qs.breaks)
    EXPECT_TRUE(steps.insert(b.step).second) << "two breaks in step " << b.step;
  EXPECT_NEAR(qs.peak_force, 75e3, 0.005 * 75e3);
  EXPECT_TRUE(qs.stopped_after_drop);
}

// Requirement: on the dog-bone (h = 4 mm, where the stress is not uniform, so the order of the
// breaks is decided by the method, not by a tie) the sequential cascade at servo 1e-4 shall break
// the first fourteen edges of the event-driven driver in its order, with either particle
// numbering (the explicit run's global sums, and so its servo's decisions, round differently).
// Measured: the same fourteen with both. Regression: at servo 1e-3 the fifth to eleventh breaks
// agreed with the Hilbert-curve numbering only (edges 572 and 577 within the servo's resolution),
// an order decided by round-off.
TEST(Cascade, SequentialBreaksTheDogboneInTheRateFreeOrder) {
  const std::string file = std::string(PSM_CASES_DIR) + "/dogbone-tension.yaml";
  const std::vector<cases::Override> common = {
      {"sweeps", "[]"}, {"particles.spacing", "0.004"}, {"solver.threads", "1"}};
  std::vector<cases::Override> ev = common;
  ev.push_back({"solver.method", "event-driven"});
  CaseRun rate_free(cases::load_case(file, ev, solver_registries()), "");
  rate_free.run();
  const std::vector<BreakEvent>& b = rate_free.event_driven().events;
  ASSERT_GE(b.size(), 14u);
  for (const char* numbering : {"hilbert", "hilbert-points"}) {
    std::vector<cases::Override> seq = common;
    for (const cases::Override& o :
         std::vector<cases::Override>{{"loading.rate_control", "servo"},
                                      {"loading.servo_tolerance", "1e-4"},
                                      {"loading.cascade", "sequential"},
                                      {"loading.elastic_start", "0.9"},
                                      {"particles.renumbering", numbering}})
      seq.push_back(o);
    CaseRun explicit_run(cases::load_case(file, seq, solver_registries()), "");
    explicit_run.run();
    const std::vector<BreakEvent>& a = explicit_run.quasi_static().breaks;
    ASSERT_GE(a.size(), 14u) << numbering;
    for (size_t k = 0; k < 14; ++k)
      EXPECT_EQ(a[k].edge, b[k].edge) << numbering << ": break " << k + 1;
  }
}

} // namespace
} // namespace psm::solver

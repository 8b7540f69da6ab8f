// The explicit driver's smoothed force (force_window.h) on signals whose answer is known.
#include "solver/integrators/force_window.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

// Requirement: on a ramp the mean over a full window shall lag by exactly half the window
// ((n - 1) / 2 steps; 1e-9 relative), also after many windows (the running sum is re-formed
// every window); n = 1 returns the force itself.
TEST(ForceWindow, LagsARampByHalfTheWindow) {
  ForceWindow w(50), raw(1);
  for (long k = 0; k < 20000; ++k) {
    const double f = 3.0e4 + 7.5 * static_cast<double>(k);
    const double m = w.add(f);
    ASSERT_EQ(raw.add(f), f);
    if (k >= 49) {
      ASSERT_NEAR(m, f - 7.5 * 24.5, 1e-9 * f) << k;
    }
  }
}

// Requirement: a window of the oscillation's period shall cancel it: a 10 % oscillation on a
// constant force leaves less than 1e-9 of the force, where the per-step force keeps all of it.
TEST(ForceWindow, CancelsAnOscillationOfTheWindowsPeriod) {
  const long n = 200;
  ForceWindow w(n), raw(1);
  double worst = 0.0, worst_raw = 0.0;
  for (long k = 0; k < 4000; ++k) {
    const double f = 5e4 + 5e3 * std::sin(2.0 * std::numbers::pi * static_cast<double>(k) / n);
    const double m = w.add(f), r = raw.add(f);
    if (k < n) continue;
    worst = std::max(worst, std::abs(m - 5e4) / 5e4);
    worst_raw = std::max(worst_raw, std::abs(r - 5e4) / 5e4);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(worst_raw, 0.099);
}

} // namespace
} // namespace psm::solver

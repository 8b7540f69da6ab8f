// The event rule shared by both solvers' sequentially linear analyses (common/model/events.h).
#include "common/model/events.h"

#include <limits>

#include <gtest/gtest.h>

namespace psm::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Requirement: the critical event shall be the smallest load factor; factors within a relative
// 1e-9 of it tie, and a tie goes to the lowest index, whatever the round-off.
TEST(Events, SmallestFactorWithTiesToTheLowestIndex) {
  EXPECT_EQ(critical_event({3.0, 2.0, 5.0}), 1u);
  EXPECT_EQ(critical_event({2.0 * (1 + 5e-10), 2.0, 5.0}), 0u); // a tie: lowest index
  EXPECT_EQ(critical_event({2.0 * (1 + 5e-9), 2.0, 5.0}), 1u);  // not a tie
  EXPECT_EQ(critical_event({1.0, 1.0, 1.0}), 0u);
  // the same winner when the round-off moves the smallest around
  for (int k = 0; k < 3; ++k) {
    std::vector<double> f(3, 7.0);
    f[k] *= 1.0 - 1e-14;
    EXPECT_EQ(critical_event(f), 0u);
  }
}

// Requirement: candidates that cannot fail (infinite or negative factors) shall never be
// critical, one that fails at once (factor 0) shall; with none left the result shall be the size.
TEST(Events, OnlyFiniteNonNegativeFactorsCount) {
  EXPECT_EQ(critical_event({kInf, -1.0, 4.0}), 2u);
  EXPECT_EQ(critical_event({kInf, 0.0, -1.0, 4.0}), 1u);
  EXPECT_EQ(critical_event({kInf, kInf}), 2u);
  EXPECT_EQ(critical_event({}), 0u);
}

} // namespace
} // namespace psm::model

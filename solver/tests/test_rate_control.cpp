// The quasi-static driver's rate control (rate_control.h) on its own, without an integrator:
// the fixed rate's step count and holds after a break, the servo's factor (halved above the
// tolerance, grown by 1.25 below a quarter of it, 0 from a break until the ratio is below it),
// and the refusal of a fixed rate that needs more than max_steps.
#include "solver/drivers/quasi_static.h"
#include "solver/drivers/rate_control.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

QuasiStaticOptions options(model::RateControl rc) {
  QuasiStaticOptions o;
  o.rate_control = rc;
  o.duration = 1.0;
  o.max_steps = 100;
  o.curve_points = 5;
  o.servo_tolerance = 1e-2;
  o.servo_interval = 1;
  return o;
}

TEST(RateControl, FixedMovesEveryStepAndHoldsAfterABreakUntilBalanced) {
  QuasiStaticOptions o = options(model::RateControl::fixed);
  o.hold_tolerance = 1e-3;
  RateController rate(o, 0.1); // 10 steps
  const auto never = [] { return 1.0; };
  long step = 0, samples = 0;
  for (; step < 3; ++step) {
    EXPECT_EQ(rate.begin_step(), 0.1);
    EXPECT_FALSE(rate.end_step(step + 1, 0, never).has_value()); // the speed never changes
    samples += rate.take_sample();
  }
  EXPECT_DOUBLE_EQ(rate.loading_time(), 0.3);
  rate.begin_step();
  rate.end_step(++step, 1, never); // a break: the next steps hold
  EXPECT_TRUE(rate.take_sample()); // the fourth moved step: a point (every second one)
  ++samples;
  double ratio = 1.0;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(rate.begin_step(), 0.0);
    EXPECT_TRUE(rate.held());
    EXPECT_TRUE(rate.needs_ratio(++step));
    EXPECT_FALSE(rate.take_sample()); // a held step gives no point
    rate.end_step(step, 0, [&] { return ratio; });
    ratio = k == 2 ? 1e-4 : ratio; // balanced at the fourth held step
  }
  EXPECT_DOUBLE_EQ(rate.loading_time(), 0.4);
  while (!rate.finished()) {
    EXPECT_EQ(rate.begin_step(), 0.1);
    rate.end_step(++step, 0, never);
    samples += rate.take_sample();
  }
  EXPECT_EQ(step, 14); // 10 moved, 4 held
  EXPECT_DOUBLE_EQ(rate.loading_time(), 1.0);
  EXPECT_EQ(samples, 5); // every second moved step of 10
  EXPECT_NO_THROW(rate.check_complete(step, false));
}

TEST(RateControl, ServoHalvesGrowsAndHoldsFromABreak) {
  RateController rate(options(model::RateControl::servo), 0.01);
  double ratio = 0.0;
  const auto r = [&] { return ratio; };
  rate.begin_step();
  ratio = 0.02; // above the tolerance: halved
  EXPECT_EQ(rate.end_step(1, 0, r), 0.5);
  EXPECT_EQ(rate.begin_step(), 0.005);
  ratio = 0.005; // between a quarter of it and it: kept
  EXPECT_FALSE(rate.end_step(2, 0, r).has_value());
  rate.begin_step();
  EXPECT_EQ(rate.end_step(3, 2, r), 0.0); // a break: a hold
  EXPECT_EQ(rate.begin_step(), 0.0);
  EXPECT_TRUE(rate.held());
  ratio = 0.02; // not balanced: the hold goes on
  EXPECT_FALSE(rate.end_step(4, 0, r).has_value());
  EXPECT_EQ(rate.begin_step(), 0.0);
  ratio = 0.001; // balanced: the speed before the hold
  EXPECT_EQ(rate.end_step(5, 0, r), 0.5);
  rate.begin_step();
  EXPECT_EQ(rate.end_step(6, 0, r), 0.625); // below a quarter of the tolerance: x 1.25
  EXPECT_EQ(rate.min_speed(), 0.5);
  ratio = 1.0;
  double speed = 0.625;
  for (long step = 7; step < 30; ++step) {
    rate.begin_step();
    if (const std::optional<double> s = rate.end_step(step, 0, r)) speed = *s;
  }
  EXPECT_EQ(speed, 1e-3); // halved down to the slowest loading, never 0
  EXPECT_EQ(rate.min_speed(), 1e-3);
  // 100 steps cannot move the rest of the loading at this speed: the servo says so.
  EXPECT_THROW(rate.check_complete(100, false), std::invalid_argument);
  EXPECT_NO_THROW(rate.check_complete(100, true)); // stopped after the drop: complete
}

TEST(RateControl, FixedRateNeedingMoreThanMaxStepsIsRefused) {
  const QuasiStaticOptions o = options(model::RateControl::fixed);
  EXPECT_THROW(RateController(o, 1e-3), std::invalid_argument); // 1000 steps > 100
  EXPECT_NO_THROW(RateController(options(model::RateControl::servo), 1e-3));
}

} // namespace
} // namespace psm::solver

#pragma once
// The loading rate of the quasi-static driver (docs/failure.md, "Rate control"), apart from the
// integrator: the clock of the loading time, whether a step moves the prescribed dofs or holds
// them, the speed factor on their velocities, and which steps give the curve its points.
//  - fixed: the prescribed velocities all the way; with hold_tolerance > 0, a step in which
//    springs broke starts a hold that lasts until the unbalanced-force ratio is below
//    hold_tolerance (at most max_hold_steps);
//  - servo: the factor halves whenever the ratio is above servo_tolerance, grows by 1.25 while
//    it is below a quarter of it, and is 0 (a hold) from a break until the ratio is below
//    servo_tolerance again; the ratio is evaluated every servo_interval steps.
#include <functional>
#include <optional>

namespace psm::solver {

struct QuasiStaticOptions;

class RateController {
public:
  /// Throws std::invalid_argument when the fixed rate needs more than opt.max_steps steps.
  RateController(const QuasiStaticOptions& opt, double dt);

  /// The loading has already moved t0 (an elastic start, on the step grid): the clock, the step
  /// count of the fixed rate and the next sample time start there.
  void start_at(double t0);
  /// The loading is complete (the loop ends before the next step).
  bool finished() const;
  /// Starts a step: holds the prescribed dofs or moves them; returns the loading time moved
  /// this step [s] (0 if held).
  double begin_step();
  bool held() const { return held_; } ///< of the step begun last
  /// The step begun last needs the unbalanced-force ratio (end_step evaluates it).
  bool needs_ratio(long step) const;
  /// Servo, during a hold: step `step` is one the ratio is evaluated on and the ratio is below
  /// servo_tolerance (end_step would resume the loading after it).
  bool balanced(long step, const std::function<double()>& ratio) const;
  /// Ends step `step` in which `broke` springs broke; ratio() is its unbalanced-force ratio.
  /// Returns the new speed factor on the prescribed velocities when it is set.
  std::optional<double> end_step(long step, int broke, const std::function<double()>& ratio);
  /// The step ended last gives the curve a point; marks it given.
  bool take_sample();
  /// Throws std::invalid_argument when the servo ran out of steps before the end of loading.
  void check_complete(long steps, bool stopped) const;

  double loading_time() const { return t_load_; } ///< [s]
  double min_speed() const { return min_speed_; } ///< the smallest non-zero factor used

private:
  bool servo_check(long step) const;
  double set_speed(double s);

  bool servo_;
  double dt_, duration_;
  long max_steps_, n_steps_, sample_every_;
  double hold_tolerance_;
  long max_hold_steps_;
  double servo_tolerance_;
  long servo_interval_;
  double sample_time_, next_sample_;
  long moved_ = 0, hold_ = 0;
  bool held_ = false;
  double t_load_ = 0.0;
  double speed_ = 1.0, speed_before_hold_ = 1.0, min_speed_ = 1.0;
};

} // namespace psm::solver

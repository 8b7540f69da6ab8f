#include "solver/drivers/rate_control.h"

#include "solver/drivers/quasi_static.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace psm::solver {

namespace {
constexpr double kMinSpeed = 1e-3; // servo: the slowest loading
}

RateController::RateController(const QuasiStaticOptions& opt, double dt)
    : servo_(opt.rate_control == model::RateControl::servo), dt_(dt), duration_(opt.duration),
      max_steps_(opt.max_steps), n_steps_(static_cast<long>(std::llround(opt.duration / dt))),
      sample_every_(std::max(1L, n_steps_ / std::max(1L, opt.curve_points))),
      hold_tolerance_(opt.hold_tolerance), max_hold_steps_(opt.max_hold_steps),
      servo_tolerance_(opt.servo_tolerance), servo_interval_(opt.servo_interval),
      sample_time_(opt.duration / static_cast<double>(std::max(1L, opt.curve_points))),
      next_sample_(sample_time_) {
  if (n_steps_ > max_steps_ && !servo_) {
    std::ostringstream msg;
    msg << "loading.duration = " << duration_ << " s needs " << n_steps_ << " steps of dt = " << dt
        << " s, more than solver.explicit.max_steps = " << max_steps_
        << " (shorten the duration or raise max_steps)";
    throw std::invalid_argument(msg.str());
  }
}

void RateController::start_at(double t0) {
  moved_ = std::lround(t0 / dt_);
  t_load_ = servo_ ? t0 : static_cast<double>(moved_) * dt_;
  while (next_sample_ <= t_load_)
    next_sample_ += sample_time_;
}

bool RateController::finished() const {
  return servo_ ? t_load_ >= duration_ * (1.0 - 1e-12) : moved_ >= n_steps_;
}

double RateController::begin_step() {
  held_ = hold_ > 0 || (servo_ && speed_ == 0.0);
  if (held_) return 0.0;
  ++moved_;
  const double moved_dt = servo_ ? speed_ * dt_ : dt_;
  t_load_ = servo_ ? t_load_ + moved_dt : static_cast<double>(moved_) * dt_;
  return moved_dt;
}

bool RateController::servo_check(long step) const {
  return servo_ && step % servo_interval_ == 0;
}

bool RateController::needs_ratio(long step) const {
  return (held_ && hold_tolerance_ > 0.0) || servo_check(step);
}

bool RateController::balanced(long step, const std::function<double()>& ratio) const {
  return servo_ && speed_ == 0.0 && servo_check(step) && ratio() < servo_tolerance_;
}

double RateController::set_speed(double s) {
  speed_ = s;
  if (s > 0.0) min_speed_ = std::min(min_speed_, s);
  return s;
}

std::optional<double> RateController::end_step(long step, int broke,
                                               const std::function<double()>& ratio) {
  if (hold_tolerance_ > 0.0) {
    if (broke > 0) {
      hold_ = 1; // (re)start a hold
    } else if (hold_ > 0) {
      hold_ = (ratio() < hold_tolerance_ || hold_ >= max_hold_steps_) ? 0 : hold_ + 1;
    }
  }
  if (servo_ && broke > 0) { // hold from a break until the ratio is below the tolerance
    if (speed_ > 0.0) speed_before_hold_ = speed_;
    return set_speed(0.0);
  }
  if (!servo_check(step)) return std::nullopt;
  const double r = ratio();
  if (speed_ == 0.0) {
    if (r < servo_tolerance_) return set_speed(speed_before_hold_);
  } else if (r > servo_tolerance_) {
    return set_speed(std::max(kMinSpeed, 0.5 * speed_));
  } else if (r < 0.25 * servo_tolerance_ && speed_ < 1.0) {
    return set_speed(std::min(1.0, 1.25 * speed_));
  }
  return std::nullopt;
}

bool RateController::take_sample() {
  const bool now = servo_ ? (!held_ && t_load_ >= next_sample_) || finished()
                          : (!held_ && moved_ % sample_every_ == 0) || moved_ == n_steps_;
  if (now)
    while (next_sample_ <= t_load_)
      next_sample_ += sample_time_;
  return now;
}

void RateController::check_complete(long steps, bool stopped) const {
  if (!servo_ || steps < max_steps_ || finished() || stopped) return;
  std::ostringstream msg;
  msg << "servo rate control: " << max_steps_ << " steps (solver.explicit.max_steps) moved the "
      << "loading " << t_load_ << " s of loading.duration = " << duration_
      << " s (raise max_steps or loading.servo_tolerance)";
  throw std::invalid_argument(msg.str());
}

} // namespace psm::solver

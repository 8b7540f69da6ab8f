#include "solver/src/quasi_static.h"

#include "solver/src/force_window.h"
#include "solver/src/time_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace psm::spring {

QuasiStaticResult run_quasi_static(FailureModel& model, const model::Constraints& c,
                                   const std::vector<double>& f_ext,
                                   const QuasiStaticOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  if (!(opt.duration > 0.0)) throw std::invalid_argument("quasi-static run needs a duration > 0");
  if (opt.curve_dofs.empty()) throw std::invalid_argument("quasi-static run needs curve dofs");
  const int n = model.n_dofs();
  std::vector<char> fixed(n, 0);
  std::vector<double> pv(n, 0.0);
  for (size_t k = 0; k < c.dofs.size(); ++k) {
    fixed[c.dofs[k]] = 1;
    pv[c.dofs[k]] = k < c.velocities.size() ? c.velocities[k] : 0.0;
  }
  QuasiStaticResult r;
  // The intact model is linear: its largest eigenvalue sets the step. Failure only softens it;
  // contacts stay below it (contact.h).
  const EigenEstimate eig = estimate_max_eigenvalue(model.elastic(), fixed);
  r.critical_time_step = critical_time_step(eig);
  r.time_step = choose_time_step(r.critical_time_step, opt.damping, opt.damping_coefficient,
                                 opt.time_step_safety, opt.time_step);
  const double dt = r.time_step;
  const long n_steps = static_cast<long>(std::llround(opt.duration / dt));
  if (n_steps > opt.max_steps && opt.rate_control == QuasiStaticOptions::RateControl::fixed) {
    std::ostringstream msg;
    msg << "loading.duration = " << opt.duration << " s needs " << n_steps
        << " steps of dt = " << dt << " s, more than solver.explicit.max_steps = " << opt.max_steps
        << " (shorten the duration or raise max_steps)";
    throw std::invalid_argument(msg.str());
  }
  // Loading direction of the curve: the sign of the curve dofs' velocity (+1 if they do not move).
  double v_sum = 0.0;
  for (int d : opt.curve_dofs)
    v_sum += pv[d];
  const double sign = v_sum < 0.0 ? -1.0 : 1.0;
  const double inv_n = 1.0 / static_cast<double>(opt.curve_dofs.size());

  CentralDifference cd(model, c, f_ext, opt.damping, opt.damping_coefficient, dt, {}, {});
  cd.set_prescribed_velocities(pv);
  const std::vector<double>& m = model.lumped_mass();
  const long sample_every = std::max(1L, n_steps / std::max(1L, opt.curve_points));
  auto sample = [&](long step) {
    CurvePoint p;
    p.step = step;
    p.time = step * dt;
    for (int d : opt.curve_dofs)
      p.displacement += cd.u()[d], p.force += cd.force(d);
    p.displacement *= sign * inv_n;
    p.force *= sign;
    p.broken = model.n_broken();
    for (const std::vector<int>& group : opt.reaction_dofs) {
      double r = 0.0;
      for (int d : group) r += cd.force(d) - f_ext[d]; // f_int = f_ext + r (docs/results.md)
      p.reactions.push_back(r);
    }
    return p;
  };
  r.curve.push_back(sample(0));
  io::FirstPeak first_peak;  // over every step: the sampled curve keeps its peak and first drop
  first_peak.add(r.curve.front());
  long peak_step = 0, moved = 0, hold = 0;
  const double f_ext_norm2 = [&] {
    double s = 0.0;
    for (double x : f_ext)
      s += x * x;
    return s;
  }();
  const bool servo = opt.rate_control == QuasiStaticOptions::RateControl::servo;
  double speed = 1.0, speed_before_hold = 1.0;  // servo: the factor on the velocities
  constexpr double kMinSpeed = 1e-3;             // servo: the slowest loading
  const double sample_time = opt.duration / static_cast<double>(std::max(1L, opt.curve_points));
  double t_load = 0.0, next_sample = sample_time;
  r.force_window_steps = std::max(1L, std::lround(opt.force_window_seconds / dt));
  ForceWindow window(r.force_window_steps);
  ForceWindow round_trip(std::max(1L, std::lround(opt.round_trip_seconds / dt)));
  double window_peak_time = 0.0;
  // Unbalanced-force ratio over the free dofs against the largest of |f| (all dofs: in
  // equilibrium the free ones carry ~0, the reactions the load) and |f_ext|.
  const auto unbalanced_ratio = [&](const CentralDifference::StepStats& stats) {
    double f2 = 0.0;
    const std::vector<double>& f = cd.f();
    for (int i = 0; i < n; ++i)
      f2 += f[i] * f[i];
    return std::sqrt(stats.unbalanced2 / std::max({f2, f_ext_norm2, 1e-300}));
  };
  const auto set_speed = [&](double s) {
    speed = s;
    std::vector<double> scaled(pv);
    for (double& x : scaled) x *= s;
    cd.set_prescribed_velocities(scaled);
    if (s > 0.0) r.min_speed = std::min(r.min_speed, s);
  };
  for (long step = 1; step <= opt.max_steps; ++step) {
    if (servo ? t_load >= opt.duration * (1.0 - 1e-12) : moved >= n_steps) break;
    const bool held = hold > 0 || (servo && speed == 0.0);
    cd.pause_loading(held);
    if (!held) {
      ++moved;
      const double moved_dt = servo ? speed * dt : dt;
      t_load = servo ? t_load + moved_dt : static_cast<double>(moved) * dt;
      // Work of the prescribed displacements over this step: f (at the step's start) . dt v.
      double work = 0.0;
      for (size_t k = 0; k < c.dofs.size(); ++k)
        if (pv[c.dofs[k]] != 0.0) work += cd.force(c.dofs[k]) * moved_dt * pv[c.dofs[k]];
      r.boundary_work += work;
    }
    const bool servo_check = servo && step % opt.servo_interval == 0;
    const CentralDifference::StepStats stats =
        cd.step((held && opt.hold_tolerance > 0.0) || servo_check);
    const int broke = model.update_failure_after_forces(cd.u().data());  // f was last at u
    r.steps = step;
    r.hold_steps += held;
    if (opt.hold_tolerance > 0.0) {
      if (broke > 0) {
        hold = 1; // (re)start a hold
      } else if (hold > 0) {
        const double ratio = unbalanced_ratio(stats);
        hold = (ratio < opt.hold_tolerance || hold >= opt.max_hold_steps) ? 0 : hold + 1;
      }
    }
    if (servo && broke > 0) {  // hold from a break until the ratio is below the tolerance
      if (speed > 0.0) speed_before_hold = speed;
      set_speed(0.0);
    } else if (servo_check) {
      const double ratio = unbalanced_ratio(stats);
      if (speed == 0.0) {
        if (ratio < opt.servo_tolerance) set_speed(speed_before_hold);
      } else if (ratio > opt.servo_tolerance) {
        set_speed(std::max(kMinSpeed, 0.5 * speed));
      } else if (ratio < 0.25 * opt.servo_tolerance && speed < 1.0) {
        set_speed(std::min(1.0, 1.25 * speed));
      }
    }
    CurvePoint p = sample(step);
    r.peak_force_raw = std::max(r.peak_force_raw, p.force);
    const double mean_trip = round_trip.add(p.force);
    if (mean_trip > r.peak_force_window) r.peak_force_window = mean_trip, window_peak_time = t_load;
    p.force = window.add(p.force);  // the force measure (force_window.h)
    for (size_t k = model.breaks().size() - static_cast<size_t>(broke); k < model.breaks().size();
         ++k) {
      r.breaks.push_back({step, t_load, t_load / opt.duration, p.displacement, p.force,
                          model.breaks()[k].edge, model.breaks()[k].mode});
    }
    if (first_peak.add(p) && first_peak.peak().step == step)
      r.time_to_peak_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (p.force > r.peak_force) {
      r.peak_force = p.force, r.peak_displacement = p.displacement;
      peak_step = step;
    }
    const bool sample_now =
        servo ? (!held && t_load >= next_sample) || t_load >= opt.duration * (1.0 - 1e-12)
              : (!held && moved % sample_every == 0) || moved == n_steps;
    if (sample_now) {
      r.curve.push_back(p);
      while (next_sample <= t_load) next_sample += sample_time;
    }
    const bool stopping = opt.stop_after_drop > 0.0 && model.n_broken() > 0 &&
                          step > peak_step && p.force < opt.stop_after_drop * r.peak_force;
    if (step % opt.check_interval == 0 || stopping) {  // the guard also checks the last state
      double kinetic = 0.0, strain = 0.0, load_work = 0.0;
      for (int i = 0; i < n; ++i) {
        kinetic += 0.5 * m[i] * cd.v()[i] * cd.v()[i];
        strain += 0.5 * cd.u()[i] * cd.f()[i];
        load_work += f_ext[i] * cd.u()[i];
      }
      const double energy = kinetic + strain;
      const double put_in = std::abs(r.boundary_work) + std::abs(load_work);
      if (put_in > 0.0) r.max_energy_ratio = std::max(r.max_energy_ratio, energy / put_in);
      check_stability("quasi-static explicit solver", step, energy, put_in,
                      "the work of the prescribed displacements and loads", opt.growth_limit, dt,
                      r.critical_time_step, std::isfinite(p.force));
    }
    if (stopping) {
      if (r.curve.back().time != p.time) r.curve.push_back(p);
      r.stopped_after_drop = true;
      break;
    }
  }
  if (servo && r.steps >= opt.max_steps && t_load < opt.duration * (1.0 - 1e-12) &&
      !r.stopped_after_drop) {
    std::ostringstream msg;
    msg << "servo rate control: " << opt.max_steps << " steps (solver.explicit.max_steps) moved the "
        << "loading " << t_load << " s of loading.duration = " << opt.duration
        << " s (raise max_steps or loading.servo_tolerance)";
    throw std::invalid_argument(msg.str());
  }
  r.loading_time = t_load;
  // A mean over a window lags a rising force by half the window: bound it by the mean slope.
  if (window_peak_time > 0.0)
    r.peak_lag_bound = r.peak_force_window / window_peak_time * 0.5 * opt.round_trip_seconds;
  first_peak.keep(r.curve);
  r.u = cd.u();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

} // namespace psm::spring

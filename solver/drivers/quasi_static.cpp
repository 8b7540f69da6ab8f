// The quasi-static driver in stages: the rate control (rate_control.h), the curve sampler and
// its force measure, the stopping rule and the energy guard, each below, and the loop of
// run_quasi_static that steps the integrator and the failure check between them.
#include "solver/drivers/quasi_static.h"

#include "solver/drivers/elastic_start.h"
#include "solver/drivers/rate_control.h"
#include "solver/integrators/force_window.h"
#include "solver/integrators/time_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace psm::solver {

namespace {

/// The curve's loading direction: the sign of the curve dofs' velocity (+1 if they do not move).
double loading_sign(const QuasiStaticOptions& opt, const std::vector<double>& pv) {
  double v_sum = 0.0;
  for (int d : opt.curve_dofs)
    v_sum += pv[d];
  return v_sum < 0.0 ? -1.0 : 1.0;
}

/// The curve's point at a step: the mean displacement of the curve dofs, loading direction
/// positive, the sum of the internal forces on them, same sign, and each constrained selector's
/// reaction.
class CurveSampler {
public:
  CurveSampler(const QuasiStaticOptions& opt, double sign, const std::vector<double>& f_ext,
               double dt, double t_start)
      : opt_(opt), f_ext_(f_ext), dt_(dt), t_start_(t_start),
        inv_n_(1.0 / static_cast<double>(opt.curve_dofs.size())), sign_(sign) {}
  io::CurvePoint sample(long step, const CentralDifference& cd, long n_broken) const {
    io::CurvePoint p;
    p.step = step;
    p.time = t_start_ + step * dt_;
    for (int d : opt_.curve_dofs)
      p.displacement += cd.u()[d], p.force += cd.force(d);
    p.displacement *= sign_ * inv_n_;
    p.force *= sign_;
    p.broken = n_broken;
    for (const std::vector<int>& group : opt_.reaction_dofs) {
      double r = 0.0;
      for (int d : group)
        r += cd.force(d) - f_ext_[d]; // f_int = f_ext + r (docs/results.md)
      p.reactions.push_back(r);
    }
    return p;
  }

private:
  const QuasiStaticOptions& opt_;
  const std::vector<double>& f_ext_;
  double dt_, t_start_, inv_n_, sign_;
};

/// The force measure (force_window.h): the mean reaction over the case's window, and the peaks
/// of the per-step reaction and of its mean over one round trip.
class ForceMeasure {
public:
  ForceMeasure(const QuasiStaticOptions& opt, double dt)
      : round_trip_seconds_(opt.round_trip_seconds),
        window_(std::max(1L, std::lround(opt.force_window_seconds / dt))),
        round_trip_(std::max(1L, std::lround(opt.round_trip_seconds / dt))) {}
  /// The measured force of the step's reaction f at loading time t_load.
  double measure(double f, double t_load) {
    peak_raw_ = std::max(peak_raw_, f);
    const double mean_trip = round_trip_.add(f);
    if (mean_trip > peak_window_) peak_window_ = mean_trip, window_peak_time_ = t_load;
    return window_.add(f);
  }
  void report(QuasiStaticResult& r) const {
    r.force_window_steps = window_.size();
    r.peak_force_raw = peak_raw_;
    r.peak_force_window = peak_window_;
    // A mean over a window lags a rising force by half the window: bound it by the mean slope.
    if (window_peak_time_ > 0.0)
      r.peak_lag_bound = peak_window_ / window_peak_time_ * 0.5 * round_trip_seconds_;
  }

private:
  double round_trip_seconds_;
  ForceWindow window_, round_trip_;
  double peak_raw_ = 0.0, peak_window_ = 0.0, window_peak_time_ = 0.0;
};

/// The stopping rule: the largest measured force and, once failure began, a force below
/// stop_after_drop of it after that peak (0: never).
class StoppingRule {
public:
  explicit StoppingRule(double stop_after_drop) : stop_after_drop_(stop_after_drop) {}
  /// Takes step p.step's measured point; true if the run stops there.
  bool stops(const io::CurvePoint& p, long n_broken, QuasiStaticResult& r) {
    if (p.force > r.peak_force) {
      r.peak_force = p.force, r.peak_displacement = p.displacement;
      peak_step_ = p.step;
    }
    return stop_after_drop_ > 0.0 && n_broken > 0 && p.step > peak_step_ &&
           p.force < stop_after_drop_ * r.peak_force;
  }

private:
  double stop_after_drop_;
  long peak_step_ = 0;
};

/// The stability guard at step `step` (check_stability): the kinetic and strain energy against
/// the work put in by the prescribed displacements and the loads.
void guard_energy(const CentralDifference& cd, int n, const std::vector<double>& m,
                  const std::vector<double>& f_ext, const QuasiStaticOptions& opt, long step,
                  bool force_finite, QuasiStaticResult& r) {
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
                  "the work of the prescribed displacements and loads", opt.growth_limit,
                  r.time_step, r.critical_time_step, force_finite);
}

/// The velocity of each dof (0 on the free ones) and, in fixed, the prescribed ones.
std::vector<double> prescribed_velocities(const model::Constraints& c, int n,
                                          std::vector<char>& fixed) {
  std::vector<double> pv(n, 0.0);
  for (size_t k = 0; k < c.dofs.size(); ++k) {
    fixed[c.dofs[k]] = 1;
    pv[c.dofs[k]] = k < c.velocities.size() ? c.velocities[k] : 0.0;
  }
  return pv;
}

/// The work of the prescribed displacements over a step that moves them by moved_dt pv: the
/// forces at the step's start . moved_dt pv.
double boundary_work(const CentralDifference& cd, const model::Constraints& c,
                     const std::vector<double>& pv, double moved_dt) {
  double work = 0.0;
  for (size_t k = 0; k < c.dofs.size(); ++k)
    if (pv[c.dofs[k]] != 0.0) work += cd.force(c.dofs[k]) * moved_dt * pv[c.dofs[k]];
  return work;
}

double norm2(const std::vector<double>& x, size_t n) {
  double s = 0.0;
  for (size_t i = 0; i < n; ++i)
    s += x[i] * x[i];
  return s;
}

/// The failure check after step `step` (the forces were last evaluated at cd.u()): every failing
/// edge breaks (simultaneous), or, sequential, only the most critical one, and none while a hold
/// has not reached equilibrium. Returns how many broke.
int check_failure(FailureModel& model, const CentralDifference& cd, const RateController& rate,
                  model::Cascade cascade, long step, const std::function<double()>& ratio) {
  if (cascade == model::Cascade::simultaneous)
    return model.update_failure_after_forces(cd.u().data());
  if (rate.held() && !rate.balanced(step, ratio)) return 0;
  return model.break_most_critical_after_forces(cd.u().data());
}

/// The elastic start (elastic_start.h) of options opt, or none (from rest) for elastic_start 0.
ElasticStart start_state(const FailureModel& model, const model::Constraints& c,
                         const std::vector<double>& f_ext, const QuasiStaticOptions& opt, double dt,
                         double curve_sign) {
  if (opt.elastic_start == 0.0) return {};
  ElasticStartInput in;
  in.fraction = opt.elastic_start;
  in.duration = opt.duration;
  in.time_step = dt;
  in.curve_points = opt.curve_points;
  in.curve_dofs = opt.curve_dofs;
  in.curve_sign = curve_sign;
  in.reaction_dofs = opt.reaction_dofs;
  return elastic_start(model, c, f_ext, in);
}

/// The constraints at loading time t0: the prescribed dofs at value + v t0.
model::Constraints constraints_at(const model::Constraints& c, double t0) {
  model::Constraints at = c;
  for (size_t k = 0; k < at.dofs.size() && k < at.velocities.size(); ++k)
    at.values[k] += at.velocities[k] * t0;
  return at;
}

} // namespace

QuasiStaticResult run_quasi_static(FailureModel& model, const model::Constraints& c,
                                   const std::vector<double>& f_ext,
                                   const QuasiStaticOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  if (!(opt.duration > 0.0)) throw std::invalid_argument("quasi-static run needs a duration > 0");
  if (opt.curve_dofs.empty()) throw std::invalid_argument("quasi-static run needs curve dofs");
  if (opt.cascade == model::Cascade::sequential && opt.rate_control != model::RateControl::servo)
    throw std::invalid_argument("the sequential cascade holds the loading after each break: it "
                                "needs servo rate control");
  const int n = model.n_dofs();
  std::vector<char> fixed(n, 0);
  const std::vector<double> pv = prescribed_velocities(c, n, fixed);
  QuasiStaticResult r;
  // The intact model is linear: its largest eigenvalue sets the step. Failure only softens it;
  // contacts stay below it (contact.h).
  const EigenEstimate eig = estimate_max_eigenvalue(model.elastic(), fixed);
  r.critical_time_step = critical_time_step(eig);
  r.time_step = choose_time_step(r.critical_time_step, opt.damping, opt.damping_coefficient,
                                 opt.time_step_safety, opt.time_step);
  const double dt = r.time_step;
  RateController rate(opt, dt);
  const double curve_sign = loading_sign(opt, pv);
  ElasticStart start = start_state(model, c, f_ext, opt, dt, curve_sign);
  r.start_time = start.time;
  r.first_failure_time = start.first_failure_time;
  r.boundary_work = start.boundary_work;
  rate.start_at(start.time);
  CentralDifference cd(model, constraints_at(c, start.time), f_ext, opt.damping,
                       opt.damping_coefficient, dt, std::move(start.u), std::move(start.v));
  cd.set_prescribed_velocities(pv);
  const CurveSampler sampler(opt, curve_sign, f_ext, dt, start.time);
  ForceMeasure measure(opt, dt);
  StoppingRule stopping_rule(opt.stop_after_drop);
  const std::vector<BreakRecord>& breaks = model.state().breaks();
  io::FirstPeak first_peak; // over every step: the sampled curve keeps its peak and first drop
  for (const io::CurvePoint& p : start.curve) // the static part (empty from rest)
    r.curve.push_back(p), first_peak.add(p), stopping_rule.stops(p, 0, r);
  if (r.curve.empty() || r.curve.back().time < start.time) {
    r.curve.push_back(sampler.sample(0, cd, model.state().n_broken()));
    first_peak.add(r.curve.back());
  }
  // Unbalanced-force ratio over the free dofs against the largest of |f| (all dofs: in
  // equilibrium the free ones carry ~0, the reactions the load) and |f_ext|.
  const double f_ext_norm2 = norm2(f_ext, f_ext.size());
  CentralDifference::StepStats stats;
  const std::function<double()> unbalanced_ratio = [&] {
    return std::sqrt(stats.unbalanced2 / std::max({norm2(cd.f(), n), f_ext_norm2, 1e-300}));
  };
  for (long step = 1; step <= opt.max_steps; ++step) {
    if (rate.finished()) break;
    const double moved_dt = rate.begin_step();
    cd.pause_loading(rate.held());
    if (!rate.held()) r.boundary_work += boundary_work(cd, c, pv, moved_dt);
    stats = cd.step(rate.needs_ratio(step));
    const int broke = check_failure(model, cd, rate, opt.cascade, step, unbalanced_ratio);
    r.steps = step;
    r.hold_steps += rate.held();
    if (const std::optional<double> speed = rate.end_step(step, broke, unbalanced_ratio)) {
      std::vector<double> scaled(pv);
      for (double& x : scaled)
        x *= *speed;
      cd.set_prescribed_velocities(scaled);
    }
    io::CurvePoint p = sampler.sample(step, cd, model.state().n_broken());
    p.force = measure.measure(p.force, rate.loading_time());
    for (size_t k = breaks.size() - static_cast<size_t>(broke); k < breaks.size(); ++k)
      r.breaks.push_back({step, rate.loading_time(), rate.loading_time() / opt.duration,
                          p.displacement, p.force, breaks[k].edge, breaks[k].mode});
    if (first_peak.add(p) && first_peak.peak().step == step)
      r.time_to_peak_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    const bool stopping = stopping_rule.stops(p, model.state().n_broken(), r);
    if (rate.take_sample()) r.curve.push_back(p);
    if (step % opt.check_interval == 0 || stopping) // the guard also checks the last state
      guard_energy(cd, n, model.lumped_mass(), f_ext, opt, step, std::isfinite(p.force), r);
    if (stopping) {
      if (r.curve.back().time != p.time) r.curve.push_back(p);
      r.stopped_after_drop = true;
      break;
    }
  }
  rate.check_complete(r.steps, r.stopped_after_drop);
  r.loading_time = rate.loading_time();
  r.min_speed = rate.min_speed();
  measure.report(r);
  first_peak.keep(r.curve);
  r.u = cd.u();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

} // namespace psm::solver

#include "solver/src/explicit_solver.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "solver/src/time_step.h"

namespace psm::spring {

Damping parse_damping(const std::string& name) {
  if (name == "none") return Damping::none;
  if (name == "local") return Damping::local;
  if (name == "viscous") return Damping::viscous;
  throw std::invalid_argument("unknown damping '" + name + "' (valid: none, local, viscous)");
}

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
#pragma omp parallel for reduction(+ : s) schedule(static) if (a.size() >= kParallelThreshold)
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

CentralDifference::CentralDifference(const ForceOperator& op, const cases::Constraints& c,
                                     const std::vector<double>& f_ext, Damping damping,
                                     double damping_coefficient, double time_step,
                                     std::vector<double> u0, std::vector<double> v0)
    : op_(op), f_ext_(f_ext), m_(op.lumped_mass()), fixed_(op.n_dofs(), 0), damping_(damping),
      alpha_(damping_coefficient), dt_(time_step) {
  const int n = op.n_dofs();
  u_ = u0.empty() ? std::vector<double>(n, 0.0) : std::move(u0);
  v_ = v0.empty() ? std::vector<double>(n, 0.0) : std::move(v0);
  for (size_t k = 0; k < c.dofs.size(); ++k) {
    fixed_[c.dofs[k]] = 1;
    u_[c.dofs[k]] = c.values[k];
    v_[c.dofs[k]] = 0.0;
  }
  f_.resize(n);
  inv_m_.resize(n);
  for (int i = 0; i < n; ++i) inv_m_[i] = 1.0 / m_[i];
  op_.internal_forces(u_.data(), f_.data());
}

void CentralDifference::update_viscous_coefficient(double fallback_omega) {
  double umu = 0.0, uku = 0.0;
  for (size_t i = 0; i < u_.size(); ++i) umu += u_[i] * m_[i] * u_[i], uku += u_[i] * f_[i];
  const double omega = (umu > 0.0 && uku > 0.0) ? std::sqrt(uku / umu) : fallback_omega;
  c_viscous_ = 2.0 * alpha_ * omega;
}

CentralDifference::StepStats CentralDifference::step() {
  const int n = op_.n_dofs();
  double unbalanced2 = 0.0, shadow = 0.0;
  const double cdt = 0.5 * c_viscous_ * dt_, dt = dt_, alpha = alpha_;
  const double inv_one_plus_cdt = 1.0 / (1.0 + cdt);
  const Damping damping = damping_;
  double* u = u_.data();
  double* v = v_.data();
  const double* fe = f_ext_.data();
  const double* m = m_.data();
  const double* inv_m = inv_m_.data();  // multiplications, not divisions, in the hot loop
  const char* fixed = fixed_.data();
  double* fm = f_.data();
  const double* pv = (pv_.empty() || paused_) ? nullptr : pv_.data();
  // One parallel region a step: the update (which also clears f) and the force evaluation.
#pragma omp parallel if (op_.use_threads())
  {
#pragma omp for reduction(+ : unbalanced2, shadow) schedule(static)
    for (int i = 0; i < n; ++i) {
      const double force = fe[i] - fm[i];
      fm[i] = 0.0;
      if (fixed[i]) {
        if (pv) u[i] += dt * pv[i];  // displacement control
        continue;
      }
      unbalanced2 += force * force;
      const double v_old = v[i];
      double v_new;
      if (damping == Damping::local) {  // Cundall: F - alpha |F| sign(v)
        const double sign = v_old > 0.0 ? 1.0 : (v_old < 0.0 ? -1.0 : 0.0);
        v_new = v_old + dt * (force - alpha * std::abs(force) * sign) * inv_m[i];
      } else if (damping == Damping::viscous) {
        v_new = ((1.0 - cdt) * v_old + dt * force * inv_m[i]) * inv_one_plus_cdt;
      } else {
        v_new = v_old + dt * force * inv_m[i];
      }
      shadow += 0.5 * m[i] * v_old * v_new;
      v[i] = v_new;
      u[i] += dt * v_new;
    }
    op_.add_internal_forces_team(u, fm);
  }
  return {unbalanced2, shadow};
}

ExplicitResult run_explicit(const ForceOperator& op, const cases::Constraints& constraints,
                            const std::vector<double>& f_ext, const ExplicitOptions& opt,
                            std::vector<double> u0, std::vector<double> v0) {
  const auto t_start = std::chrono::steady_clock::now();
  const int n = op.n_dofs();
  const std::vector<double>& m = op.lumped_mass();
  std::vector<char> fixed(n, 0);
  for (int d : constraints.dofs) fixed[d] = 1;

  ExplicitResult r;
  const EigenEstimate eig = estimate_max_eigenvalue(op, fixed);
  r.lambda_max = eig.lambda_max;
  r.critical_time_step = critical_time_step(eig);
  // Local damping stiffens the highest mode: at the stability limit its velocity flips sign every
  // step, so -alpha |F| sign(v(n-1/2)) points along F and the step sees (1 + alpha) F. Its
  // stable step is therefore dt_crit / sqrt(1 + alpha).
  const double damping_factor =
      opt.damping == Damping::local ? 1.0 / std::sqrt(1.0 + opt.damping_coefficient) : 1.0;
  r.time_step = opt.time_step > 0.0 ? opt.time_step
                                    : opt.time_step_safety * damping_factor * r.critical_time_step;
  const double dt = r.time_step;

  CentralDifference cd(op, constraints, f_ext, opt.damping, opt.damping_coefficient, dt,
                       std::move(u0), std::move(v0));
  std::vector<double> mv(n);
  for (int i = 0; i < n; ++i) mv[i] = m[i] * cd.v()[i];
  const double e_initial = 0.5 * dot(mv, cd.v()) + 0.5 * dot(cd.u(), cd.f());
  const double f_ext_norm = std::sqrt(dot(f_ext, f_ext));
  // Fallback for the first steps (u = 0): 1 % of the highest frequency.
  const double fallback_omega = 0.01 * std::sqrt(r.lambda_max);
  if (opt.damping == Damping::viscous) cd.update_viscous_coefficient(fallback_omega);

  for (long step = 1; step <= opt.max_steps; ++step) {
    const CentralDifference::StepStats stats = cd.step();
    r.steps = step;
    if (step % opt.check_interval != 0 && step != opt.max_steps) continue;

    // Unbalanced-force ratio (at the state before this step's update).
    const double f_norm = std::sqrt(dot(cd.f(), cd.f()));
    r.residual_ratio = std::sqrt(stats.unbalanced2) / std::max({f_ext_norm, f_norm, 1e-300});
    double kinetic_plain = 0.0;
    for (int i = 0; i < n; ++i) kinetic_plain += 0.5 * m[i] * cd.v()[i] * cd.v()[i];
    const double strain = 0.5 * dot(cd.u(), cd.f());
    const double work = dot(f_ext, cd.u());
    if (opt.record_energy)
      r.energy.push_back({step, stats.kinetic_shadow, kinetic_plain, strain, work, r.residual_ratio});
    const double energy = kinetic_plain + strain;
    const double put_in = e_initial + std::abs(work);
    if (!std::isfinite(energy) || !std::isfinite(r.residual_ratio) ||
        energy > opt.growth_limit * put_in + 1e-300) {
      std::ostringstream msg;
      msg.precision(4);
      msg << "explicit solver: unstable at step " << step << ": the energy " << energy
          << " J/m is " << (put_in > 0 ? energy / put_in : INFINITY)
          << " times the energy put in (" << put_in << " J/m). Time step dt = " << dt
          << " s; estimated critical step 2/sqrt(lambda_max) = " << r.critical_time_step
          << " s (dt/dt_crit = " << dt / r.critical_time_step
          << "). Lower solver.explicit.time_step_safety (valid range (0, 2]; below 1 is stable) "
             "or solver.explicit.time_step.";
      throw StabilityError(msg.str());
    }
    if (opt.damping == Damping::viscous) cd.update_viscous_coefficient(fallback_omega);
    if (opt.stop_at_equilibrium && r.residual_ratio < opt.tolerance) {
      r.converged = true;
      break;
    }
  }
  r.u = cd.u();
  r.v = cd.v();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

}  // namespace psm::spring

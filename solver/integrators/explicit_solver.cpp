#include "solver/integrators/explicit_solver.h"

#include "solver/integrators/time_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace psm::solver {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
#pragma omp parallel for reduction(+ : s) schedule(static) if (a.size() >= kParallelThreshold)
  for (size_t i = 0; i < a.size(); ++i)
    s += a[i] * b[i];
  return s;
}

} // namespace

CentralDifference::CentralDifference(const ForceOperator& op, const model::Constraints& c,
                                     const std::vector<double>& f_ext, model::Damping damping,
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
  free_.resize(n);
  for (int i = 0; i < n; ++i) {
    free_[i] = fixed_[i] ? 0.0 : 1.0;
    inv_m_[i] = free_[i] / m_[i]; // 0 on a fixed dof: its velocity stays 0
  }
  op_.internal_forces(u_.data(), f_.data());
}

void CentralDifference::update_viscous_coefficient(double fallback_omega) {
  double umu = 0.0, uku = 0.0;
  const std::vector<double>& f_u = f();
  for (size_t i = 0; i < u_.size(); ++i)
    umu += u_[i] * m_[i] * u_[i], uku += u_[i] * f_u[i];
  const double omega = (umu > 0.0 && uku > 0.0) ? std::sqrt(uku / umu) : fallback_omega;
  c_viscous_ = 2.0 * alpha_ * omega;
}

namespace {

// One dof of the leapfrog update, without branches on data. A fixed dof has inv_m = 0 and
// v = 0, so it keeps v = 0 (and moves by dt * pv under displacement control). With the damping
// law a loop invariant, the loops without statistics vectorise.
inline double new_velocity(model::Damping kind, double force, double v_old, double inv_m, double dt,
                           double alpha, double cdt, double inv_one_plus_cdt) {
  double v_new;
  if (kind == model::Damping::local) { // Cundall: F - alpha |F| sign(v)
    const double sign = v_old > 0.0 ? 1.0 : (v_old < 0.0 ? -1.0 : 0.0);
    v_new = v_old + dt * (force - alpha * std::abs(force) * sign) * inv_m;
  } else if (kind == model::Damping::viscous) {
    v_new = ((1.0 - cdt) * v_old + dt * force * inv_m) * inv_one_plus_cdt;
  } else {
    v_new = v_old + dt * force * inv_m;
  }
  return v_new;
}

} // namespace

const std::vector<double>& CentralDifference::f() const {
  if (!f_current_) {
    const ForceOperator::CornerForces corners = op_.corner_forces();
    for (int i = 0; i < op_.n_dofs() / 2; ++i)
      gather_corner_forces(corners, i, f_[2 * i], f_[2 * i + 1]);
    f_current_ = true;
  }
  return f_;
}

double CentralDifference::force(int dof) const {
  if (f_current_) return f_[dof];
  double fx, fy;
  gather_corner_forces(op_.corner_forces(), dof / 2, fx, fy);
  return dof % 2 == 0 ? fx : fy;
}

void CentralDifference::set_prescribed_velocities(std::vector<double> v_dof) {
  if (!v_dof.empty() && static_cast<int>(v_dof.size()) != op_.n_dofs())
    throw std::invalid_argument("prescribed velocities: " + std::to_string(v_dof.size()) +
                                " entries for " + std::to_string(op_.n_dofs()) + " dofs");
  for (size_t i = 0; i < v_dof.size(); ++i)
    if (!fixed_[i]) v_dof[i] = 0.0; // the contract: zero on the free dofs
  pv_ = std::move(v_dof);
}

// The update of one step without statistics, work-shared over the calling team (ends in the
// barrier of its loop). Fused: the particle sums of the corner forces are formed here.
void CentralDifference::update_team(bool fuse, bool f_stale) {
  const int n = op_.n_dofs(), n_nodes = n / 2;
  const double cdt = 0.5 * c_viscous_ * dt_, dt = dt_, alpha = alpha_;
  const double inv_one_plus_cdt = 1.0 / (1.0 + cdt);
  const model::Damping damping = damping_;
  const bool controlled = !pv_.empty() && !paused_;
  const ForceOperator::CornerForces corners = op_.corner_forces();
  // Pointers private to each thread, not read through the region's shared block every iteration.
  double* __restrict u = u_.data();
  double* __restrict v = v_.data();
  const double* __restrict fm = f_.data();
  const double* __restrict fe = f_ext_.data();
  const double* __restrict inv_m = inv_m_.data(); // multiplications, not divisions
  const double* __restrict pv = pv_.data();       // 0 on free dofs; v_new is 0 on fixed ones
  if (fuse && f_stale) {
    constexpr int kBlock = 64; // particles; their forces stay in L1
    const int n_blocks = (n_nodes + kBlock - 1) / kBlock;
#pragma omp for schedule(static)
    for (int b = 0; b < n_blocks; ++b) {
      double force[2 * kBlock];
      const int i0 = kBlock * b, n_block = 2 * (std::min(i0 + kBlock, n_nodes) - i0);
      if (corners.padded) // the same sums, a fixed count of slots first
        for (int k = 0; k < n_block / 2; ++k)
          gather_padded_corner_forces(corners, i0 + k, force[2 * k], force[2 * k + 1]);
      else
        for (int k = 0; k < n_block / 2; ++k)
          gather_corner_forces(corners, i0 + k, force[2 * k], force[2 * k + 1]);
      double* __restrict ub = u + 2 * i0;
      double* __restrict vb = v + 2 * i0;
      const double* __restrict feb = fe + 2 * i0;
      const double* __restrict imb = inv_m + 2 * i0;
      if (controlled) {
        const double* __restrict pvb = pv + 2 * i0;
#pragma omp simd
        for (int k = 0; k < n_block; ++k) {
          vb[k] = new_velocity(damping, feb[k] - force[k], vb[k], imb[k], dt, alpha, cdt,
                               inv_one_plus_cdt);
          ub[k] += dt * (vb[k] + pvb[k]);
        }
      } else {
#pragma omp simd
        for (int k = 0; k < n_block; ++k) {
          vb[k] = new_velocity(damping, feb[k] - force[k], vb[k], imb[k], dt, alpha, cdt,
                               inv_one_plus_cdt);
          ub[k] += dt * vb[k];
        }
      }
    }
  } else if (controlled) { // simd: the arrays do not overlap (GCC cannot see that here)
#pragma omp for simd schedule(static)
    for (int i = 0; i < n; ++i) {
      v[i] = new_velocity(damping, fe[i] - fm[i], v[i], inv_m[i], dt, alpha, cdt, inv_one_plus_cdt);
      u[i] += dt * (v[i] + pv[i]);
    }
  } else {
#pragma omp for simd schedule(static)
    for (int i = 0; i < n; ++i) {
      v[i] = new_velocity(damping, fe[i] - fm[i], v[i], inv_m[i], dt, alpha, cdt, inv_one_plus_cdt);
      u[i] += dt * v[i];
    }
  }
}

CentralDifference::StepStats CentralDifference::step(bool with_stats) {
  const int n = op_.n_dofs();
  double unbalanced2 = 0.0, shadow = 0.0, strain = 0.0, work = 0.0;
  const double cdt = 0.5 * c_viscous_ * dt_, dt = dt_, alpha = alpha_;
  const double inv_one_plus_cdt = 1.0 / (1.0 + cdt);
  const model::Damping damping = damping_;
  const bool controlled = !pv_.empty() && !paused_;
  // Fused: the particle sums of the corner forces are formed inside the update loop, and f is
  // left to be gathered when asked for (f()). Same sums in the same order: the same bits. An
  // operator without corner forces (the colour and the scatter schedule) takes the unfused step:
  // the update's one vectorised pass over the dofs, then the force pass overwriting f.
  const bool fuse = !with_stats && op_.has_corner_forces();
  const bool f_stale = !f_current_;
  const ForceOperator::CornerForces corners = op_.corner_forces();
  const int n_nodes = n / 2;
  // One parallel region a step: the update and the force evaluation.
#pragma omp parallel if (op_.use_threads())
  {
    // Pointers private to each thread, not read through the region's shared block every iteration.
    double* __restrict u = u_.data();
    double* __restrict v = v_.data();
    double* __restrict fm = f_.data();
    const double* __restrict fe = f_ext_.data();
    const double* __restrict inv_m = inv_m_.data(); // multiplications, not divisions
    const double* __restrict pv = pv_.data();       // 0 on free dofs; v_new is 0 on fixed ones
    if (f_stale && !fuse) {
#pragma omp for schedule(static)
      for (int i = 0; i < n_nodes; ++i)
        gather_corner_forces(corners, i, fm[2 * i], fm[2 * i + 1]);
    }
    if (with_stats) {
      const double* __restrict m = m_.data();
      const double* __restrict free = free_.data();
#pragma omp for reduction(+ : unbalanced2, shadow, strain, work) schedule(static)
      for (int i = 0; i < n; ++i) {
        const double force = fe[i] - fm[i];
        strain += 0.5 * u[i] * fm[i]; // at u_n, the u of this step's forces
        work += fe[i] * u[i];
        const double v_new =
            new_velocity(damping, force, v[i], inv_m[i], dt, alpha, cdt, inv_one_plus_cdt);
        unbalanced2 += free[i] * (force * force);
        shadow += 0.5 * m[i] * v[i] * v_new;
        v[i] = v_new;
        u[i] += controlled ? dt * (v_new + pv[i]) : dt * v_new;
      }
    } else {
      update_team(fuse, f_stale);
    }
    if (fuse)
      op_.corner_forces_team(u); // f(u(n+1)) as corner forces
    else
      op_.internal_forces_team(u, fm); // overwrites f with f(u(n+1))
  }
  f_current_ = !fuse;
  return {unbalanced2, shadow, strain, work};
}

void CentralDifference::advance(long n_steps) {
  if (n_steps <= 0) return;
  // f can be left as corner forces only by a fused step, so an operator that cannot fuse always
  // has f current here.
  const bool fuse = op_.has_corner_forces();
  bool f_stale = !f_current_;
  // One parallel region for all the steps: a barrier between them instead of a fork and a join.
#pragma omp parallel if (op_.use_threads()) firstprivate(f_stale)
  for (long s = 0; s < n_steps; ++s) {
    update_team(fuse, f_stale);
    if (fuse)
      op_.corner_forces_team(u_.data());
    else
      op_.internal_forces_team(u_.data(), f_.data());
    f_stale = fuse;
  }
  f_current_ = !fuse;
}

double choose_time_step(double critical_time_step, model::Damping damping,
                        double damping_coefficient, double safety, double given) {
  if (given > 0.0) return given;
  const double damping_factor =
      damping == model::Damping::local ? 1.0 / std::sqrt(1.0 + damping_coefficient) : 1.0;
  return safety * damping_factor * critical_time_step;
}

void check_stability(const char* driver, long step, double energy, double put_in,
                     const char* put_in_what, double growth_limit, double dt,
                     double critical_time_step, bool finite) {
  if (finite && std::isfinite(energy) && energy <= growth_limit * put_in + 1e-300) return;
  std::ostringstream msg;
  msg.precision(4);
  msg << driver << ": unstable at step " << step << ": the energy " << energy << " J is "
      << (put_in > 0 ? energy / put_in : INFINITY) << " times the energy put in (" << put_in_what
      << ": " << put_in << " J). Time step dt = " << dt
      << " s; estimated critical step 2/sqrt(lambda_max) = " << critical_time_step
      << " s (dt/dt_crit = " << dt / critical_time_step
      << "). Lower solver.explicit.time_step_safety (valid range (0, 2]; below 1 is stable) or "
         "solver.explicit.time_step.";
  throw StabilityError(msg.str());
}

ExplicitResult run_explicit(const ForceOperator& op, const model::Constraints& constraints,
                            const std::vector<double>& f_ext, const ExplicitOptions& opt,
                            std::vector<double> u0, std::vector<double> v0) {
  const auto t_start = std::chrono::steady_clock::now();
  const int n = op.n_dofs();
  const std::vector<double>& m = op.lumped_mass();
  std::vector<char> fixed(n, 0);
  for (int d : constraints.dofs)
    fixed[d] = 1;

  ExplicitResult r;
  const EigenEstimate eig = estimate_max_eigenvalue(op, fixed);
  r.lambda_max = eig.lambda_max;
  r.critical_time_step = critical_time_step(eig);
  r.time_step = choose_time_step(r.critical_time_step, opt.damping, opt.damping_coefficient,
                                 opt.time_step_safety, opt.time_step);
  const double dt = r.time_step;

  CentralDifference cd(op, constraints, f_ext, opt.damping, opt.damping_coefficient, dt,
                       std::move(u0), std::move(v0));
  std::vector<double> mv(n);
  for (int i = 0; i < n; ++i)
    mv[i] = m[i] * cd.v()[i];
  const double e_initial = 0.5 * dot(mv, cd.v()) + 0.5 * dot(cd.u(), cd.f());
  const double f_ext_norm = std::sqrt(dot(f_ext, f_ext));
  // Fallback for the first steps (u = 0): 1 % of the highest frequency.
  const double fallback_omega = 0.01 * std::sqrt(r.lambda_max);
  if (opt.damping == model::Damping::viscous) cd.update_viscous_coefficient(fallback_omega);

  for (long step = 1; step <= opt.max_steps; ++step) {
    // The steps up to the next check in one go (the same bits as one step(false) each).
    const long next_check = std::min(
        (step + opt.check_interval - 1) / opt.check_interval * opt.check_interval, opt.max_steps);
    cd.advance(next_check - step);
    step = next_check;
    const CentralDifference::StepStats stats = cd.step(true);
    r.steps = step;

    // Unbalanced-force ratio (at the state before this step's update).
    const double f_norm = std::sqrt(dot(cd.f(), cd.f()));
    r.residual_ratio = std::sqrt(stats.unbalanced2) / std::max({f_ext_norm, f_norm, 1e-300});
    double kinetic_plain = 0.0;
    for (int i = 0; i < n; ++i)
      kinetic_plain += 0.5 * m[i] * cd.v()[i] * cd.v()[i];
    const double strain = 0.5 * dot(cd.u(), cd.f());
    const double work = dot(f_ext, cd.u());
    if (opt.record_energy) // the shadow energy's pair: strain and work at u_n (explicit_solver.h)
      r.energy.push_back({step, stats.kinetic_shadow, kinetic_plain, stats.strain_energy,
                          stats.external_work, r.residual_ratio});
    const double energy = kinetic_plain + strain;
    const double put_in = e_initial + std::abs(work);
    check_stability("explicit solver", step, energy, put_in,
                    "the initial energy and the work of the loads", opt.growth_limit, dt,
                    r.critical_time_step, std::isfinite(r.residual_ratio));
    if (opt.damping == model::Damping::viscous) cd.update_viscous_coefficient(fallback_omega);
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

} // namespace psm::solver

#pragma once
// Central differences (leapfrog) with damping for a ForceOperator: the time integrator knows
// nothing of springs. Loads and prescribed displacements are applied at t = 0 and held; the run
// stops at equilibrium (unbalanced-force ratio below the tolerance) or at max_steps.
#include "common/model/boundary.h"
#include "common/model/options.h"
#include "solver/model/spring_model.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace psm::solver {

/// The damping of the explicit solver (solver.explicit.damping): none, local or viscous.

/// The solver's stability guard fired (energy growth or a non-finite value).
class StabilityError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The time step of an explicit run, for both drivers: `given` where > 0, else safety x dt_crit,
/// times 1/sqrt(1 + alpha) under local damping (which stiffens the highest mode: at the limit its
/// velocity flips sign every step, so -alpha |F| sign(v) points along F and the step sees
/// (1 + alpha) F; docs/spring-model.md, "The critical time step").
double choose_time_step(double critical_time_step, model::Damping damping,
                        double damping_coefficient, double safety, double given);

/// The stability guard of both drivers: throws StabilityError when `finite` is false, the energy
/// is not finite, or it exceeds growth_limit times the energy put in, naming the driver, the
/// step, the energy against what was put in (`put_in_what`), dt against dt_crit and the keys to
/// change.
void check_stability(const char* driver, long step, double energy, double put_in,
                     const char* put_in_what, double growth_limit, double dt,
                     double critical_time_step, bool finite = true);

/// The energies of check step n: kinetic + strain - external_work is leapfrog's exact invariant
/// of a linear system (docs/spring-model.md, "Energy of the explicit step").
struct EnergySample {
  long step = 0;
  double kinetic = 0.0;       ///< 1/2 v(n-1/2).M v(n+1/2)
  double kinetic_plain = 0.0; ///< 1/2 v(n+1/2).M v(n+1/2)
  double strain = 0.0;        ///< 1/2 u_n.K u_n: at the u of step n's forces, not u(n+1)
  double external_work = 0.0; ///< f_ext.u_n
  double residual_ratio = 0.0;
};

struct ExplicitOptions {
  model::Damping damping = model::Damping::local;
  double damping_coefficient = 0.7;
  /// 0: safety * critical step from the eigenvalue estimate (times 1/sqrt(1 + alpha) with local
  /// damping, which makes the highest mode stiffer by 1 + alpha).
  double time_step = 0.0;
  double time_step_safety = 0.9;
  long max_steps = 2000000;
  double tolerance = 1e-9; ///< unbalanced-force ratio for equilibrium
  long check_interval = 100;
  bool stop_at_equilibrium = true;
  /// The guard fires when 1/2 v.M v + 1/2 u.K u exceeds growth_limit times the energy put in
  /// (initial energy + |external work|). A stable leapfrog run at 0.95 of the critical step
  /// stays below about 10x (the high modes' kinetic energy is over-counted by 1/(1-(w dt/2)^2)).
  double growth_limit = 100.0;
  bool record_energy = false;
};

struct ExplicitResult {
  std::vector<double> u, v;
  long steps = 0;
  double time_step = 0.0;
  double critical_time_step = 0.0; ///< estimated, 2/sqrt(lambda_max)
  double lambda_max = 0.0;
  bool converged = false;
  double residual_ratio = 0.0;
  double seconds = 0.0;
  std::vector<EnergySample> energy;
};

/// One leapfrog integrator for an operator: v(n+1/2) = v(n-1/2) + dt M^-1 (f_ext - f(u_n) +
/// damping), u(n+1) = u(n) + dt v(n+1/2). Prescribed dofs keep their values.
class CentralDifference {
public:
  CentralDifference(const ForceOperator& op, const model::Constraints& constraints,
                    const std::vector<double>& f_ext, model::Damping damping,
                    double damping_coefficient, double time_step, std::vector<double> u0,
                    std::vector<double> v0);
  struct StepStats {
    double unbalanced2 = 0.0;    ///< |f_ext - f(u_n)|^2 over the free dofs
    double kinetic_shadow = 0.0; ///< 1/2 v(n-1/2).M v(n+1/2)
    /// 1/2 u_n.f(u_n) (u_n.K.u_n / 2 of a linear operator) and f_ext.u_n: with kinetic_shadow,
    /// leapfrog's exact invariant of a linear system, shadow + strain - work (not with the u
    /// after the step, half a step off).
    double strain_energy = 0.0;
    double external_work = 0.0;
  };
  /// One step; with_stats = false skips the sums of StepStats (returned as 0), which lets
  /// the update loop vectorise: ask for them only on the steps that check.
  StepStats step(bool with_stats = true);
  /// n_steps steps without statistics in one parallel region: the same bits as n_steps calls of
  /// step(false), without a fork and a join per step.
  void advance(long n_steps);
  /// Displacement control: prescribed dof i moves by dt * v_dof[i] each step (v_dof has n_dofs
  /// entries, zero on the free dofs; empty: prescribed dofs keep their values).
  void set_prescribed_velocities(std::vector<double> v_dof);
  /// Holds the prescribed dofs where they are (true) or moves them on (false).
  void pause_loading(bool paused) { paused_ = paused; }
  /// Viscous damping: c = 2 xi omega with omega^2 = u.K u / u.M u (Underwood).
  void update_viscous_coefficient(double fallback_omega);
  const std::vector<double>& u() const { return u_; }
  const std::vector<double>& v() const { return v_; }
  const std::vector<double>& f() const; ///< dPi/du at the current u (gathered if left as corners)
  /// dPi/du of one dof at the current u (summed from the corners if f is left as corners, with
  /// the gather's order: the same bits as f()[dof]) without gathering every particle.
  double force(int dof) const;
  std::vector<double>& u() { return u_; }
  std::vector<double>& v() { return v_; }

private:
  void update_team(bool fuse, bool f_stale);
  const ForceOperator& op_;
  const std::vector<double>& f_ext_;
  const std::vector<double>& m_;
  std::vector<double> inv_m_; ///< 1 / m per free dof, 0 per fixed one
  std::vector<char> fixed_;
  std::vector<double> free_; ///< 1 on a free dof, 0 on a fixed one (a mask the loop multiplies)
  model::Damping damping_;
  double alpha_;
  double dt_;
  double c_viscous_ = 0.0;
  std::vector<double> u_, v_;
  mutable std::vector<double> f_;
  mutable bool f_current_ = true; ///< false: f is still in the operator's corner forces
  std::vector<double> pv_;
  bool paused_ = false;
};

/// u0, v0: initial displacement and velocity (empty = zero); prescribed dofs are set to their
/// values. Throws StabilityError with a message naming the step, the energy growth, the time
/// step, the estimated critical step and the key to change.
ExplicitResult run_explicit(const ForceOperator& op, const model::Constraints& constraints,
                            const std::vector<double>& f_ext, const ExplicitOptions& options,
                            std::vector<double> u0 = {}, std::vector<double> v0 = {});

} // namespace psm::solver

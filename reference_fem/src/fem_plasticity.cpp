// Mohr-Coulomb with the tension cut-off: displacement control in load increments, Newton with
// the consistent tangent and a backtracking line search, automatic cutting of an increment that
// does not converge (as in deal.II step-42, without its contact).
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

namespace {

MohrCoulombParameters parameters_of(const cases::CaseSpec& spec) {
  const model::Material& m = spec.material;
  if (m.plane_state != model::PlaneState::plane_strain)
    throw cases::CaseError(spec.file, "material.plane_state", model::to_string(m.plane_state),
                           "the FEM Mohr-Coulomb model is plane strain only (valid: plane-strain)");
  if (!(m.cohesion > 0.0))
    throw cases::CaseError(spec.file, "material.cohesion", std::to_string(m.cohesion),
                           "must be > 0 for the FEM Mohr-Coulomb model");
  MohrCoulombParameters p;
  p.youngs_modulus = m.youngs_modulus;
  p.poissons_ratio = m.poissons_ratio;
  p.cohesion = m.cohesion;
  p.friction_angle = m.friction_angle;
  p.dilation_angle =
      m.flow_rule == model::FlowRule::associated ? m.friction_angle : m.dilation_angle;
  if (p.dilation_angle > p.friction_angle)
    throw cases::CaseError(spec.file, "material.dilation_angle", std::to_string(m.dilation_angle),
                           "must be <= material.friction_angle = " +
                               std::to_string(m.friction_angle));
  p.tensile_strength = m.tensile_strength;
  p.cohesion_softening = spec.fem.cohesion_softening_modulus;
  p.tensile_softening = spec.fem.tensile_softening_modulus;
  return p;
}

/// The history of every cell (the last converged state) and its state at the current iterate.
struct PlasticState {
  std::vector<Vec4> eps_p, eps_p_trial;                  ///< plastic strains
  std::vector<std::array<double, 2>> kappa, kappa_trial; ///< softening variables: shear, tension
  std::vector<Mat4> tangent;
  std::vector<Vec4> stress;
  std::vector<Region> region;

  PlasticState(std::size_t n_cells, const Mat4& elastic_d)
      : eps_p(n_cells, Vec4{}), eps_p_trial(n_cells, Vec4{}), kappa(n_cells, {0.0, 0.0}),
        kappa_trial(kappa), tangent(n_cells, elastic_d), stress(n_cells, Vec4{}),
        region(n_cells, Region::elastic) {}
  /// The iterate becomes the converged state (the end of an increment).
  void accept() {
    eps_p = eps_p_trial;
    kappa = kappa_trial;
  }
  long n_plastic() const {
    return std::count_if(region.begin(), region.end(),
                         [](Region r) { return r != Region::elastic; });
  }
};

/// The load time and its increment: equal increments, halved where Newton fails (at most
/// fem.max_cutbacks successive halvings), grown back by 2 per converged increment.
struct IncrementController {
  double duration, dt_nominal, t = 0.0, dt;
  long max_cutbacks;
  int cut_level = 0;
  long step = 0, cutbacks = 0;

  IncrementController(double duration_, long increments, long max_cutbacks_)
      : duration(duration_), dt_nominal(duration_ / static_cast<double>(increments)),
        dt(dt_nominal), max_cutbacks(max_cutbacks_) {}
  bool finished() const { return !(t < duration * (1.0 - 1e-12)); }
  double next_time() const { return std::min(duration, t + dt); }
  /// After an increment that did not converge: false when no cutback is left.
  bool cut_back() {
    if (++cut_level > max_cutbacks) return false;
    ++cutbacks;
    dt *= 0.5;
    return true;
  }
  void accept(double t_new) {
    t = t_new;
    ++step;
    if (cut_level > 0) { // grow back towards the nominal increment
      dt = std::min(dt_nominal, 2.0 * dt);
      --cut_level;
    }
  }
};

} // namespace

/// One Mohr-Coulomb run on a FemProblem's discretization, in stages as in step-42: the state
/// at an iterate (assemble_state), Newton with its line search (solve_newton, line_search), the
/// increment controller, then record_curve_point and write_summary.
class FemProblem::Impl::MohrCoulombRun {
public:
  explicit MohrCoulombRun(FemProblem::Impl& p)
      : p_(p), spec_(p.input.spec), model_(parameters_of(spec_)),
        state_(p.disc.cells.size(), p.mat.elastic_d),
        increments_(checked_duration(spec_), spec_.loading.increments, spec_.fem.max_cutbacks) {
    p_.sys.solution.reinit(p_.disc.dof_handler.n_dofs());
    f_int_.reinit(p_.disc.dof_handler.n_dofs());
  }

  void run() {
    p_.out.curve.clear();
    if (!p_.curve_dofs().empty())
      p_.out.curve.push_back(p_.curve_point(0, 0.0, p_.sys.solution, f_int_));
    while (!increments_.finished()) {
      const double t_new = increments_.next_time();
      dealii::Vector<double> u = p_.sys.solution;
      long it = 0;
      const bool converged = solve_newton(t_new, u, it);
      newton_total_ += it;
      if (!converged) {
        if (!increments_.cut_back()) throw_not_converged(t_new);
        continue;
      }
      max_newton_ = std::max(max_newton_, it);
      state_.accept();
      p_.sys.solution = u;
      increments_.accept(t_new);
      if (record_curve_point()) break;
    }
    write_summary();
  }

private:
  static double checked_duration(const cases::CaseSpec& spec) {
    const double duration = spec.loading.duration;
    if (!(duration > 0.0))
      throw cases::CaseError(spec.file, "loading.duration", std::to_string(duration),
                             "must be > 0 for an incremental (Mohr-Coulomb) FEM run");
    return duration;
  }

  /// The state at u: stresses, tangents, trial plastic strains; returns |r| on the free dofs.
  double assemble_state(const dealii::Vector<double>& u, double load_factor) {
    const Mat4& elastic_d = p_.mat.elastic_d;
    for (std::size_t c = 0; c < state_.stress.size(); ++c) {
      const StressUpdate s = model_.update(p_.cell_strain(p_.disc.cells[c], u), state_.eps_p[c],
                                           state_.kappa[c][0], state_.kappa[c][1]);
      state_.kappa_trial[c] = {s.kappa_shear, s.kappa_tension};
      state_.stress[c] = s.stress;
      // A perfectly plastic state can leave the structure's tangent singular (a uniform bar at
      // the cut-off: any distribution of the plastic strain along it). 1e-8 of the elastic
      // stiffness keeps it regular; Newton then contracts by ~1e-8 an iteration near there.
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          state_.tangent[c][i][j] = s.tangent[i][j] + 1e-8 * elastic_d[i][j];
      state_.eps_p_trial[c] = s.plastic_strain;
      state_.region[c] = s.region;
    }
    p_.internal_forces(state_.stress, f_int_);
    double r2 = 0.0;
    for (std::size_t i = 0; i < f_int_.size(); ++i)
      if (!p_.disc.prescribed.count(i)) {
        const double r = f_int_[i] - load_factor * p_.sys.f_ext[i]; // Eq. r = f_int - f_ext
        r2 += r * r;
      }
    if (!std::isfinite(r2)) throw std::runtime_error("non-finite residual");
    return std::sqrt(r2);
  }

  /// |f| of the reactions and the loads: the scale of the Newton tolerance.
  double force_scale(double load_factor) const {
    double s2 = 0.0;
    for (std::size_t i = 0; i < f_int_.size(); ++i) {
      const double f = p_.disc.prescribed.count(i) ? f_int_[i] : load_factor * p_.sys.f_ext[i];
      s2 += f * f;
    }
    return std::sqrt(s2);
  }

  /// Newton from u to the prescribed values at t_new; `it` the iterations taken (one more than
  /// fem.max_newton_iterations when it did not converge). False when it did not converge or the
  /// state failed (a return mapping without an admissible set, a non-finite residual).
  bool solve_newton(double t_new, dealii::Vector<double>& u, long& it) {
    const cases::FemSettings& fs = spec_.fem;
    const double lf = t_new / increments_.duration; // loads grow with time like the displacements
    const auto target = p_.prescribed_at(t_new);
    try {
      double norm = assemble_state(u, lf);
      for (it = 1; it <= fs.max_newton_iterations; ++it) {
        p_.assemble_system(state_.tangent, state_.stress);
        for (std::size_t i = 0; i < p_.sys.rhs.size(); ++i)
          p_.sys.rhs[i] = lf * p_.sys.f_ext[i] - p_.sys.rhs[i]; // Eq. K_T du = f_ext - f_int
        std::map<global_dof_index, double> bc;
        for (const auto& [d, v] : target)
          bc[d] = v - u[d]; // 0 after the first iteration
        dealii::Vector<double> du;
        p_.solve(bc, du);
        double alpha = 1.0;
        norm = line_search(target, lf, it, norm, du, u, alpha);
        const double scale = std::max(force_scale(lf), 1e-300);
        if (p_.input.verbose)
          std::fprintf(stderr,
                       "psm_fem: newton t %.6g s iteration %ld step %g |r| %.3e scale %.3e\n",
                       t_new, it, alpha, norm, scale);
        if (norm <= fs.newton_tolerance * scale) return true;
      }
    } catch (const std::runtime_error&) {
      return false; // a failed return mapping or a non-finite state: cut the increment
    }
    return false;
  }

  /// Backtracking on |r| (halving, up to 8 times, Armijo); the first iteration (which moves the
  /// prescribed dofs) is taken whole. u becomes the accepted point, alpha its step; returns |r|.
  double line_search(const std::map<global_dof_index, double>& target, double lf, long it,
                     double norm, const dealii::Vector<double>& du, dealii::Vector<double>& u,
                     double& alpha) {
    double best = 0.0;
    dealii::Vector<double> u_try(u.size());
    for (int ls = 0; ls < 8; ++ls) {
      u_try = u;
      u_try.add(alpha, du);
      for (const auto& [d, v] : target)
        u_try[d] = v;
      best = assemble_state(u_try, lf);
      if (it == 1 || best <= (1.0 - 1e-4 * alpha) * norm) break; // Eq. Armijo on |r|
      alpha *= 0.5;
    }
    u = u_try;
    return best;
  }

  [[noreturn]] void throw_not_converged(double t_new) const {
    std::ostringstream msg;
    msg << spec_.file << ": Newton did not converge at t = " << t_new << " s (increment "
        << increments_.step + 1 << ") after fem.max_cutbacks = " << spec_.fem.max_cutbacks
        << " halvings of the "
        << "increment (raise fem.max_newton_iterations or loading.increments)";
    throw std::runtime_error(msg.str());
  }

  /// The converged increment's point of the curve; true when the run stops after the drop.
  bool record_curve_point() {
    if (p_.curve_dofs().empty()) return false;
    stopped_after_drop_ =
        p_.add_curve_point(p_.curve_point(increments_.step, increments_.t, p_.sys.solution, f_int_,
                                          state_.n_plastic()),
                           peak_);
    return stopped_after_drop_;
  }

  /// The final stresses and plastic cells, the nodal field, the peak and the run's keys.
  void write_summary() {
    const std::size_t n_cells = state_.stress.size();
    p_.out.cell_stress = state_.stress;
    p_.out.cell_state.assign(n_cells, 0.0);
    long n_plastic = 0;
    for (std::size_t c = 0; c < n_cells; ++c)
      if (state_.region[c] != Region::elastic) p_.out.cell_state[c] = 1.0, ++n_plastic;
    p_.nodal_from(p_.sys.solution);
    p_.record_peak();
    io::Summary& summary = p_.out.summary;
    summary.set("method", std::string("static-incremental-newton"));
    summary.set("failure_model", std::string("mohr-coulomb"));
    summary.set("increments", increments_.step);
    summary.set("newton_iterations", newton_total_);
    summary.set("max_newton_iterations_per_increment", max_newton_);
    summary.set("cutbacks", increments_.cutbacks);
    summary.set("n_plastic_triangles", n_plastic);
    summary.set("stopped_after_drop", stopped_after_drop_);
    summary.set("end_time", increments_.t);
  }

  FemProblem::Impl& p_;
  const cases::CaseSpec& spec_;
  const MohrCoulomb model_;
  PlasticState state_;
  IncrementController increments_;
  dealii::Vector<double> f_int_; ///< internal forces at the last state assembled
  long newton_total_ = 0, max_newton_ = 0;
  double peak_ = 0.0;
  bool stopped_after_drop_ = false;
};

void FemProblem::Impl::run_mohr_coulomb() {
  MohrCoulombRun(*this).run();
}

} // namespace psm::reference_fem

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

namespace psm::fem {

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

} // namespace

void FemProblem::Impl::run_mohr_coulomb() {
  const MohrCoulomb model(parameters_of(spec));
  const cases::FemSettings& fs = spec.fem;
  const double duration = spec.loading.duration;
  if (!(duration > 0.0))
    throw cases::CaseError(spec.file, "loading.duration", std::to_string(duration),
                           "must be > 0 for an incremental (Mohr-Coulomb) FEM run");
  const std::size_t n_cells = cells.size();
  std::vector<Vec4> eps_p(n_cells, Vec4{}), eps_p_trial(n_cells, Vec4{});
  std::vector<std::array<double, 2>> kappa(n_cells, {0.0, 0.0}), kappa_trial = kappa;
  std::vector<Mat4> tangent(n_cells, elastic_d);
  std::vector<Vec4> stress(n_cells, Vec4{});
  std::vector<Region> region(n_cells, Region::elastic);
  solution.reinit(dof_handler.n_dofs());
  dealii::Vector<double> f_int(dof_handler.n_dofs());

  // The state at u: stresses, tangents, trial plastic strains; returns |r| on the free dofs.
  const auto evaluate = [&](const dealii::Vector<double>& u, double load_factor) {
    for (std::size_t c = 0; c < n_cells; ++c) {
      const StressUpdate s =
          model.update(cell_strain(cells[c], u), eps_p[c], kappa[c][0], kappa[c][1]);
      kappa_trial[c] = {s.kappa_shear, s.kappa_tension};
      stress[c] = s.stress;
      // A perfectly plastic state can leave the structure's tangent singular (a uniform bar at
      // the cut-off: any distribution of the plastic strain along it). 1e-8 of the elastic
      // stiffness keeps it regular; Newton then contracts by ~1e-8 an iteration near there.
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          tangent[c][i][j] = s.tangent[i][j] + 1e-8 * elastic_d[i][j];
      eps_p_trial[c] = s.plastic_strain;
      region[c] = s.region;
    }
    internal_forces(stress, f_int);
    double r2 = 0.0;
    for (std::size_t i = 0; i < f_int.size(); ++i)
      if (!prescribed.count(i)) {
        const double r = f_int[i] - load_factor * f_ext[i];
        r2 += r * r;
      }
    if (!std::isfinite(r2)) throw std::runtime_error("non-finite residual");
    return std::sqrt(r2);
  };
  const auto force_scale = [&](double load_factor) {
    double s2 = 0.0;
    for (std::size_t i = 0; i < f_int.size(); ++i) {
      const double f = prescribed.count(i) ? f_int[i] : load_factor * f_ext[i];
      s2 += f * f;
    }
    return std::sqrt(s2);
  };

  long newton_total = 0, cutbacks_total = 0, step = 0, max_newton = 0;
  const double dt_nominal = duration / static_cast<double>(spec.loading.increments);
  double t = 0.0, dt = dt_nominal;
  int cut_level = 0;
  curve.clear();
  if (!curve_dofs().empty()) curve.push_back(curve_point(0, 0.0, solution, f_int));
  double peak = 0.0;
  bool stopped_after_drop = false;
  while (t < duration * (1.0 - 1e-12)) {
    const double t_new = std::min(duration, t + dt);
    const double lf = t_new / duration; // loads grow with time like the displacements
    const auto target = prescribed_at(t_new);
    dealii::Vector<double> u = solution;
    bool converged = false;
    long it = 0;
    try {
      double norm = evaluate(u, lf);
      for (it = 1; it <= fs.max_newton_iterations; ++it) {
        assemble_system(tangent, stress);
        for (std::size_t i = 0; i < system_rhs.size(); ++i)
          system_rhs[i] = lf * f_ext[i] - system_rhs[i]; // Eq. K_T du = f_ext - f_int
        std::map<global_dof_index, double> bc;
        for (const auto& [d, v] : target)
          bc[d] = v - u[d]; // 0 after the first iteration
        dealii::Vector<double> du;
        solve(bc, du);
        // Backtracking line search on |r|; the first iteration (which moves the prescribed
        // dofs) is taken whole.
        double alpha = 1.0, best = 0.0;
        dealii::Vector<double> u_try(u.size());
        for (int ls = 0; ls < 8; ++ls) {
          u_try = u;
          u_try.add(alpha, du);
          for (const auto& [d, v] : target)
            u_try[d] = v;
          best = evaluate(u_try, lf);
          if (it == 1 || best <= (1.0 - 1e-4 * alpha) * norm) break;
          alpha *= 0.5;
        }
        u = u_try;
        norm = best;
        const double scale = std::max(force_scale(lf), 1e-300);
        if (verbose)
          std::fprintf(stderr, "psm_fem: newton t %.6g s iteration %ld step %g |r| %.3e scale %.3e\n",
                       t_new, it, alpha, norm, scale);
        if (norm <= fs.newton_tolerance * scale) {
          converged = true;
          break;
        }
      }
    } catch (const std::runtime_error&) {
      converged = false; // a failed return mapping or a non-finite state: cut the increment
    }
    newton_total += it;
    if (!converged) {
      if (++cut_level > fs.max_cutbacks) {
        std::ostringstream msg;
        msg << spec.file << ": Newton did not converge at t = " << t_new << " s (increment "
            << step + 1 << ") after fem.max_cutbacks = " << fs.max_cutbacks << " halvings of the "
            << "increment (raise fem.max_newton_iterations or loading.increments)";
        throw std::runtime_error(msg.str());
      }
      ++cutbacks_total;
      dt *= 0.5;
      continue;
    }
    max_newton = std::max(max_newton, it);
    eps_p = eps_p_trial;
    kappa = kappa_trial;
    solution = u;
    t = t_new;
    ++step;
    if (cut_level > 0) { // grow back towards the nominal increment
      dt = std::min(dt_nominal, 2.0 * dt);
      --cut_level;
    }
    if (!curve_dofs().empty()) {
      const long n_plastic = std::count_if(region.begin(), region.end(),
                                           [](Region r) { return r != Region::elastic; });
      curve.push_back(curve_point(step, t, solution, f_int, n_plastic));
      const double f = std::abs(curve.back().force);
      peak = std::max(peak, f);
      if (spec.loading.stop_after_drop > 0.0 && f < spec.loading.stop_after_drop * peak) {
        stopped_after_drop = true;
        break;
      }
    }
  }
  cell_stress = stress;
  cell_state.assign(n_cells, 0.0);
  long n_plastic = 0;
  for (std::size_t c = 0; c < n_cells; ++c)
    if (region[c] != Region::elastic) cell_state[c] = 1.0, ++n_plastic;
  nodal_from(solution);
  record_peak();
  summary.set("method", std::string("static-incremental-newton"));
  summary.set("failure_model", std::string("mohr-coulomb"));
  summary.set("increments", step);
  summary.set("newton_iterations", newton_total);
  summary.set("max_newton_iterations_per_increment", max_newton);
  summary.set("cutbacks", cutbacks_total);
  summary.set("n_plastic_triangles", n_plastic);
  summary.set("stopped_after_drop", stopped_after_drop);
  summary.set("end_time", t);
}

} // namespace psm::fem

// CaseRun stages of a failure or displacement-controlled scene: the quasi-static explicit driver
// or the event-driven driver, and their outputs (curve.csv, broken_springs.csv in break order,
// mesh.vtu, field.csv, triangles.csv and particles.csv with the particle fields).
#include "common/io/atomic_file.h"
#include "common/mesh/io.h"
#include "solver/drivers/run_case.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace psm::solver {

std::vector<int> CaseRun::curve_dofs(double& side_length) const {
  std::vector<int> dofs;
  const model::CurveSide side = cases::curve_side(spec_, mesh_);
  side_length = side.length;
  for (int p : side.nodes)
    dofs.push_back(2 * p + side.component);
  if (spec_.outputs.curve == "none")
    for (size_t k = 0; k < constraints_.dofs.size(); ++k)
      if (constraints_.velocities[k] != 0.0) dofs.push_back(constraints_.dofs[k]);
  return dofs;
}

void CaseRun::set_failure_summary(const std::vector<io::CurvePoint>& curve) {
  long tension = 0, shear = 0;
  for (int e = 0; e < failure_->topology().n_edges(); ++e) {
    tension += failure_->state().mode(e) == FailureMode::tension;
    shear += failure_->state().mode(e) == FailureMode::shear;
  }
  for (const auto& [key, value] : cases::curve_quantities(spec_, mesh_, curve))
    summary_.set(key, value); // the keys and definitions of both solvers
  summary_.set("broken_springs", static_cast<long>(failure_->state().n_broken()));
  summary_.set("broken_tension", tension);
  summary_.set("broken_shear", shear);
  summary_.set("damaged_triangles", static_cast<long>(failure_->state().n_damaged()));
  summary_.set("free_particles", static_cast<long>(failure_->contacts().n_particles()));
  if (!breaks_.empty()) { // where and when the first spring broke
    const Edge& e = failure_->topology().edge(breaks_.front().edge);
    summary_.set("first_break_force", breaks_.front().force);
    summary_.set("first_break_displacement", breaks_.front().displacement);
    summary_.set("first_break_x", 0.5 * (mesh_.points[e.a].x + mesh_.points[e.b].x));
    summary_.set("first_break_y", 0.5 * (mesh_.points[e.a].y + mesh_.points[e.b].y));
    summary_.set("first_break_mode", std::string(name_of(breaks_.front().mode)));
  }
}

double CaseRun::wave_round_trip() const {
  // 2 L / c_p: L the specimen's extent along the curve's direction, c_p = sqrt(D11 / rho) the
  // P-wave speed of region 0 (plane strain or stress as the case says).
  const model::CurveSide side = cases::curve_side(spec_, mesh_);
  double lo = INFINITY, hi = -INFINITY;
  for (const mesh::Point& p : mesh_.points) {
    const double x = side.component == 0 ? p.x : p.y;
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  const double c_p = std::sqrt(failure_->elastic().elasticity().d11 / spec_.material.density);
  return 2.0 * (hi - lo) / c_p;
}

void CaseRun::solve_quasi_static() {
  const cases::ExplicitSettings& es = spec_.solver.explicit_settings;
  QuasiStaticOptions opt;
  set_explicit_options(es, opt);
  opt.duration = spec_.loading.duration;
  opt.stop_after_drop = spec_.loading.stop_after_drop;
  opt.hold_tolerance = spec_.loading.hold_tolerance;
  opt.curve_points = spec_.outputs.curve_points;
  double side_length = 0.0;
  opt.curve_dofs = curve_dofs(side_length);
  for (const cases::ReactionGroup& g : reaction_groups_)
    opt.reaction_dofs.push_back(g.dofs);
  opt.rate_control = spec_.loading.rate_control;
  opt.servo_tolerance = spec_.loading.servo_tolerance;
  opt.elastic_start = spec_.loading.elastic_start;
  opt.cascade = spec_.loading.cascade;
  opt.round_trip_seconds = wave_round_trip();
  opt.force_window_seconds = spec_.loading.force_window * opt.round_trip_seconds;
  summary_.set("force_window_seconds", opt.force_window_seconds);
  try {
    qs_ = run_quasi_static(*failure_, constraints_, f_ext_, opt);
  } catch (const StabilityError& e) {
    throw StabilityError(spec_.file + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw cases::CaseError(spec_.file, "loading.duration", std::to_string(opt.duration), e.what());
  }
  u_ = qs_.u;
  curve_ = qs_.curve;
  breaks_ = qs_.breaks;
  summary_.set("method", std::string("quasi-static explicit"));
  set_failure_summary(curve_);
  summary_.set("contacts", failure_->contacts().n_contacts());
  summary_.set("stopped_after_drop", qs_.stopped_after_drop);
  summary_.set("boundary_work", qs_.boundary_work);
  summary_.set("max_energy_ratio", qs_.max_energy_ratio);
  summary_.set("hold_steps", qs_.hold_steps);
  summary_.set("peak_force_raw", qs_.peak_force_raw);
  summary_.set("peak_force_window", qs_.peak_force_window);
  summary_.set("peak_force_window_lag_bound", qs_.peak_lag_bound);
  summary_.set("wave_round_trip_seconds", opt.round_trip_seconds);
  summary_.set("force_window_steps", qs_.force_window_steps);
  summary_.set("rate_control", std::string(model::name_of(opt.rate_control)));
  summary_.set("cascade", std::string(model::name_of(opt.cascade)));
  summary_.set("loading_time", qs_.loading_time);
  if (opt.elastic_start > 0.0) {
    summary_.set("elastic_start", opt.elastic_start);
    summary_.set("elastic_start_time", qs_.start_time);
    summary_.set("first_failure_time_static", qs_.first_failure_time);
  }
  if (opt.rate_control == model::RateControl::servo) summary_.set("servo_min_speed", qs_.min_speed);
  summary_.set("explicit_steps", qs_.steps);
  summary_.set("explicit_time_step", qs_.time_step);
  summary_.set("explicit_critical_time_step", qs_.critical_time_step);
  summary_.set("explicit_seconds", qs_.seconds);
  summary_.set("time_to_peak_seconds", qs_.time_to_peak_seconds);
  summary_.set("explicit_triangle_updates_per_second",
               qs_.seconds > 0 ? static_cast<double>(qs_.steps) *
                                     failure_->elastic().n_triangles() / qs_.seconds
                               : 0.0);
}

void CaseRun::solve_event_driven() {
  const cases::EventDrivenSettings& es = spec_.solver.event_driven;
  EventDrivenOptions opt;
  opt.duration = spec_.loading.duration;
  opt.stop_after_drop = spec_.loading.stop_after_drop;
  opt.max_events = es.max_events;
  opt.refactor_interval = es.refactor_interval;
  opt.pair_tolerance = es.pair_tolerance;
  opt.max_pair_iterations = es.max_pair_iterations;
  double side_length = 0.0;
  opt.curve_dofs = curve_dofs(side_length);
  for (const cases::ReactionGroup& g : reaction_groups_)
    opt.reaction_dofs.push_back(g.dofs);
  try {
    ev_ = run_event_driven(*failure_, constraints_, f_ext_, opt);
  } catch (const std::invalid_argument& e) {
    throw cases::CaseError(spec_.file, "solver.method",
                           std::string(model::name_of(spec_.solver.method)), e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(spec_.file + ": " + e.what());
  }
  u_ = ev_.u;
  curve_ = ev_.curve;
  breaks_ = ev_.events;
  summary_.set("method", std::string("event-driven"));
  set_failure_summary(curve_);
  summary_.set("n_events", static_cast<long>(ev_.events.size()));
  summary_.set("peak_event", ev_.peak_event);
  summary_.set("stop_reason", ev_.stop_reason);
  summary_.set("n_factorizations", ev_.n_factorizations);
  summary_.set("n_rank_one_updates", ev_.n_rank_one);
  summary_.set("max_pair_iterations", ev_.max_pair_iterations);
  summary_.set("event_seconds", ev_.seconds);
  summary_.set("time_to_peak_seconds", ev_.time_to_peak_seconds);
  summary_.set("events_per_second",
               ev_.seconds > 0 ? static_cast<double>(ev_.events.size()) / ev_.seconds : 0.0);
}

void CaseRun::output_failure_results() {
  io::write_curve(out_dir_ + "/curve.csv", curve_, cases::reaction_keys(reaction_groups_));
  io::AtomicFile broken(out_dir_ + "/broken_springs.csv");
  broken.stream() << "order,step,time,load_factor,displacement,force,mode,edge,a,b,x,y\n";
  for (size_t k = 0; k < breaks_.size(); ++k) {
    const BreakEvent& b = breaks_[k];
    const Edge& ed = failure_->topology().edge(b.edge);
    broken.stream() << k + 1 << ',' << b.step << ',' << b.time << ',' << b.load_factor << ','
                    << b.displacement << ',' << b.force << ',' << name_of(b.mode) << ',' << b.edge
                    << ',' << ed.a << ',' << ed.b << ','
                    << 0.5 * (mesh_.points[ed.a].x + mesh_.points[ed.b].x) << ','
                    << 0.5 * (mesh_.points[ed.a].y + mesh_.points[ed.b].y) << '\n';
  }
  broken.commit();
  if (spec_.outputs.fields) {
    std::vector<double> stress;
    failure_->stresses().particle_stresses(u_.data(), stress);
    std::vector<double> damaged(mesh_.n_triangles());
    for (int t = 0; t < mesh_.n_triangles(); ++t)
      damaged[t] = failure_->state().is_damaged(t) ? 1.0 : 0.0;
    const std::vector<double> damage = particle_damage(failure_->topology(), failure_->state());
    const std::vector<double> shear =
        equivalent_shear_strain(failure_->topology(), u_.data()); // Eq. 36
    // The stresses both solvers write (docs/results.md): per triangle what it carries (D B u
    // while intact, the virial of its springs once damaged), per particle the criterion's.
    std::vector<double> ts3;
    failure_->stresses().triangle_stresses(u_.data(), ts3);
    std::vector<cases::StressState> ts(mesh_.triangles.size()), ps(mesh_.points.size());
    for (size_t t = 0; t < ts.size(); ++t)
      ts[t] = cases::stress_state(spec_.material, ts3[3 * t], ts3[3 * t + 1], ts3[3 * t + 2]);
    for (size_t i = 0; i < ps.size(); ++i)
      ps[i] =
          cases::stress_state(spec_.material, stress[3 * i], stress[3 * i + 1], stress[3 * i + 2]);
    cases::write_field_csv(out_dir_ + "/field.csv", mesh_, u_, ps,
                           {{"damage", damage}, {"equivalent_shear_strain", shear}});
    cases::write_triangles_csv(out_dir_ + "/triangles.csv", mesh_, ts);
    write_vtu_with_stresses({{"displacement", 2, u_},
                             {"damage", 1, damage},
                             {"equivalent_shear_strain", 1, shear},
                             {"stress", 3, stress}},
                            {{"damaged", 1, damaged}}, ts, ps);
    // The same particle fields as CSV, for plots (reports/fig_particle_field.gp).
    io::AtomicFile particles(out_dir_ + "/particles.csv");
    particles.stream().precision(10);
    particles.stream() << "particle,x,y,ux,uy,damage,equivalent_shear_strain,sxx,syy,sxy\n";
    for (int i = 0; i < mesh_.n_points(); ++i)
      particles.stream() << i << ',' << mesh_.points[i].x << ',' << mesh_.points[i].y << ','
                         << u_[2 * i] << ',' << u_[2 * i + 1] << ',' << damage[i] << ',' << shear[i]
                         << ',' << stress[3 * i] << ',' << stress[3 * i + 1] << ','
                         << stress[3 * i + 2] << '\n';
    particles.commit();
  }
  write_summary();
}

} // namespace psm::solver

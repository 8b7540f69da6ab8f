#include "solver/drivers/run_case.h"

#include "common/cases/exact.h"
#include "common/cases/results.h"
#include "common/cases/results_vtu.h"
#include "common/cases/scene_summary.h"
#include "common/io/atomic_file.h"
#include "common/io/build_info.h"
#include "common/measure/apparent_moduli.h"
#include "common/mesh/io.h"
#include "solver/drivers/measures.h"
#include "solver/integrators/explicit_solver.h"
#include "solver/integrators/static_solver.h"

#include <chrono>
#include <filesystem>
#include <sstream>

#include <omp.h>

namespace psm::solver {

cases::Registries solver_registries() {
  return {calibration_names(), force_kernel_names()};
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

CaseRun::CaseRun(cases::CaseSpec spec, std::string out_dir, std::string variant_id)
    : spec_(std::move(spec)), out_dir_(std::move(out_dir)), variant_id_(std::move(variant_id)) {}

void CaseRun::setup_system() {
  mesh_ = cases::build_mesh(spec_);
  constraints_ = cases::build_constraints(spec_, mesh_);
  cases::check_rigid_modes(spec_, mesh_, constraints_);
  f_ext_ = cases::build_load_vector(spec_, mesh_);
  reaction_groups_ = cases::reaction_groups(spec_, mesh_);
  const mesh::MeshQuality q = mesh::quality(mesh_);
  summary_.set("case", spec_.name);
  summary_.set("variant", variant_id_);
  summary_.set("solver_code", std::string("particle-spring"));
  cases::set_scene_summary(summary_, spec_, mesh_, q, cases::distribution_name(spec_));
}

void CaseRun::assemble_system() {
  bool controlled = false;
  for (double v : constraints_.velocities)
    controlled = controlled || v != 0.0;
  const std::optional<Calibration> cal = find_calibration(spec_.model.calibration);
  if (!cal) throw std::logic_error("calibration not validated by the loader");
  const ForceKernel kernel = parse_force_kernel(spec_.solver.force_kernel);
  summary_.set("calibration", spec_.model.calibration);
  if (spec_.model.features == model::Features::failure || controlled) {
    if (!controlled)
      throw cases::CaseError(spec_.file, "boundary_conditions", "",
                             "model.features = failure needs displacement control: a boundary "
                             "condition with vx or vy (and loading.duration > 0)");
    FailureSettings fs;
    fs.enabled = spec_.model.features == model::Features::failure;
    fs.criterion = spec_.model.criterion;
    fs.particle_stress = spec_.model.particle_stress;
    fs.strength = make_strength(spec_.material);
    failure_ = std::make_unique<FailureModel>(mesh_, spec_.material, spec_.geometry.thickness,
                                              StiffnessSource{false, *cal}, kernel, fs);
    summary_.set("force_kernel", std::string(name_of(failure_->elastic().kernel())));
    summary_.set("criterion", fs.enabled ? std::string(model::name_of(fs.criterion))
                                         : std::string("none (elastic)"));
    if (fs.enabled && fs.criterion == model::Criterion::particle_stress)
      summary_.set("particle_stress", std::string(model::name_of(fs.particle_stress)));
    summary_.set("n_edges", static_cast<long>(failure_->topology().n_edges()));
    summary_.set("n_indefinite_triangles",
                 static_cast<long>(failure_->elastic().n_indefinite_triangles()));
    return;
  }
  model_ =
      std::make_unique<SpringModel>(mesh_, cases::region_materials(spec_), spec_.geometry.thickness,
                                    StiffnessSource{false, *cal}, kernel);
  summary_.set("force_kernel", std::string(name_of(model_->kernel())));
  summary_.set("criterion", std::string("none (elastic)"));
  summary_.set("n_indefinite_triangles", static_cast<long>(model_->n_indefinite_triangles()));
}

void CaseRun::solve() {
  solve_seconds_ = 0.0;
  if (failure_) {
    const auto t0 = std::chrono::steady_clock::now();
    if (spec_.solver.method == model::SolverMethod::event_driven)
      solve_event_driven();
    else
      solve_quasi_static();
    solve_seconds_ = seconds_since(t0);
    return;
  }
  // Model only what the scene needs: an elastic scene is solved statically unless the case asks
  // for the explicit solver, whose oracle is then the static solve (timed apart: oracle_seconds).
  const bool use_explicit = spec_.solver.method == model::SolverMethod::explicit_;
  double oracle_seconds = 0.0;
  if (use_explicit) {
    solve_explicit_elastic(oracle_seconds);
  } else {
    u_ = solve_static_timed(solve_seconds_).u;
    summary_.set("method", std::string("static"));
  }
  measure_elastic(use_explicit, oracle_seconds);
}

StaticResult CaseRun::solve_static_timed(double& seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  StaticResult r = solve_static(*model_, constraints_, f_ext_);
  seconds += seconds_since(t0);
  summary_.set("factorization", r.factorization);
  summary_.set("static_relative_residual", r.relative_residual);
  summary_.set("static_assemble_seconds", r.assemble_seconds);
  summary_.set("static_solve_seconds", r.solve_seconds);
  return r;
}

void CaseRun::solve_explicit_elastic(double& oracle_seconds) {
  const cases::ExplicitSettings& es = spec_.solver.explicit_settings;
  ExplicitOptions opt;
  set_explicit_options(es, opt);
  opt.tolerance = es.tolerance;
  ExplicitResult ex;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    ex = run_explicit(*model_, constraints_, f_ext_, opt);
  } catch (const StabilityError& e) {
    throw StabilityError(spec_.file + ": " + e.what());
  }
  solve_seconds_ += seconds_since(t0);
  const StaticResult st = solve_static_timed(oracle_seconds);

  u_ = ex.u;
  summary_.set("method", std::string("explicit"));
  summary_.set("explicit_steps", ex.steps);
  summary_.set("explicit_time_step", ex.time_step);
  summary_.set("explicit_critical_time_step", ex.critical_time_step);
  summary_.set("explicit_converged", ex.converged);
  summary_.set("explicit_residual_ratio", ex.residual_ratio);
  summary_.set("explicit_seconds", ex.seconds);
  summary_.set("explicit_triangle_updates_per_second",
               ex.seconds > 0 ? static_cast<double>(ex.steps) * model_->n_triangles() / ex.seconds
                              : 0.0);
  summary_.set("explicit_vs_static", max_relative_difference(ex.u, st.u));
  if (!ex.converged) {
    std::ostringstream msg;
    msg << spec_.file << ": explicit solver did not reach equilibrium: unbalanced-force ratio "
        << ex.residual_ratio << " > solver.explicit.tolerance = " << es.tolerance << " after "
        << "solver.explicit.max_steps = " << es.max_steps
        << " steps (raise max_steps, or use solver.method: static for an elastic scene)";
    throw std::runtime_error(msg.str());
  }
}

void CaseRun::measure_elastic(bool use_explicit, double oracle_seconds) {
  if (spec_.outputs.apparent_moduli) {
    const measure::ApparentModuli a = measure::apparent_moduli(spec_, mesh_, u_); // Eq. 34
    for (const auto& [key, value] : measure::apparent_moduli_quantities(spec_, a))
      summary_.set(key, value);
  }
  for (const auto& [key, value] : cases::probe_quantities(spec_, mesh_, u_))
    summary_.set(key, value);
  if (spec_.outputs.cst_comparison) {
    const auto t0 = std::chrono::steady_clock::now();
    const SpringModel cst(mesh_, cases::region_materials(spec_), spec_.geometry.thickness,
                          StiffnessSource{true});
    u_cst_ = solve_static(cst, constraints_, f_ext_).u;
    oracle_seconds += seconds_since(t0);
    const FieldDifference dx = component_difference(u_, u_cst_, 0);
    double max_ux = 0.0;
    for (size_t i = 0; i < u_cst_.size(); i += 2)
      max_ux = std::max(max_ux, std::abs(u_cst_[i]));
    summary_.set("cst_max_abs_ux", max_ux);
    summary_.set("ux_max_diff_rel", dx.max_relative);
    summary_.set("ux_rms_diff_rel", dx.rms_relative);
  }
  if (use_explicit || spec_.outputs.cst_comparison) summary_.set("oracle_seconds", oracle_seconds);
  if (spec_.exact.given()) { // the error norms against the closed form (common/norms)
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& [key, value] : cases::norm_quantities(spec_, mesh_, u_))
      summary_.set(key, value);
    summary_.set("norms_seconds", seconds_since(t0));
  }
}

void CaseRun::output_results() {
  summary_.set("build", io::build_identity());
  summary_.set("threads", static_cast<long>(omp_get_max_threads()));
  if (out_dir_.empty()) return;
  std::filesystem::create_directories(out_dir_);
  io::write_file_atomic(out_dir_ + "/params.yaml", spec_.effective_yaml);
  if (failure_) {
    output_failure_results();
    return;
  }
  if (!curve_.empty())
    io::write_curve(out_dir_ + "/curve.csv", curve_, cases::reaction_keys(reaction_groups_));
  if (spec_.outputs.fields) {
    // The CST stress of every triangle and its area-weighted mean at the particles (the
    // particle-stress criterion's cst-average), docs/results.md.
    const std::vector<cases::StressState> ts = cases::cst_stresses(spec_, mesh_, u_);
    const std::vector<cases::StressState> ps = cases::particle_average(mesh_, ts);
    std::vector<cases::Column> extra;
    if (!u_cst_.empty()) {
      extra = {{"ux_cst", {}}, {"uy_cst", {}}};
      for (int i = 0; i < mesh_.n_points(); ++i)
        extra[0].values.push_back(u_cst_[2 * i]), extra[1].values.push_back(u_cst_[2 * i + 1]);
    }
    cases::write_field_csv(out_dir_ + "/field.csv", mesh_, u_, ps, extra);
    cases::write_triangles_csv(out_dir_ + "/triangles.csv", mesh_, ts);
    std::vector<mesh::Field> point_fields = {{"displacement", 2, u_}};
    if (!u_cst_.empty()) {
      point_fields.push_back({"displacement_cst", 2, u_cst_});
      std::vector<double> diff(u_.size());
      for (size_t i = 0; i < u_.size(); ++i)
        diff[i] = u_[i] - u_cst_[i];
      point_fields.push_back({"difference", 2, diff});
    }
    write_vtu_with_stresses(point_fields, {}, ts, ps);
  }
  write_summary();
}

void CaseRun::write_vtu_with_stresses(std::vector<mesh::Field> point_fields,
                                      std::vector<mesh::Field> cell_fields,
                                      const std::vector<cases::StressState>& triangle,
                                      const std::vector<cases::StressState>& particle) const {
  cases::write_results_vtu(out_dir_ + "/mesh.vtu", mesh_, std::move(point_fields),
                           std::move(cell_fields), triangle, particle);
}

void CaseRun::set_results_summary() {
  // Reactions of the supports (f_int - f_ext at the constrained dofs), every run.
  const ForceOperator& op = failure_ ? static_cast<const ForceOperator&>(*failure_)
                                     : static_cast<const ForceOperator&>(*model_);
  f_int_.assign(u_.size(), 0.0);
  op.internal_forces(u_.data(), f_int_.data());
  const std::vector<double> r = cases::reactions(reaction_groups_, f_int_, f_ext_);
  for (size_t g = 0; g < r.size(); ++g)
    summary_.set(reaction_groups_[g].key, r[g]);
  if (failure_ || spec_.outputs.curve == "none") return;
  // A static run with outputs.curve: its one point, as the FEM's (docs/results.md).
  curve_ = {cases::static_curve_point(spec_, mesh_, u_, f_int_)};
  curve_.back().reactions = r;
  for (const auto& [key, value] : cases::curve_quantities(spec_, mesh_, curve_))
    summary_.set(key, value);
}

void CaseRun::write_summary() {
  summary_.set("wall_seconds", seconds_since(started_)); // the whole run, its files included
  io::write_file_atomic(out_dir_ + "/summary.json", summary_.to_json());
}

void CaseRun::run() {
  started_ = std::chrono::steady_clock::now();
  if (spec_.solver.threads > 0) omp_set_num_threads(spec_.solver.threads);
  setup_system();
  summary_.set("setup_seconds", seconds_since(started_));
  const auto t1 = std::chrono::steady_clock::now();
  assemble_system();
  summary_.set("assemble_seconds", seconds_since(t1));
  solve();
  set_results_summary();
  summary_.set("solve_seconds", solve_seconds_); // the solve itself, not its oracles
  summary_.set("wall_seconds", seconds_since(started_));
  summary_.set("status", std::string("ok"));
  output_results();
}

} // namespace psm::solver

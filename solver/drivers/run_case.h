#pragma once
// One run of a case with the particle-spring solver, in stages with plain names (as in the
// deal.II tutorials): setup_system, assemble_system, solve, output_results, run.
#include "common/cases/case_spec.h"
#include "common/cases/results.h"
#include "common/cases/scene.h"
#include "common/io/summary.h"
#include "common/mesh/io.h"
#include "common/mesh/mesh.h"
#include "solver/drivers/event_driven.h"
#include "solver/drivers/quasi_static.h"
#include "solver/failure/failure_model.h"
#include "solver/integrators/static_solver.h"
#include "solver/model/spring_model.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace psm::solver {

/// The calibration registry as the case loader wants it.
cases::Registries solver_registries();

/// solver.explicit.* into the options of an explicit driver (the elastic relaxation's
/// ExplicitOptions, the failure scene's QuasiStaticOptions): damping, time step, step limit and
/// the guard's interval.
template <class Options>
void set_explicit_options(const cases::ExplicitSettings& es, Options& opt) {
  opt.damping = es.damping;
  opt.damping_coefficient = es.damping_coefficient;
  opt.time_step = es.time_step;
  opt.time_step_safety = es.time_step_safety;
  opt.max_steps = es.max_steps;
  opt.check_interval = es.check_interval;
}

class CaseRun {
public:
  /// out_dir empty: nothing is written.
  CaseRun(cases::CaseSpec spec, std::string out_dir, std::string variant_id = "base");

  void setup_system();    ///< mesh, its quality, constraints (rigid-mode check), loads
  void assemble_system(); ///< nine springs per triangle, lumped masses
  void solve();           ///< static or explicit, the oracles the outputs ask for, the norms
  void output_results();  ///< params.yaml, summary.json, field.csv, mesh.vtu
  void run();             ///< all four, timed

  const io::Summary& summary() const { return summary_; }
  const mesh::Mesh& mesh() const { return mesh_; }
  const std::vector<double>& displacement() const { return u_; }
  const SpringModel& model() const { return failure_ ? failure_->elastic() : *model_; }
  /// The failure model of a displacement-controlled or failure scene (null otherwise).
  const FailureModel* failure_model() const { return failure_.get(); }
  const model::Constraints& constraints() const { return constraints_; }
  const QuasiStaticResult& quasi_static() const { return qs_; }
  /// The event-driven result (solver.method: event-driven).
  const EventDrivenResult& event_driven() const { return ev_; }

private:
  cases::CaseSpec spec_;
  std::string out_dir_;
  std::string variant_id_;
  mesh::Mesh mesh_;
  model::Constraints constraints_;
  std::vector<double> f_ext_;
  std::vector<cases::ReactionGroup> reaction_groups_; ///< the constrained selectors' dofs
  std::unique_ptr<SpringModel> model_;
  std::unique_ptr<FailureModel> failure_; ///< failure or displacement-controlled scenes
  QuasiStaticResult qs_;
  EventDrivenResult ev_;
  std::vector<io::CurvePoint> curve_; ///< the failure drivers' curve and breaks, for the outputs
  std::vector<BreakEvent> breaks_;
  /// The curve side's dofs (outputs.curve, else the moving dofs) and the side's length [m].
  std::vector<int> curve_dofs(double& side_length) const;
  /// An elastic scene: the explicit solve with its static oracle (the oracle's time in
  /// oracle_seconds), then what the outputs measure on u (apparent moduli, probes, the CST
  /// comparison, the norms).
  void solve_explicit_elastic(double& oracle_seconds);
  void measure_elastic(bool use_explicit, double oracle_seconds);
  /// The static solve, its time added to `seconds`, its summary keys set.
  StaticResult solve_static_timed(double& seconds);
  void solve_quasi_static();
  double wave_round_trip() const; ///< 2 L / c_p along the curve's direction [s]
  void solve_event_driven();
  void set_failure_summary(const std::vector<io::CurvePoint>& curve);
  void output_failure_results();
  /// The reactions of every run and the one-point curve of a static run (outputs.curve).
  void set_results_summary();
  /// mesh.vtu: the point and cell fields, the node tags, the triangle stresses (cell data
  /// sxx ... s2) and the particle stresses (point data particle_sxx ... particle_s2).
  void write_vtu_with_stresses(std::vector<mesh::Field> point_fields,
                               std::vector<mesh::Field> cell_fields,
                               const std::vector<cases::StressState>& triangle,
                               const std::vector<cases::StressState>& particle) const;
  void write_summary(); ///< summary.json, wall_seconds set to the whole run so far
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  double solve_seconds_ = 0.0; ///< the solve itself (static, explicit or a failure driver)
  std::vector<double> u_;
  std::vector<double> f_int_; ///< internal forces at u_ (K u; f_int - f_ext: the reactions)
  std::vector<double> u_cst_; ///< CST oracle on the same mesh (cst_comparison)
  io::Summary summary_;
};

/// Runs every variant of the case's sweeps into out_dir/<variant id>/ and writes
/// out_dir/table.csv and out_dir/table.md (one row per variant). Returns the summaries.
/// A variant that fails is recorded (status = failed, error = message) and the others go on.
std::vector<io::Summary> run_sweep(const std::string& case_file,
                                   const std::vector<cases::Override>& overrides,
                                   const std::string& out_dir, bool verbose);

} // namespace psm::solver

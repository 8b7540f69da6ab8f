// Throughput of the failure step as the explicit driver runs it (quasi_static.cpp): one step
// (forces fused with the update, the intact triangles' stresses written and screened on the
// way) and the failure check (particle-stress criterion, cst-average), in triangle-updates per
// second, on the hex lattice of bench_forces.cpp. Far from the criteria (the elastic part of a
// run) the check ends at the force pass's screen; the fourth argument 1 forces the check of
// every particle and every edge near it (FailureSettings::sparse_screen_limit = 0 and the
// strengths 1 Pa with fracture energies out of reach, so every particle is a candidate and
// every edge is checked, but nothing breaks): the cost near the peak.
//   psm_bench --benchmark_filter=FailureStep   (args: triangles, threads, damaged percent, near: 1)
// Damaged: the first edge of every k-th triangle broken (k = 200 / percent: an interior
// edge damages two triangles), so damaged triangles are scattered over every block of the pass:
// the worst case for the per-block branch. Strengths are out of reach: nothing breaks while timed.
#include "solver/bench/bench_common.h"
#include "solver/failure/failure_model.h"
#include "solver/integrators/explicit_solver.h"

#include <cmath>

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

using namespace psm;

void BM_FailureStep(benchmark::State& state) {
  const mesh::Mesh& m = bench::lattice(state.range(0), mesh::Renumbering::hilbert);
  omp_set_num_threads(static_cast<int>(state.range(1)));
  model::Material material;
  const bool near = state.range(3) != 0;
  material.tensile_strength = material.cohesion = near ? 1.0 : 1e15;
  if (near) material.tensile_fracture_energy = material.shear_fracture_energy = 1e30;
  solver::FailureSettings fs;
  if (near) fs.sparse_screen_limit = 0.0;
  fs.strength = solver::make_strength(material);
  solver::FailureModel model(m, material, 1.0,
                             solver::StiffnessSource{false, solver::Calibration::exact},
                             solver::ForceKernel::automatic, fs);
  if (state.range(2) > 0) {
    const int every = static_cast<int>(std::lround(200.0 / state.range(2)));
    for (int t = 0; t < m.n_triangles(); t += every)
      model.break_edge(model.topology().find_edge(m.triangles[t][0], m.triangles[t][1]),
                       solver::FailureMode::tension);
  }
  const std::vector<double> f_ext(model.n_dofs(), 1.0);
  solver::CentralDifference cd(model, bench::bottom_fixed(m), f_ext, model::Damping::local, 0.7,
                               1e-9, {}, {});
  long broke = 0;
  for (auto _ : state) {
    cd.step(false);
    broke += model.update_failure_after_forces(cd.u().data());
  }
  if (broke > 0) state.SkipWithError("springs broke while timed");
  state.counters["triangles"] = m.n_triangles();
  state.counters["damaged_fraction"] =
      static_cast<double>(model.state().n_damaged()) / m.n_triangles();
  state.counters["tri_updates_per_s"] = benchmark::Counter(
      static_cast<double>(m.n_triangles()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FailureStep)
    ->ArgsProduct({{10000, 100000}, {1, 2}, {0, 5}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

} // namespace

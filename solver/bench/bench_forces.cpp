// Throughput of the explicit step (internal forces + central-difference update) in
// triangle-updates per second, and time of the static solve, on the hex lattice of a
// 0.1 x 0.2 m rectangle at spacings giving about 1e4, 1e5 and 1e6 triangles.
//   psm_bench --benchmark_filter=Step       (threads: the second argument)
//   psm_bench --benchmark_filter=Static
#include "common/mesh/distributions.h"
#include "solver/bench/bench_common.h"
#include "solver/bench/roofline.h"
#include "solver/integrators/explicit_solver.h"
#include "solver/integrators/static_solver.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

using namespace psm;

using bench::bottom_fixed;
using bench::lattice;

// The same lattice with particles and triangles in a random order (as an unsorted mesh file
// may come): what renumbering saves.
const mesh::Mesh& shuffled_lattice(long n_triangles) {
  static std::map<long, std::unique_ptr<mesh::Mesh>> cache;
  std::unique_ptr<mesh::Mesh>& m = cache[n_triangles];
  if (!m) {
    m = std::make_unique<mesh::Mesh>(lattice(n_triangles, mesh::Renumbering::hilbert));
    std::uint64_t state = 12345;
    const auto next = [&state](std::uint64_t bound) { // portable LCG, fixed seed
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return (state >> 33) % bound;
    };
    std::vector<int> perm(m->points.size());
    for (size_t i = 0; i < perm.size(); ++i)
      perm[i] = static_cast<int>(i);
    for (size_t i = perm.size() - 1; i > 0; --i)
      std::swap(perm[i], perm[next(i + 1)]);
    std::vector<mesh::Point> points(perm.size());
    for (size_t i = 0; i < perm.size(); ++i)
      points[perm[i]] = m->points[i];
    m->points = points;
    for (std::array<int, 3>& t : m->triangles)
      for (int& v : t)
        v = perm[v];
    for (size_t i = m->triangles.size() - 1; i > 0; --i)
      std::swap(m->triangles[i], m->triangles[next(i + 1)]);
  }
  return *m;
}

void run_steps_on(benchmark::State& state, solver::ForceKernel kernel, const mesh::Mesh& m,
                  solver::ForceSchedule schedule = solver::ForceSchedule::automatic) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const solver::SpringModel model(m, model::Material{}, 1.0,
                                  solver::StiffnessSource{false, solver::Calibration::exact},
                                  kernel, schedule);
  const std::vector<double> f_ext(model.n_dofs(), 1.0);
  const model::Constraints c = bottom_fixed(m);
  solver::CentralDifference cd(model, c, f_ext, model::Damping::local, 0.7, 1e-9, {}, {});
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const solver::CentralDifference::StepStats s = cd.step(false);
    benchmark::DoNotOptimize(s.unbalanced2);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["triangles"] = model.n_triangles();
  state.counters["gather"] = model.schedule() == solver::ForceSchedule::gather ? 1 : 0;
  state.counters["tri_updates_per_s"] = benchmark::Counter(
      static_cast<double>(model.n_triangles()), benchmark::Counter::kIsIterationInvariantRate);
  if (kernel == solver::ForceKernel::cst) { // the fraction of the bandwidth roofline (roofline.h)
    const double bytes = bench::compulsory_step_bytes(model.n_triangles(), m.n_points());
    const double triad = bench::triad_bandwidth_cached(static_cast<int>(state.range(1)));
    const double seconds_per_step =
        state.iterations() > 0 ? seconds / static_cast<double>(state.iterations()) : 0.0;
    state.counters["bytes_per_triangle"] = bytes / model.n_triangles();
    state.counters["triad_GBps"] = triad * 1e-9;
    state.counters["roofline_fraction"] =
        seconds_per_step > 0.0 ? (bytes / seconds_per_step) / triad : 0.0;
  }
}

// The exact calibration with the cst kernel, to run on state.range(1) threads.
solver::SpringModel
cst_model_on_threads(const mesh::Mesh& m, const benchmark::State& state,
                     solver::ForceSchedule schedule = solver::ForceSchedule::automatic) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  return solver::SpringModel(m, model::Material{}, 1.0,
                             solver::StiffnessSource{false, solver::Calibration::exact},
                             solver::ForceKernel::cst, schedule);
}

// What run_explicit does between two equilibrium checks: 100 steps in one parallel region.
void BM_AdvanceCst(benchmark::State& state) {
  const mesh::Mesh& m = lattice(state.range(0), mesh::Renumbering::hilbert);
  const solver::SpringModel model = cst_model_on_threads(m, state);
  const std::vector<double> f_ext(model.n_dofs(), 1.0);
  solver::CentralDifference cd(model, bottom_fixed(m), f_ext, model::Damping::local, 0.7, 1e-9, {},
                               {});
  for (auto _ : state) {
    cd.advance(100);
    benchmark::DoNotOptimize(cd.u().data());
  }
  state.counters["tri_updates_per_s"] = benchmark::Counter(
      100.0 * model.n_triangles(), benchmark::Counter::kIsIterationInvariantRate);
}

void run_steps(benchmark::State& state, solver::ForceKernel kernel, mesh::Renumbering renumbering) {
  run_steps_on(state, kernel, lattice(state.range(0), renumbering));
}

void BM_StepElement(benchmark::State& s) {
  run_steps(s, solver::ForceKernel::element, mesh::Renumbering::hilbert);
}
void BM_StepCst(benchmark::State& s) {
  run_steps(s, solver::ForceKernel::cst, mesh::Renumbering::hilbert);
}
void BM_StepSprings(benchmark::State& s) {
  run_steps(s, solver::ForceKernel::springs, mesh::Renumbering::hilbert);
}
// Without renumbering the lattice keeps its row-by-row generation order (CGAL's spatial sort
// inside the triangulation still scrambles the triangles): the cost of poor locality.
void BM_StepCstNoRenumbering(benchmark::State& s) {
  run_steps(s, solver::ForceKernel::cst, mesh::Renumbering::none);
}
void BM_StepCstShuffled(benchmark::State& s) {
  run_steps_on(s, solver::ForceKernel::cst, shuffled_lattice(s.range(0)));
}
// The three force schedules forced (automatic is gather).
void BM_StepCstColours(benchmark::State& s) {
  run_steps_on(s, solver::ForceKernel::cst, lattice(s.range(0), mesh::Renumbering::hilbert),
               solver::ForceSchedule::colours);
}
void BM_StepCstGather(benchmark::State& s) {
  run_steps_on(s, solver::ForceKernel::cst, lattice(s.range(0), mesh::Renumbering::hilbert),
               solver::ForceSchedule::gather);
}
void BM_StepCstScatter(benchmark::State& s) {
  run_steps_on(s, solver::ForceKernel::cst, lattice(s.range(0), mesh::Renumbering::hilbert),
               solver::ForceSchedule::scatter);
}

void thread_args(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 100000L, 1000000L})
    for (long threads : {1L, 2L})
      b->Args({n, threads});
}
BENCHMARK(BM_StepElement)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_StepCst)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_StepSprings)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_AdvanceCst)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_StepCstColours)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_StepCstGather)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_StepCstScatter)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_StepCstNoRenumbering)
    ->Args({1000000, 1})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_StepCstShuffled)->Args({1000000, 1})->Unit(benchmark::kMicrosecond)->UseRealTime();

// The force evaluation alone (no integration), for comparison with the step.
void run_forces(benchmark::State& state, solver::ForceSchedule schedule) {
  const mesh::Mesh& m = lattice(state.range(0), mesh::Renumbering::hilbert);
  const solver::SpringModel model = cst_model_on_threads(m, state, schedule);
  std::vector<double> u(model.n_dofs(), 1e-6), f(model.n_dofs());
  for (auto _ : state) {
    model.internal_forces(u.data(), f.data());
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["tri_updates_per_s"] = benchmark::Counter(
      static_cast<double>(model.n_triangles()), benchmark::Counter::kIsIterationInvariantRate);
}
void BM_ForcesCst(benchmark::State& s) {
  run_forces(s, solver::ForceSchedule::automatic);
}
void BM_ForcesCstScatter(benchmark::State& s) {
  run_forces(s, solver::ForceSchedule::scatter);
}
BENCHMARK(BM_ForcesCst)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_ForcesCstScatter)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The integrator's update alone: an operator with the lattice's masses and no forces.
class NoForces : public solver::ForceOperator {
public:
  explicit NoForces(const solver::SpringModel& m) : m_(m) {}
  int n_dofs() const override { return m_.n_dofs(); }
  void internal_forces(const double*, double* f) const override { std::fill_n(f, n_dofs(), 0.0); }
  void internal_forces_team(const double*, double*) const override {}
  bool use_threads() const override { return m_.use_threads(); }
  double strain_energy(const double*) const override { return 0.0; }
  const std::vector<double>& lumped_mass() const override { return m_.lumped_mass(); }

private:
  const solver::SpringModel& m_;
};
void BM_UpdateOnly(benchmark::State& state) {
  const mesh::Mesh& m = lattice(state.range(0), mesh::Renumbering::hilbert);
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const solver::SpringModel model(m, model::Material{}, 1.0,
                                  solver::StiffnessSource{false, solver::Calibration::exact});
  const NoForces op(model);
  const std::vector<double> f_ext(model.n_dofs(), 1.0);
  solver::CentralDifference cd(op, bottom_fixed(m), f_ext, model::Damping::local, 0.7, 1e-9, {},
                               {});
  for (auto _ : state) {
    const solver::CentralDifference::StepStats s = cd.step(false);
    benchmark::DoNotOptimize(s.unbalanced2);
  }
  state.counters["tri_updates_per_s"] = benchmark::Counter(
      static_cast<double>(model.n_triangles()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_UpdateOnly)->Apply(thread_args)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Static solve (assembly + sparse Cholesky) at about 1e4 and 1e5 degrees of freedom.
void BM_Static(benchmark::State& state) {
  const long n_dofs = state.range(0);
  const mesh::Mesh& m =
      lattice(n_dofs, mesh::Renumbering::hilbert); // ~n_dofs triangles ~ n_dofs dofs
  const solver::SpringModel model(m, model::Material{}, 1.0,
                                  solver::StiffnessSource{false, solver::Calibration::exact});
  std::vector<double> f(model.n_dofs(), 0.0);
  for (int n = 0; n < m.n_points(); ++n)
    if (m.points[n].y > 0.2 - 1e-12) f[2 * n + 1] = -1.0;
  const model::Constraints c = bottom_fixed(m);
  for (auto _ : state) {
    const solver::StaticResult r = solver::solve_static(model, c, f);
    benchmark::DoNotOptimize(r.u.data());
  }
  state.counters["dofs"] = model.n_dofs();
}
BENCHMARK(BM_Static)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

// STREAM's triad on 3 x 2^24 doubles (384 MB) a pass, 1 and 2 threads: the bandwidth the
// roofline_fraction of the cst steps is measured against.
void BM_Triad(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const long n = 1L << 24;
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < n; ++i)
    a[i] = b[i] + 3.0 * c[i]; // a warm-up pass, not timed
  for (auto _ : state) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long i = 0; i < n; ++i)
      a[i] = b[i] + 3.0 * c[i]; // STREAM triad
    benchmark::DoNotOptimize(a.data());
  }
  state.counters["bytes_per_s"] =
      benchmark::Counter(24.0 * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Triad)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();

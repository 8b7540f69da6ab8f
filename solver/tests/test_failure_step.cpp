// The fused failure step (docs/failure.md, "The fused failure step"): the same bits as the
// unfused reference and on one and two threads, the force pass's stresses equal the ones the
// check computes itself, and damage never decreases along a run.
#include "common/mesh/distributions.h"
#include "solver/drivers/quasi_static.h"
#include "solver/failure/failure_model.h"
#include "solver/integrators/time_step.h"

#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>
#include <omp.h>

namespace psm::solver {
namespace {

model::Material rock() {
  model::Material m;
  m.tensile_strength = 3e6;
  m.cohesion = 3e6;
  m.friction_angle = 30;
  m.sliding_friction_angle = 20;
  return m;
}

constexpr double kWidth = 0.016, kHeight = 0.03;

// A jittered block of about 4400 triangles (above kParallelThreshold: the team runs).
const mesh::Mesh& block() {
  static const mesh::Mesh m = [] {
    mesh::ParticleOptions opt;
    opt.distribution = mesh::Distribution::jitter;
    opt.spacing = 0.0005;
    opt.seed = 7;
    return mesh::generate(mesh::Domain::rectangle(0, 0, kWidth, kHeight), opt);
  }();
  return m;
}

std::unique_ptr<FailureModel>
make(const mesh::Mesh& m, model::Criterion c, bool fused,
     model::ParticleStress kind = model::ParticleStress::cst_average,
     double sparse_screen_limit = FailureSettings{}.sparse_screen_limit) {
  FailureSettings fs;
  fs.sparse_screen_limit = sparse_screen_limit;
  fs.criterion = c;
  fs.particle_stress = kind;
  fs.strength = make_strength(rock());
  fs.fused = fused;
  return std::make_unique<FailureModel>(m, rock(), 1.0, StiffnessSource{false, Calibration::exact},
                                        ForceKernel::automatic, fs);
}

// Bottom held (uy, and ux at the left corner), top moved at vy.
model::Constraints pull_constraints(const mesh::Mesh& m, double vy) {
  model::Constraints c;
  int corner = -1; // the bottom-left particle
  for (int p = 0; p < m.n_points(); ++p)
    if (m.points[p].y < 1e-12 && (corner < 0 || m.points[p].x < m.points[corner].x)) corner = p;
  for (int p = 0; p < m.n_points(); ++p) {
    if (p == corner) c.dofs.push_back(2 * p), c.velocities.push_back(0.0);
    if (m.points[p].y < 1e-12)
      c.dofs.push_back(2 * p + 1), c.velocities.push_back(0.0);
    else if (m.points[p].y > kHeight - 1e-12)
      c.dofs.push_back(2 * p + 1), c.velocities.push_back(vy);
  }
  c.values.assign(c.dofs.size(), 0.0);
  return c;
}

struct Run {
  QuasiStaticResult r;
  std::vector<BreakRecord> breaks;
  int n_damaged = 0;
};

Run pull(model::Criterion criterion, bool fused, int threads, double vy, double duration,
         model::ParticleStress kind = model::ParticleStress::cst_average,
         double sparse_screen_limit = FailureSettings{}.sparse_screen_limit) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  const mesh::Mesh& m = block();
  std::unique_ptr<FailureModel> model = make(m, criterion, fused, kind, sparse_screen_limit);
  const model::Constraints c = pull_constraints(m, vy);
  QuasiStaticOptions opt;
  opt.duration = duration;
  opt.stop_after_drop = 0.2;
  opt.curve_points = 50;
  for (size_t k = 0; k < c.dofs.size(); ++k)
    if (c.velocities[k] != 0.0) opt.curve_dofs.push_back(c.dofs[k]);
  Run run;
  run.r = run_quasi_static(*model, c, std::vector<double>(model->n_dofs(), 0.0), opt);
  run.breaks = model->state().breaks();
  run.n_damaged = model->state().n_damaged();
  omp_set_num_threads(saved);
  return run;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_same_run(const Run& a, const Run& b) {
  ASSERT_GT(a.breaks.size(), 20u); // the run got through damage
  EXPECT_GT(a.n_damaged, 0);
  EXPECT_EQ(a.r.steps, b.r.steps);
  EXPECT_TRUE(same_bits(a.r.u, b.r.u));
  EXPECT_EQ(std::memcmp(&a.r.peak_force, &b.r.peak_force, sizeof(double)), 0);
  ASSERT_EQ(a.r.curve.size(), b.r.curve.size());
  for (size_t i = 0; i < a.r.curve.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a.r.curve[i].force, &b.r.curve[i].force, sizeof(double)), 0) << i;
    EXPECT_EQ(a.r.curve[i].broken, b.r.curve[i].broken) << i;
  }
  ASSERT_EQ(a.breaks.size(), b.breaks.size());
  for (size_t i = 0; i < a.breaks.size(); ++i)
    EXPECT_EQ(a.breaks[i].edge, b.breaks[i].edge);
}

// Requirement: the fused failure step (corner forces summed in the integrator's update, the
// check reading the force pass's stresses, on the thread team) shall give the unfused
// reference's run bit for bit: displacements, curve, breaks in order; in tension
// (particle-stress, cst-average) and in compression (conventional, closed sliding pairs).
TEST(FailureStep, FusedEqualsUnfusedBitForBit) {
  expect_same_run(pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001),
                  pull(model::Criterion::particle_stress, false, 1, 0.1, 0.0001));
  expect_same_run(pull(model::Criterion::conventional, true, 1, -0.1, 0.0001),
                  pull(model::Criterion::conventional, false, 1, -0.1, 0.0001));
}

// Requirement: with failure, two threads shall give the one-thread run bit for bit (fused), for
// the particle measures that read the force pass's stresses (cst-average, intact-average,
// element) and the conventional criterion.
TEST(FailureStep, TwoThreadsEqualOneThreadBitForBit) {
  expect_same_run(pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001),
                  pull(model::Criterion::particle_stress, true, 2, 0.1, 0.0001));
  expect_same_run(pull(model::Criterion::conventional, true, 1, -0.1, 0.0001),
                  pull(model::Criterion::conventional, true, 2, -0.1, 0.0001));
  for (model::ParticleStress k :
       {model::ParticleStress::intact_average, model::ParticleStress::element})
    expect_same_run(pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001, k),
                    pull(model::Criterion::particle_stress, true, 2, 0.1, 0.0001, k));
}

// Requirement: the fused check shall give the same run bit for bit whether it screens the
// particles of the triangles near their criterion only (sparse, always: limit 1), every particle
// (limit 0), or switches between them (the default), on one and two threads, for cst-average
// and intact-average. (The sparse screen leans on the convexity of Eq. 30-31:
// FailureCriteria.WideScreenNeverMissesAParticle.)
TEST(FailureStep, SparseScreenEqualsTheFullScreenBitForBit) {
  const model::ParticleStress cst = model::ParticleStress::cst_average;
  const struct Run full = pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001, cst, 0.0);
  expect_same_run(full, pull(model::Criterion::particle_stress, true, 2, 0.1, 0.0001, cst, 1.0));
  expect_same_run(full, pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001, cst));
  const model::ParticleStress intact = model::ParticleStress::intact_average;
  expect_same_run(pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001, intact, 0.0),
                  pull(model::Criterion::particle_stress, true, 1, 0.1, 0.0001, intact, 1.0));
}

// Requirement: at a state with damaged triangles and closed broken pairs, the check after a
// force pass (stresses of the intact triangles from the cst kernel) shall break the same edges,
// in the same order, as the check that computes every stress itself.
TEST(FailureStep, CheckAfterForcesEqualsTheFullCheck) {
  const mesh::Mesh& m = block();
  std::unique_ptr<FailureModel> a = make(m, model::Criterion::particle_stress, true);
  std::unique_ptr<FailureModel> b = make(m, model::Criterion::particle_stress, true);
  for (int e = 0; e < a->topology().n_edges(); e += 37)
    a->break_edge(e, FailureMode::tension), b->break_edge(e, FailureMode::tension);
  std::vector<double> u(a->n_dofs()), f(a->n_dofs());
  for (int p = 0; p < m.n_points(); ++p) { // graded compression, a shear ripple
    u[2 * p] = 5e-9 * std::sin(900.0 * m.points[p].y);
    u[2 * p + 1] = -(1.5e-4 + 1.5e-4 * m.points[p].x / kWidth) * m.points[p].y; // graded
  }
  a->internal_forces(u.data(), f.data());
  b->internal_forces(u.data(), f.data());
  const int n_a = a->update_failure_after_forces(u.data());
  const int n_b = b->update_failure(u.data());
  EXPECT_GT(n_a, 10) << "of " << a->topology().n_edges();
  EXPECT_LT(n_a, a->topology().n_edges() / 2);
  ASSERT_EQ(n_a, n_b);
  for (size_t i = 0; i < a->state().breaks().size(); ++i) {
    EXPECT_EQ(a->state().breaks()[i].edge, b->state().breaks()[i].edge);
    EXPECT_EQ(a->state().breaks()[i].mode, b->state().breaks()[i].mode);
  }
}

// Requirement: damage shall never decrease along a fused run: every edge broken at one step is
// still broken at every later step, every damaged triangle stays damaged, and each particle's
// damage (broken / all edges) is non-decreasing.
TEST(FailureStep, DamageNeverDecreases) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const mesh::Mesh& m = block();
  std::unique_ptr<FailureModel> model = make(m, model::Criterion::particle_stress, true);
  const model::Constraints c = pull_constraints(m, 0.1);
  const std::vector<double> f_ext(model->n_dofs(), 0.0);
  std::vector<char> fixed(model->n_dofs(), 0);
  for (int d : c.dofs)
    fixed[d] = 1;
  const double dt =
      0.9 / std::sqrt(1.7) * critical_time_step(estimate_max_eigenvalue(*model, fixed));
  CentralDifference cd(*model, c, f_ext, model::Damping::local, 0.7, dt, {}, {});
  cd.set_prescribed_velocities([&] {
    std::vector<double> pv(model->n_dofs(), 0.0);
    for (size_t k = 0; k < c.dofs.size(); ++k)
      pv[c.dofs[k]] = c.velocities[k];
    return pv;
  }());
  std::vector<char> broken(model->topology().n_edges(), 0), damaged(m.n_triangles(), 0);
  std::vector<double> damage(m.n_points(), 0.0);
  long checks = 0;
  const int n_edges = model->topology().n_edges();
  for (long step = 1; step <= 4000 && model->state().n_broken() < n_edges / 20; ++step) {
    cd.step(false);
    model->update_failure_after_forces(cd.u().data());
    if (step % 50 != 0) continue;
    ++checks;
    for (int e = 0; e < model->topology().n_edges(); ++e) {
      ASSERT_TRUE(model->state().is_broken(e) || !broken[e]) << "edge " << e << " healed";
      broken[e] = model->state().is_broken(e);
    }
    for (int t = 0; t < m.n_triangles(); ++t) {
      ASSERT_TRUE(model->state().is_damaged(t) || !damaged[t]) << "triangle " << t;
      damaged[t] = model->state().is_damaged(t);
    }
    const std::vector<double> now = particle_damage(model->topology(), model->state());
    for (int p = 0; p < m.n_points(); ++p)
      ASSERT_GE(now[p], damage[p]);
    damage = now;
  }
  omp_set_num_threads(saved);
  EXPECT_GT(model->state().n_broken(), 50); // the run reached damage
  EXPECT_GT(checks, 5);
}

} // namespace
} // namespace psm::solver

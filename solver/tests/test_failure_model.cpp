// The failure model on small meshes: thresholds, Fig. 7 removal, damage monotonicity, the
// FEM-node model's stiffness, and reproducibility of whole displacement-controlled runs.
#include "common/mesh/distributions.h"
#include "solver/drivers/run_case.h"
#include "solver/failure/failure_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <omp.h>

namespace psm::solver {
namespace {

model::Material rock() {
  model::Material m;
  m.tensile_strength = 3e6;
  m.cohesion = 3e6;
  return m;
}

mesh::Mesh block(mesh::Distribution d, double h, double w = 0.02, double ht = 0.03) {
  mesh::ParticleOptions opt;
  opt.distribution = d;
  opt.spacing = h;
  opt.seed = 3;
  return mesh::generate(mesh::Domain::rectangle(0, 0, w, ht), opt);
}

std::unique_ptr<FailureModel> make(const mesh::Mesh& m, model::Criterion c, Calibration cal) {
  FailureSettings fs;
  fs.criterion = c;
  fs.strength = make_strength(rock());
  return std::make_unique<FailureModel>(m, rock(), 1.0, StiffnessSource{false, cal},
                                        ForceKernel::automatic, fs);
}

/// Uniform strain eyy with free lateral contraction (plane strain uniaxial stress sigma_yy).
std::vector<double> uniaxial(const mesh::Mesh& m, double sigma) {
  const Elasticity d = make_elasticity(rock());
  const double eyy = sigma * d.d11 / (d.d11 * d.d11 - d.d12 * d.d12);
  const double exx = -d.d12 / d.d11 * eyy;
  std::vector<double> u(2 * m.n_points());
  for (int p = 0; p < m.n_points(); ++p)
    u[2 * p] = exx * m.points[p].x, u[2 * p + 1] = eyy * m.points[p].y;
  return u;
}

// Requirement: under a uniform uniaxial stress the particle-stress criterion (CST average, exact
// for uniform strain) shall break no spring at (1 - 1e-9) sigma_t and break springs at
// (1 + 1e-9) sigma_t.
TEST(FailureModel, ParticleStressSpringsBreakAtTheThresholdNotBelow) {
  const mesh::Mesh m = block(mesh::Distribution::jitter, 0.004);
  auto below = make(m, model::Criterion::particle_stress, Calibration::exact);
  EXPECT_EQ(below->update_failure(uniaxial(m, (1 - 1e-9) * 3e6).data()), 0);
  auto above = make(m, model::Criterion::particle_stress, Calibration::exact);
  EXPECT_EQ(above->update_failure(uniaxial(m, (1 + 1e-9) * 3e6).data()),
            above->topology().n_edges());
}

// Requirement: a single spring under the conventional criterion shall break when its normal
// force reaches sigma_t A_c and not at 1e-9 (relative) below: the displacement that brings the
// most loaded spring to the threshold breaks that spring only.
TEST(FailureModel, ConventionalSingleSpringBreaksAtItsThreshold) {
  const mesh::Mesh m = block(mesh::Distribution::jitter, 0.004);
  auto probe = make(m, model::Criterion::conventional, Calibration::exact);
  const std::vector<double> u1 = uniaxial(m, 1e6);
  double worst = 0.0;
  int e_worst = -1;
  for (int e = 0; e < probe->topology().n_edges(); ++e) {
    double fn, fs;
    probe->check().conventional_forces(e, u1.data(), fn, fs);
    const double shear = std::abs(fs) / (3e6 * probe->topology().edge(e).contact_area +
                                         std::max(-fn, 0.0) * std::tan(std::numbers::pi / 6));
    const double r = std::max(fn / (3e6 * probe->topology().edge(e).contact_area), shear);
    if (r > worst) worst = r, e_worst = e;
  }
  ASSERT_GE(e_worst, 0);
  for (double f : {1 - 1e-9, 1 + 1e-9}) {
    auto model = make(m, model::Criterion::conventional, Calibration::exact);
    std::vector<double> u = u1;
    for (double& x : u)
      x *= f / worst;
    const int n = model->update_failure(u.data());
    EXPECT_EQ(n, f < 1 ? 0 : 1);
    if (f > 1) {
      EXPECT_TRUE(model->state().is_broken(e_worst));
    }
  }
}

// Requirement: the contact area A_c shall be t x the barycentric dual length: d / sqrt(3) for an
// interior edge of the equilateral lattice and d / (2 sqrt(3)) on the boundary (1e-12 relative).
TEST(FailureModel, ContactAreaIsTheBarycentricDualLength) {
  const mesh::Mesh m = block(mesh::Distribution::hex, 0.004, 0.02, 0.004 * std::sqrt(3.0) / 2 * 8);
  auto model = make(m, model::Criterion::conventional, Calibration::exact);
  int checked = 0;
  for (int e = 0; e < model->topology().n_edges(); ++e) {
    const Edge& ed = model->topology().edge(e);
    bool equilateral = true; // skip edges of the half triangles at the sides
    for (int t : ed.tri)
      if (t >= 0)
        equilateral =
            equilateral && std::abs(m.signed_area(t) - std::sqrt(3.0) / 4 * 0.004 * 0.004) < 1e-12;
    if (!equilateral) continue;
    const double want = ed.length / std::sqrt(3.0) * (ed.tri[1] >= 0 ? 1.0 : 0.5);
    EXPECT_NEAR(ed.contact_area, want, 1e-12 * want);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

// Requirement: breaking an interior edge shall remove the unconventional springs of exactly the
// two triangles sharing it (K_p, K_s -> 0) and of no other (unchanged, exactly); a boundary edge
// those of its one triangle; the forces then equal the sum of the remaining springs' gradients
// (1e-12 relative).
TEST(FailureModel, BreakingAnEdgeRemovesTheUnconventionalSpringsOfItsTriangles) {
  const mesh::Mesh m = block(mesh::Distribution::jitter, 0.004);
  auto model = make(m, model::Criterion::particle_stress, Calibration::exact);
  int interior = -1, boundary = -1;
  for (int e = 0; e < model->topology().n_edges() && interior < 0; ++e)
    if (model->topology().edge(e).tri[1] >= 0) interior = e;
  const Edge& in = model->topology().edge(interior);
  for (int e = 0; e < model->topology().n_edges() && boundary < 0; ++e)
    if (model->topology().edge(e).tri[1] < 0 && model->topology().edge(e).tri[0] != in.tri[0] &&
        model->topology().edge(e).tri[0] != in.tri[1])
      boundary = e;
  model->break_edge(interior, FailureMode::tension);
  model->break_edge(boundary, FailureMode::tension);
  const Edge& a = model->topology().edge(interior);
  const Edge& b = model->topology().edge(boundary);
  for (int t = 0; t < m.n_triangles(); ++t) {
    const bool expect_removed = t == a.tri[0] || t == a.tri[1] || t == b.tri[0];
    const std::array<int, 3>& tri = m.triangles[t];
    const TriangleSprings want = calibrate_exact(
        {m.points[tri[0]], m.points[tri[1]], m.points[tri[2]]}, make_elasticity(rock()), 1.0);
    const TriangleSprings now = model->state().current_springs(t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(now.pair[i].kp, expect_removed ? 0.0 : want.pair[i].kp) << "triangle " << t;
      EXPECT_EQ(now.pair[i].ksh, expect_removed ? 0.0 : want.pair[i].ksh) << "triangle " << t;
    }
    EXPECT_EQ(model->state().is_damaged(t), expect_removed);
  }
  EXPECT_EQ(model->state().n_damaged(), 3);
  // Forces: a field that opens every edge (dilation, plus a perturbation 400x smaller than the
  // opening), so the broken pairs carry nothing (Eq. 33, no tension).
  std::vector<double> u(2 * m.n_points());
  for (int p = 0; p < m.n_points(); ++p)
    u[2 * p] = 1e-5 * m.points[p].x + 1e-10 * std::sin(90.0 * p),
          u[2 * p + 1] = 1e-5 * m.points[p].y + 1e-10 * std::cos(70.0 * p);
  std::vector<double> f(u.size()), g(u.size(), 0.0);
  model->internal_forces(u.data(), f.data());
  for (int t = 0; t < m.n_triangles(); ++t) {
    const std::array<int, 3>& tri = m.triangles[t];
    Vector6 ue;
    for (int c = 0; c < 3; ++c)
      ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
    const Vector6 ge = energy_gradient(model->state().current_springs(t), ue);
    for (int c = 0; c < 3; ++c)
      g[2 * tri[c]] += ge[2 * c], g[2 * tri[c] + 1] += ge[2 * c + 1];
  }
  double err = 0.0, scale = 0.0;
  for (size_t i = 0; i < f.size(); ++i)
    err = std::max(err, std::abs(f[i] - g[i])), scale = std::max(scale, std::abs(g[i]));
  EXPECT_LT(err, 1e-12 * scale);
}

// Requirement: the particle model built on FEM (D3 mesh) nodes with the exact calibration shall
// have the FEM's elastic stiffness: its internal forces equal the assembled CST stiffness times u
// on the dog-bone mesh (1e-12 relative).
TEST(FailureModel, FemNodeModelHasTheFemStiffness) {
  mesh::ParticleOptions opt;
  opt.distribution = mesh::Distribution::mesh;
  opt.spacing = 0.004;
  const mesh::Mesh m = mesh::generate(mesh::Domain::dogbone(0.15, 0.05, 0.025, 0.05, 0.025), opt);
  auto model = make(m, model::Criterion::particle_stress, Calibration::exact);
  const SpringModel cst(m, rock(), 1.0, StiffnessSource{true}, ForceKernel::element);
  const Eigen::SparseMatrix<double> k = cst.assemble_stiffness();
  Eigen::VectorXd u(k.rows());
  for (int i = 0; i < u.size(); ++i)
    u[i] = 1e-5 * std::sin(12.9898 * i + 1.0);
  std::vector<double> f(u.size());
  model->internal_forces(u.data(), f.data());
  const Eigen::VectorXd ku = k * u;
  const Eigen::Map<const Eigen::VectorXd> fm(f.data(), f.size());
  EXPECT_LT((fm - ku).cwiseAbs().maxCoeff(), 1e-12 * ku.cwiseAbs().maxCoeff());
}

const char* kPull = R"(case: pull
description: a small block pulled apart
expected: breaks
geometry: {type: rectangle, width: 0.02, height: 0.04}
particles: {distribution: jitter, spacing: 0.002, seed: 5}
material: {tensile_strength: 3.0e6, cohesion: 3.0e6, friction_angle: 30, sliding_friction_angle: 20}
model: {features: failure, criterion: particle-stress}
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
  - {on: top, vy: 0.01}
loading: {duration: 0.0006, stop_after_drop: 0.2}
solver: {method: explicit}
outputs: {curve: top, curve_points: 100, fields: false}
)";

CaseRun run_pull(const std::vector<cases::Override>& overrides) {
  CaseRun run(cases::load_case_from_string(kPull, "pull.yaml", overrides, solver_registries()), "");
  run.run();
  return run;
}

// Requirement: damage shall never decrease: the broken-spring count along the curve is
// non-decreasing and the run ends with the specimen broken (force below 20 % of the peak).
TEST(FailureModel, DamageNeverDecreases) {
  const CaseRun run = run_pull({});
  const QuasiStaticResult& r = run.quasi_static();
  ASSERT_GT(r.curve.size(), 10u);
  for (size_t i = 1; i < r.curve.size(); ++i)
    EXPECT_GE(r.curve[i].broken, r.curve[i - 1].broken);
  EXPECT_TRUE(r.stopped_after_drop);
  EXPECT_GT(run.failure_model()->state().n_broken(), 0);
}

// Requirement: the stability guard shall stop a displacement-controlled run whose step is above
// the critical one (1.6 x the damped limit; elastic scene under displacement control, so nothing
// breaks) with a StabilityError naming the time-step key, and never return a non-finite curve.
TEST(FailureModel, GuardStopsAnUnstableDisplacementControlledRun) {
  try {
    run_pull({{"solver.explicit.time_step_safety", "1.6"}, {"model.features", "elastic"}});
    FAIL() << "no StabilityError";
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("time_step_safety"), std::string::npos);
  }
}

// Requirement: the same case and seed shall give the same force-displacement curve bit for bit,
// for both criteria.
TEST(FailureModel, SameSeedSameCurveBitForBit) {
  for (const char* c : {"particle-stress", "conventional"}) {
    const CaseRun a = run_pull({{"model.criterion", c}});
    const CaseRun b = run_pull({{"model.criterion", c}});
    ASSERT_EQ(a.quasi_static().curve.size(), b.quasi_static().curve.size());
    for (size_t i = 0; i < a.quasi_static().curve.size(); ++i) {
      EXPECT_EQ(a.quasi_static().curve[i].force, b.quasi_static().curve[i].force);
      EXPECT_EQ(a.quasi_static().curve[i].displacement, b.quasi_static().curve[i].displacement);
    }
  }
}

// Requirement: one and two threads shall give the same peak force within 1e-9 relative on a mesh
// large enough for the thread team (>= 4096 triangles).
TEST(FailureModel, OneAndTwoThreadsGiveTheSamePeak) {
  const std::vector<cases::Override> big = {
      {"particles.spacing", "0.0005"}, {"particles.distribution", "hex"},
      {"geometry.width", "0.04"},      {"geometry.height", "0.012"},
      {"loading.duration", "0.00003"}, {"boundary_conditions.2.vy", "0.05"}};
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const CaseRun one = run_pull(big);
  omp_set_num_threads(2);
  const CaseRun two = run_pull(big);
  omp_set_num_threads(saved);
  ASSERT_GE(one.model().n_triangles(), kParallelThreshold);
  const double p1 = one.quasi_static().peak_force, p2 = two.quasi_static().peak_force;
  EXPECT_GT(p1, 0.0);
  EXPECT_NEAR(p1, p2, 1e-9 * p1);
}

} // namespace
} // namespace psm::solver

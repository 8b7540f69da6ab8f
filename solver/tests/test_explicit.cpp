// The explicit solver: energy conservation without damping, the stability guard, and damped
// explicit against the static solution (its oracle).
#include "common/mesh/distributions.h"
#include "solver/integrators/explicit_solver.h"
#include "solver/integrators/static_solver.h"
#include "solver/integrators/time_step.h"

#include <cmath>

#include <gtest/gtest.h>
#include <omp.h>

namespace psm::solver {
namespace {

/// A 50 x 100 mm block of particles: its model, the bottom fixed, a load on the top.
struct LoadedBlock {
  mesh::Mesh mesh;
  std::unique_ptr<SpringModel> model;
  model::Constraints fixed_bottom;
  std::vector<double> load_top;
};

LoadedBlock make_block(mesh::Distribution d, double h) {
  LoadedBlock s;
  mesh::ParticleOptions opt;
  opt.distribution = d;
  opt.spacing = h;
  opt.seed = 2;
  s.mesh = mesh::generate(mesh::Domain::rectangle(0, 0, 0.05, 0.1), opt);
  s.model = std::make_unique<SpringModel>(s.mesh, model::Material{}, 1.0,
                                          StiffnessSource{false, Calibration::exact});
  s.load_top.assign(s.model->n_dofs(), 0.0);
  for (int n = 0; n < s.mesh.n_points(); ++n) {
    if (s.mesh.points[n].y < 1e-12) {
      s.fixed_bottom.dofs.push_back(2 * n), s.fixed_bottom.dofs.push_back(2 * n + 1);
    }
    if (s.mesh.points[n].y > 0.1 - 1e-12) s.load_top[2 * n + 1] = -1e3;
  }
  s.fixed_bottom.values.assign(s.fixed_bottom.dofs.size(), 0.0);
  return s;
}

std::vector<double> disturbance(const LoadedBlock& s) {
  std::vector<double> u(s.model->n_dofs());
  for (int i = 0; i < s.model->n_dofs(); ++i)
    u[i] = 1e-6 * std::sin(78.233 * i + 0.5);
  return u;
}

// Requirement: with no damping and no load after an initial disturbance, leapfrog's invariant
// 1/2 v(n-1/2).M v(n+1/2) + 1/2 u_n.K u_n shall be conserved over 1e4 steps at 0.95 of the
// estimated critical step: every sample within 1e-9 of the first (round-off; the invariant is
// exact for a linear system). Regression: the strain energy was taken at u(n+1), half a step off
// the shadow kinetic energy, so the sum drifted by 0.6 % or 4.5 % depending on which particle the
// disturbance's phase fell on (the particle numbering).
TEST(Explicit, UndampedEnergyIsConservedBelowTheCriticalStep) {
  const LoadedBlock s = make_block(mesh::Distribution::jitter, 0.005);
  ExplicitOptions opt;
  opt.damping = model::Damping::none;
  opt.time_step_safety = 0.95;
  opt.max_steps = 10000;
  opt.check_interval = 10;
  opt.stop_at_equilibrium = false;
  opt.record_energy = true;
  const ExplicitResult r = run_explicit(
      *s.model, s.fixed_bottom, std::vector<double>(s.model->n_dofs(), 0.0), opt, disturbance(s));
  ASSERT_EQ(r.steps, 10000);
  ASSERT_EQ(r.energy.size(), 1000u);
  const double first = r.energy.front().kinetic + r.energy.front().strain;
  EXPECT_GT(first, 0.0);
  double worst = 0.0;
  for (const EnergySample& e : r.energy)
    worst = std::max(worst, std::abs((e.kinetic + e.strain) / first - 1.0));
  EXPECT_LT(worst, 1e-9);
  // Not a constant: the two energies trade (the strain energy's range is a good part of it).
  double strain_min = first, strain_max = 0.0;
  for (const EnergySample& e : r.energy)
    strain_min = std::min(strain_min, e.strain), strain_max = std::max(strain_max, e.strain);
  EXPECT_GT(strain_max - strain_min, 0.1 * first);
}

// Requirement: at 1.05 of the estimated critical step the solver shall detect the growth and stop
// with a clear message naming the time step and the key to change, never a NaN.
TEST(Explicit, AboveTheCriticalStepTheGuardFires) {
  const LoadedBlock s = make_block(mesh::Distribution::jitter, 0.005);
  ExplicitOptions opt;
  opt.damping = model::Damping::none;
  opt.time_step_safety = 1.05;
  opt.max_steps = 10000;
  opt.stop_at_equilibrium = false;
  try {
    run_explicit(*s.model, s.fixed_bottom, std::vector<double>(s.model->n_dofs(), 0.0), opt,
                 disturbance(s));
    FAIL() << "no StabilityError at 1.05 dt_crit";
  } catch (const StabilityError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unstable at step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("solver.explicit.time_step_safety"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dt/dt_crit = 1.05"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("nan"), std::string::npos) << msg;
  }
}

// Requirement: both drivers shall take their step and their guard from one place: dt = safety x
// dt_crit / sqrt(1 + alpha) under local damping (safety x dt_crit otherwise, a given step as
// given), and the guard shall pass an energy at the limit and stop one above it, or a non-finite
// value, naming the driver, what was put in and dt/dt_crit.
TEST(Explicit, OneTimeStepChoiceAndOneGuard) {
  EXPECT_DOUBLE_EQ(choose_time_step(2e-6, model::Damping::local, 0.7, 0.9, 0.0),
                   0.9 * 2e-6 / std::sqrt(1.7));
  EXPECT_DOUBLE_EQ(choose_time_step(2e-6, model::Damping::viscous, 0.7, 0.9, 0.0), 0.9 * 2e-6);
  EXPECT_EQ(choose_time_step(2e-6, model::Damping::local, 0.7, 0.9, 3e-7), 3e-7);
  EXPECT_NO_THROW(
      check_stability("quasi-static explicit solver", 5, 10.0, 1.0, "the work", 10.0, 1e-7, 1e-7));
  const auto message = [](double energy, bool finite) -> std::string {
    try {
      check_stability("quasi-static explicit solver", 5, energy, 1.0, "the work", 10.0, 1.05e-7,
                      1e-7, finite);
    } catch (const StabilityError& e) {
      return e.what();
    }
    return "";
  };
  for (const std::string& msg : {message(10.001, true), message(1.0, false), message(NAN, true)}) {
    EXPECT_EQ(msg.rfind("quasi-static explicit solver: unstable at step 5", 0), 0u) << msg;
    EXPECT_NE(msg.find("(the work: 1 J)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dt/dt_crit = 1.05"), std::string::npos) << msg;
  }
}

// The Lanczos estimate is close to the true largest eigenvalue (dense check on a small mesh) and
// never below it by more than round-off.
TEST(Explicit, EigenvalueEstimateMatchesDenseSolve) {
  const LoadedBlock s = make_block(mesh::Distribution::packed, 0.01);
  std::vector<char> fixed(s.model->n_dofs(), 0);
  for (int d : s.fixed_bottom.dofs)
    fixed[d] = 1;
  const EigenEstimate est = estimate_max_eigenvalue(*s.model, fixed);
  const Eigen::MatrixXd k = Eigen::MatrixXd(s.model->assemble_stiffness());
  std::vector<int> free;
  for (int i = 0; i < s.model->n_dofs(); ++i)
    if (!fixed[i]) free.push_back(i);
  Eigen::MatrixXd a(free.size(), free.size());
  const std::vector<double>& m = s.model->lumped_mass();
  for (size_t i = 0; i < free.size(); ++i)
    for (size_t j = 0; j < free.size(); ++j)
      a(i, j) = k(free[i], free[j]) / std::sqrt(m[free[i]] * m[free[j]]);
  const double exact = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff();
  EXPECT_GE(est.lambda_max, exact * (1 - 1e-10));
  EXPECT_NEAR(est.lambda_max / exact, 1.0, 1e-4);
}

// Requirement: damped explicit (local and viscous damping) shall equal the static solution within
// 1e-4 relative.
TEST(Explicit, DampedExplicitEqualsStatic) {
  for (mesh::Distribution d : {mesh::Distribution::hex, mesh::Distribution::packed}) {
    const LoadedBlock s = make_block(d, 0.005);
    const StaticResult st = solve_static(*s.model, s.fixed_bottom, s.load_top);
    for (model::Damping damping : {model::Damping::local, model::Damping::viscous}) {
      ExplicitOptions opt;
      opt.damping = damping;
      opt.damping_coefficient = damping == model::Damping::local ? 0.7 : 0.9;
      opt.tolerance = 1e-9;
      const ExplicitResult r = run_explicit(*s.model, s.fixed_bottom, s.load_top, opt);
      EXPECT_TRUE(r.converged);
      double max_diff = 0, max_u = 0;
      for (int i = 0; i < s.model->n_dofs(); ++i) {
        max_diff = std::max(max_diff, std::abs(r.u[i] - st.u[i]));
        max_u = std::max(max_u, std::abs(st.u[i]));
      }
      EXPECT_LT(max_diff / max_u, 1e-4) << "damping " << static_cast<int>(damping);
    }
  }
}

// Requirement: the fused step (the particle sums of the gather schedule formed in the update
// loop) and advance(n) (n steps in one parallel region) shall give the same bits as the step that
// gathers f first, for every damping law, with and without displacement control, on one thread
// and two; f() after them shall equal the operator's forces at u bit for bit. (Regression: the
// fusion must not reorder a sum.)
TEST(Explicit, FusedStepGivesTheSameBitsAsTheGatheredStep) {
  LoadedBlock s = make_block(mesh::Distribution::packed, 0.001);
  ASSERT_TRUE(s.model->has_corner_forces());
  ASSERT_TRUE(s.model->use_threads());
  std::vector<double> pv(s.model->n_dofs(), 0.0);
  for (size_t k = 0; k < s.fixed_bottom.dofs.size(); k += 2)
    pv[s.fixed_bottom.dofs[k]] = 1e-3;
  const int threads = omp_get_max_threads();
  for (const model::Damping damping :
       {model::Damping::none, model::Damping::local, model::Damping::viscous})
    for (const bool controlled : {false, true}) {
      std::vector<double> u_ref;
      for (const int n_threads : {1, 2})
        for (const int mode : {0, 1, 2}) { // gathered steps, fused steps, advance()
          const bool fused = mode > 0;
          omp_set_num_threads(n_threads);
          CentralDifference cd(*s.model, s.fixed_bottom, s.load_top, damping, 0.3, 2e-8,
                               disturbance(s), {});
          if (controlled) cd.set_prescribed_velocities(pv);
          if (damping == model::Damping::viscous) cd.update_viscous_coefficient(1e4);
          if (mode == 2) {
            cd.advance(30);
            cd.step(true); // a step with statistics after fused ones gathers f first
            cd.advance(19);
          } else {
            for (int step = 0; step < 50; ++step)
              cd.step(!fused);
          }
          if (u_ref.empty()) u_ref = cd.u();
          for (int i = 0; i < s.model->n_dofs(); ++i)
            ASSERT_EQ(cd.u()[i], u_ref[i])
                << "dof " << i << " threads " << n_threads << " mode " << mode;
          std::vector<double> f(s.model->n_dofs());
          s.model->internal_forces(cd.u().data(), f.data());
          for (int i = 0; i < s.model->n_dofs(); ++i)
            ASSERT_EQ(cd.f()[i], f[i]) << "dof " << i;
        }
    }
  omp_set_num_threads(threads);
}

// Requirement: an explicit run with the scatter schedule (the unfused step: one force pass, one
// update pass) shall give the gather run's u, v and f bit for bit over 200 steps, with the element
// and the cst kernel, on one thread and two, in steps with and without statistics and in advance().
TEST(Explicit, ScatterRunGivesTheGatherRunsBits) {
  LoadedBlock s = make_block(mesh::Distribution::packed, 0.001);
  const int threads = omp_get_max_threads();
  for (const ForceKernel kernel : {ForceKernel::element, ForceKernel::cst}) {
    const StiffnessSource exact{false, Calibration::exact};
    const SpringModel gather(s.mesh, model::Material{}, 1.0, exact, kernel, ForceSchedule::gather);
    const SpringModel scatter(s.mesh, model::Material{}, 1.0, exact, kernel,
                              ForceSchedule::scatter);
    ASSERT_FALSE(scatter.has_corner_forces());
    ASSERT_TRUE(scatter.use_threads());
    for (const int n_threads : {1, 2}) {
      omp_set_num_threads(n_threads);
      std::vector<double> u_ref, v_ref, f_ref;
      for (const SpringModel* model : {&gather, &scatter}) {
        CentralDifference cd(*model, s.fixed_bottom, s.load_top, model::Damping::local, 0.7, 2e-8,
                             disturbance(s), {});
        for (int step = 0; step < 100; ++step)
          cd.step(step % 10 == 0);
        cd.advance(99);
        cd.step(true);
        if (u_ref.empty()) {
          u_ref = cd.u(), v_ref = cd.v(), f_ref = cd.f();
          continue;
        }
        const std::string where =
            std::string(name_of(kernel)) + ", threads " + std::to_string(n_threads) + ", dof ";
        for (int i = 0; i < model->n_dofs(); ++i) {
          ASSERT_EQ(cd.u()[i], u_ref[i]) << where << i;
          ASSERT_EQ(cd.v()[i], v_ref[i]) << where << i;
          ASSERT_EQ(cd.f()[i], f_ref[i]) << where << i;
        }
      }
    }
  }
  omp_set_num_threads(threads);
}

// Requirement: on the interior of the equilateral lattice (boundary particles fixed, so that the
// lighter half triangles at the sides do not count) the estimated critical step shall be the
// infinite lattice's within 3 %, and not above it. Derivation (Bloch waves): for the lumped-mass
// CST lattice of side h, one node per cell (mass 2 A rho t, A = sqrt(3)/4 h^2) and two triangles
// per cell, the largest eigenvalue of the 2x2 dynamical matrix over the Brillouin zone gives
// dt_crit = 2 / sqrt(lambda_max) = (sqrt(3)/2) h / c_p, c_p = sqrt(D11 / rho), for every nu
// (evaluated for nu = 0, 0.23, 0.3, 0.45; the uniform right-isosceles grid gives h / (sqrt(2)
// c_p); docs/spring-model.md). With the boundary fixed the free particles are interior ones, so
// the free system is a principal submatrix of the infinite lattice's: its lambda_max is at most
// the infinite one's, its true step at least sqrt(3)/2. The Lanczos estimate (Ritz value plus
// residual) lies above the true lambda_max, here by at least 2 % (measured 0.857 h / c_p at
// h = 5, 2.5, 1.25 mm), so the second assertion, that the estimate stays on the safe side of the
// infinite lattice, is a measured property, not one the two bounds imply. On the whole block the
// half triangles at the sides set the limit instead (measured 0.50 h / c_p).
TEST(Explicit, CriticalStepOfTheEquilateralLatticeInterior) {
  const double h = 0.005;
  LoadedBlock s = make_block(mesh::Distribution::hex, h);
  std::vector<char> fixed(s.model->n_dofs(), 0);
  for (const mesh::BoundaryEdge& e : mesh::boundary_edges(s.mesh))
    for (const int n : {e.a, e.b})
      fixed[2 * n] = fixed[2 * n + 1] = 1;
  const model::Material rock;
  const double c_p = std::sqrt(s.model->elasticity().d11 / rock.density);
  const double interior = critical_time_step(estimate_max_eigenvalue(*s.model, fixed));
  const double lattice = std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(interior / (h / c_p), lattice, 0.03 * lattice);
  EXPECT_LE(interior / (h / c_p), lattice * (1 + 1e-9));
  const double whole = critical_time_step(
      estimate_max_eigenvalue(*s.model, std::vector<char>(s.model->n_dofs(), 0)));
  EXPECT_LT(whole, 0.7 * interior);
}

} // namespace
} // namespace psm::solver

// The event-driven driver (solver/drivers/event_driven.h): first events in closed form on tiny
// systems, rank-updated factorizations against fresh ones, the criteria's load factors against
// the criteria, the total form of Eq. 33, determinism, and the keys that select it.
#include "common/io/curve.h"
#include "common/mesh/distributions.h"
#include "common/tests/temp_dir.h"
#include "solver/drivers/event_driven.h"
#include "solver/drivers/run_case.h"
#include "solver/integrators/updatable_cholesky.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <omp.h>

namespace psm::solver {
namespace {

constexpr double kE = 38e9, kNu = 0.23, kSigmaT = 3e6, kC = 3e6;

model::Material rock() {
  model::Material m; // rho 2500, E 38 GPa, nu 0.23, plane strain
  m.tensile_strength = kSigmaT;
  m.cohesion = kC;
  m.friction_angle = 30.0;
  m.sliding_friction_angle = 30.0;
  return m;
}

/// A w x h rectangle of three triangles: the corners and the top midpoint.
mesh::Mesh three_triangle_strip(double w, double h) {
  mesh::Mesh m;
  m.points = {{0, 0}, {w, 0}, {w, h}, {w / 2, h}, {0, h}};
  m.triangles = {{0, 1, 3}, {1, 2, 3}, {0, 3, 4}};
  m.region.assign(3, 0);
  return m;
}

/// A square of side h split by its diagonal (0, 2): two right triangles.
mesh::Mesh square(double h) {
  mesh::Mesh m;
  m.points = {{0, 0}, {h, 0}, {h, h}, {0, h}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.region.assign(2, 0);
  return m;
}

/// Bottom held vertically, node 0 horizontally, the top pulled at v [m/s].
model::Constraints pulled(const mesh::Mesh& m, double v) {
  double top = 0.0;
  for (const mesh::Point& p : m.points)
    top = std::max(top, p.y);
  model::Constraints c;
  for (int p = 0; p < m.n_points(); ++p) {
    if (p == 0) c.dofs.push_back(0), c.values.push_back(0.0), c.velocities.push_back(0.0);
    if (m.points[p].y == 0.0 || m.points[p].y == top) {
      c.dofs.push_back(2 * p + 1);
      c.values.push_back(0.0);
      c.velocities.push_back(m.points[p].y == top ? v : 0.0);
    }
  }
  return c;
}

std::unique_ptr<FailureModel>
model_of(const mesh::Mesh& m, model::Criterion c,
         model::ParticleStress k = model::ParticleStress::cst_average) {
  FailureSettings fs;
  fs.criterion = c;
  fs.particle_stress = k;
  fs.strength = make_strength(rock());
  return std::make_unique<FailureModel>(m, rock(), 1.0, StiffnessSource{false, Calibration::exact},
                                        ForceKernel::automatic, fs);
}

EventDrivenResult drive(FailureModel& model, const mesh::Mesh& m, double v, double duration,
                        long max_events) {
  const model::Constraints c = pulled(m, v);
  EventDrivenOptions opt;
  opt.duration = duration;
  opt.max_events = max_events;
  double top = 0.0;
  for (const mesh::Point& p : m.points)
    top = std::max(top, p.y);
  for (int p = 0; p < m.n_points(); ++p)
    if (m.points[p].y == top) opt.curve_dofs.push_back(2 * p + 1);
  return run_event_driven(model, c, std::vector<double>(2 * m.n_points(), 0.0), opt);
}

// Requirement: under the uniform uniaxial stress of a pulled strip the particle-stress criterion
// (cst-average, and the FEM's element measure) shall give the first event in closed form:
// sigma_yy = E eps / (1 - nu^2) (plane strain, sides free) reaches sigma_t at
// lambda = sigma_t (1 - nu^2) h / (E v T), with the force sigma_t W t.
TEST(EventDriven, ThreeTriangleStripFirstEventInClosedForm) {
  const double w = 0.02, h = 0.01, v = 1e-3, duration = 1.0;
  const double lambda = kSigmaT * (1 - kNu * kNu) * h / (kE * v * duration);
  for (model::ParticleStress k :
       {model::ParticleStress::cst_average, model::ParticleStress::element}) {
    const mesh::Mesh m = three_triangle_strip(w, h);
    auto model = model_of(m, model::Criterion::particle_stress, k);
    const EventDrivenResult r = drive(*model, m, v, duration, 1);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].load_factor, lambda, 1e-9 * lambda);
    EXPECT_NEAR(r.events[0].force, kSigmaT * w, 1e-9 * kSigmaT * w);
    EXPECT_EQ(r.events[0].mode, FailureMode::tension);
  }
}

// Requirement: on a square of two right triangles the conventional criterion (Eq. 18) shall
// break a vertical edge first, at the load factor of its two springs by hand: kn = t D11 cot(45)
// / 2, fn = kn h eps, A_c = t h sqrt(5) / 6 (midpoint to centroid), so
// lambda = sigma_t sqrt(5) / (3 D11 eps_ref) with eps_ref = v T / h (the diagonal carries no
// conventional spring: cot 90 = 0).
TEST(EventDriven, TwoSpringsOfASquareFirstEventByHand) {
  const double h = 0.01, v = 1e-3, duration = 1.0;
  const double d11 = kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu));
  const double eps = v * duration / h; // the reference strain eps_yy (sides free)
  const double lambda = kSigmaT * std::sqrt(5.0) / (3.0 * d11 * eps);
  const mesh::Mesh m = square(h);
  auto model = model_of(m, model::Criterion::conventional);
  const EventDrivenResult r = drive(*model, m, v, duration, 1);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].load_factor, lambda, 1e-9 * lambda);
  EXPECT_EQ(r.events[0].mode, FailureMode::tension);
  const Edge& e = model->topology().edge(r.events[0].edge);
  EXPECT_EQ(m.points[e.a].x, m.points[e.b].x) << "a vertical edge";
  // the two vertical edges tie: the lower index breaks (docs/failure.md)
  for (int k = 0; k < r.events[0].edge; ++k) {
    const Edge& ek = model->topology().edge(k);
    EXPECT_NE(m.points[ek.a].x, m.points[ek.b].x) << k;
  }
}

/// The reduced stiffness (free dofs) of a jittered block with its bottom fixed.
Eigen::SparseMatrix<double> block_stiffness(std::vector<std::array<int, 3>>& tris,
                                            std::vector<Matrix6>& ks, std::vector<int>& free) {
  mesh::ParticleOptions opt;
  opt.distribution = mesh::Distribution::jitter;
  opt.spacing = 0.004;
  const mesh::Mesh m = mesh::generate(mesh::Domain::rectangle(0, 0, 0.02, 0.03), opt);
  const SpringModel model(m, rock(), 1.0, StiffnessSource{false, Calibration::exact});
  free.assign(2 * m.n_points(), -1);
  int n = 0;
  for (int p = 0; p < m.n_points(); ++p)
    if (m.points[p].y > 1e-12) free[2 * p] = n++, free[2 * p + 1] = n++;
  std::vector<Eigen::Triplet<double>> t;
  for (int e = 0; e < model.n_triangles(); ++e) {
    tris.push_back(model.triangle(e));
    ks.push_back(model.element_stiffness(e));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const int fi = free[2 * tris.back()[i / 2] + i % 2],
                  fj = free[2 * tris.back()[j / 2] + j % 2];
        if (fi >= 0 && fj >= 0) t.emplace_back(fi, fj, ks.back()(i, j));
      }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// Requirement: a factorization modified by rank updates and downdates (triangles taken out at
// half stiffness, springs added) shall solve like a fresh factorization of the modified matrix,
// to 1e-10.
TEST(UpdatableCholesky, RankUpdatedSolvesEqualAFreshFactorization) {
  std::vector<std::array<int, 3>> tris;
  std::vector<Matrix6> ks;
  std::vector<int> free;
  Eigen::SparseMatrix<double> a = block_stiffness(tris, ks, free);
  UpdatableCholesky updated;
  updated.factorize(a);
  std::mt19937 rng(7);
  for (int step = 0; step < 60; ++step) {
    const int t = static_cast<int>(rng() % tris.size());
    std::vector<int> index;
    std::vector<int> local;
    for (int i = 0; i < 6; ++i)
      if (const int f = free[2 * tris[t][i / 2] + i % 2]; f >= 0)
        index.push_back(f), local.push_back(i);
    const double scale = step % 3 == 2 ? 0.3 : -0.5; // soften (downdate) or stiffen (update)
    Eigen::MatrixXd da(index.size(), index.size());
    for (size_t i = 0; i < index.size(); ++i)
      for (size_t j = 0; j < index.size(); ++j)
        da(i, j) = scale * ks[t](local[i], local[j]);
    updated.modify(index, da);
    for (size_t i = 0; i < index.size(); ++i)
      for (size_t j = 0; j < index.size(); ++j)
        a.coeffRef(index[i], index[j]) += da(i, j);
    ks[t] *= 1.0 + scale;
  }
  UpdatableCholesky fresh;
  fresh.factorize(a);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), -1.0, 2.0);
  const Eigen::VectorXd x1 = updated.solve(b), x2 = fresh.solve(b);
  EXPECT_LE((x1 - x2).norm(), 1e-10 * x2.norm());
  EXPECT_LE((a * x1 - b).norm(), 1e-10 * b.norm());
  EXPECT_GT(updated.n_rank_one(), 60);
}

// Requirement: a downdate that leaves the matrix indefinite shall be refused with an error, not
// give a wrong solve.
TEST(UpdatableCholesky, AnIndefiniteDowndateIsRefused) {
  Eigen::SparseMatrix<double> a(2, 2);
  a.insert(0, 0) = 2.0, a.insert(1, 1) = 1.0;
  UpdatableCholesky f;
  f.factorize(a);
  Eigen::MatrixXd da(1, 1);
  da << -3.0;
  EXPECT_THROW(f.modify({0}, da), std::runtime_error);
  Eigen::SparseMatrix<double> b(2, 2);
  b.insert(0, 0) = -1.0, b.insert(1, 1) = 1.0;
  EXPECT_THROW(f.factorize(b), std::runtime_error);
}

// Requirement: the load factor of each criterion shall be where the criterion itself switches:
// below (1 - 1e-9) lambda nothing, above (1 + 1e-9) lambda the mode it names.
TEST(EventDriven, LoadFactorsAgreeWithTheCriteria) {
  Strength s = make_strength(rock());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5e6, 5e6);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    s.g_ft = trial % 4 == 1 ? 50.0 : 0.0;
    s.g_fc = trial % 4 == 2 ? 200.0 : 0.0;
    const Eigen::Vector3d p = principal_stresses(u(rng), u(rng), u(rng), s);
    const CriticalFactor f = particle_stress_factor(p, 0.002, s);
    const double fn = u(rng) * 1e-3, fs = u(rng) * 1e-3, area = 1e-3;
    const CriticalFactor g = conventional_factor(fn, fs, area, s);
    if (std::isfinite(f.factor)) {
      EXPECT_EQ(particle_stress_criterion((1 - 1e-9) * f.factor * p, 0.002, s), FailureMode::none);
      EXPECT_EQ(particle_stress_criterion((1 + 1e-9) * f.factor * p, 0.002, s), f.mode);
      ++checked;
    }
    if (std::isfinite(g.factor)) {
      const double lo = (1 - 1e-9) * g.factor, hi = (1 + 1e-9) * g.factor;
      EXPECT_EQ(conventional_criterion(lo * fn, lo * fs, area, s), FailureMode::none);
      EXPECT_EQ(conventional_criterion(hi * fn, hi * fs, area, s), g.mode);
    }
  }
  EXPECT_GT(checked, 500);
}

// Requirement: Eq. 33 in total form shall be positively homogeneous (doubling the displacements
// doubles the forces, in the same state), carry nothing when open, stick below the static cap
// and slide at fn tan(psi) above it, remembering that it slid.
TEST(EventDriven, TotalCoulombIsHomogeneousAndRemembersSliding) {
  Strength s = make_strength(rock());
  s.sliding_friction = 10.0 * std::numbers::pi / 180;
  const double kn = 2e10, ks = 1e10;
  bool slid = false;
  EXPECT_EQ(coulomb_total(1e-6, 5e-6, kn, ks, s, slid).state, PairState::open);
  const TotalCoulomb a = coulomb_total(-1e-6, 1e-7, kn, ks, s, slid);
  EXPECT_EQ(a.state, PairState::stick);
  EXPECT_FALSE(slid);
  const TotalCoulomb b = coulomb_total(-2e-6, 2e-7, kn, ks, s, slid);
  EXPECT_DOUBLE_EQ(b.forces.fn, 2 * a.forces.fn);
  EXPECT_DOUBLE_EQ(b.forces.fs, 2 * a.forces.fs);
  const TotalCoulomb c = coulomb_total(-1e-6, 3e-6, kn, ks, s, slid);
  EXPECT_EQ(c.state, PairState::slip);
  EXPECT_TRUE(slid);
  EXPECT_NEAR(c.forces.fs, c.forces.fn * std::tan(s.sliding_friction), 1e-9 * c.forces.fs);
  // once slid, the cap is tan(psi): 1.5e-6 sticks under tan(phi) (cap 1.15e4) but slides now
  EXPECT_EQ(coulomb_total(-1e-6, 1.5e-6, kn, ks, s, slid).state, PairState::slip);
}

cases::CaseSpec dogbone(const std::vector<cases::Override>& extra) {
  std::vector<cases::Override> o = {
      {"sweeps", "[]"}, {"solver.method", "event-driven"}, {"particles.spacing", "0.004"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return cases::load_case(std::string(PSM_CASES_DIR) + "/dogbone-tension.yaml", o,
                          solver_registries());
}

// Requirement: the event-driven run shall give the same bits on 1 and 2 threads, and the same
// events (edges, and load factors to 1e-10) whether the factorization is updated by rank or
// renewed at every event.
TEST(EventDriven, DeterministicAndUpdatesEqualRefactorizations) {
  const auto run = [](int threads, const char* interval) {
    omp_set_num_threads(threads);
    CaseRun r(dogbone({{"solver.event_driven.refactor_interval", interval}}), "");
    r.run();
    return r.event_driven();
  };
  const EventDrivenResult a = run(1, "500"), b = run(2, "500"), c = run(1, "1");
  omp_set_num_threads(1);
  ASSERT_GT(a.events.size(), 5u);
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (size_t i = 0; i < a.curve.size(); ++i) {
    EXPECT_EQ(a.curve[i].force, b.curve[i].force) << i;
    EXPECT_EQ(a.curve[i].displacement, b.curve[i].displacement) << i;
  }
  ASSERT_EQ(a.events.size(), c.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].edge, c.events[i].edge) << i;
    EXPECT_NEAR(a.events[i].load_factor, c.events[i].load_factor, 1e-10 * a.events[i].load_factor);
  }
  EXPECT_GT(c.n_factorizations, static_cast<long>(a.events.size()) - 1);
}

// Requirement: the event-driven run's peak (peak_event, time_to_peak_seconds) shall be the
// curve's first peak (io::FirstPeak, the largest force up to the first drop), the peak every
// solver's summary reports (peak_step, peak_force), also in a run that goes on after the drop to
// the end of the loading (regression: the driver took the largest force of the whole run).
TEST(EventDriven, ThePeakEventIsTheCurvesFirstPeak) {
  CaseRun r(dogbone({{"loading.stop_after_drop", "0"}}), "");
  r.run();
  const EventDrivenResult& ev = r.event_driven();
  ASSERT_EQ(ev.stop_reason, "end-of-loading");
  const io::CurveStats stats = io::curve_stats(ev.curve);
  ASSERT_GT(ev.curve.back().step, ev.peak_event + 5);        // events after the peak
  EXPECT_LT(ev.curve.back().force, 0.75 * stats.peak_force); // and a drop among them
  EXPECT_EQ(ev.peak_event, ev.curve[stats.peak_index].step);
  EXPECT_EQ(ev.peak_force, stats.peak_force);
  EXPECT_EQ(r.summary().number("peak_event"), r.summary().number("peak_step"));
  EXPECT_EQ(r.summary().number("peak_force"), ev.peak_force);
}

// Requirement: a disc between frictionless rigid platens (cases/brazilian-disc.yaml: named arcs,
// free along them) shall break first at its centre, split along the loaded diameter (the broken
// springs within R/8 of it, R = 25 mm) and leave the halves free to move apart along the platens:
// the run ends in a collapse (the half without the horizontal support is a mechanism). The curve
// on the named arc is its reaction in y, the component its condition prescribes: force =
// -reaction_top-platen_y at every point (pushed down), the summary's peak its largest.
TEST(EventDriven, BrazilianDiscSplitsAlongTheLoadedDiameter) {
  const psm::testing::TempDir dir("brazilian");
  const std::string out = (dir.path / "run").string();
  CaseRun r(cases::load_case(std::string(PSM_CASES_DIR) + "/brazilian-disc.yaml", {},
                             solver_registries()),
            out);
  r.run();
  EXPECT_EQ(r.event_driven().stop_reason, "collapse");
  std::vector<std::array<double, 2>> at; // broken_springs.csv: ..., x, y (the edge's midpoint)
  std::ifstream csv(out + "/broken_springs.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.substr(line.size() - 4), ",x,y");
  while (std::getline(csv, line)) {
    const std::size_t y = line.rfind(','), x = line.rfind(',', y - 1);
    at.push_back({std::stod(line.substr(x + 1, y - x - 1)), std::stod(line.substr(y + 1))});
  }
  ASSERT_GT(at.size(), 20u);
  const double r_disc = 0.025, h = 0.002;
  EXPECT_LT(std::hypot(at.front()[0], at.front()[1]), h) << "the first break at the centre";
  std::vector<double> offset;
  for (const std::array<double, 2>& p : at)
    offset.push_back(std::abs(p[0]));
  std::nth_element(offset.begin(), offset.begin() + offset.size() / 2, offset.end());
  EXPECT_LT(offset[offset.size() / 2], r_disc / 8) << "the median distance from the diameter";
  const io::Table curve = io::read_table(out + "/curve.csv");
  double largest = 0.0;
  for (const std::vector<double>& row : curve.rows) {
    EXPECT_NEAR(row[curve.column("force")], -row[curve.column("reaction_top-platen_y")],
                1e-9 * 238e3);
    largest = std::max(largest, row[curve.column("force")]);
  }
  EXPECT_EQ(r.summary().number("peak_force"), largest);
}

// Requirement: a curve on a named curve whose conditions prescribe both components, or none,
// shall be refused naming outputs.curve, the name and what is valid; so shall a name the
// geometry does not have, with the names it has.
TEST(EventDriven, ACurveOnANamedCurveNeedsOneComponent) {
  const std::string file = std::string(PSM_CASES_DIR) + "/brazilian-disc.yaml";
  const auto error = [&](const std::vector<cases::Override>& o) -> std::string {
    try {
      CaseRun r(cases::load_case(file, o, solver_registries()), "");
      r.run();
    } catch (const cases::CaseError& e) {
      return e.what();
    }
    return "";
  };
  const std::string both = error({{"boundary_conditions.0.ux", "0"}});
  EXPECT_NE(both.find("outputs.curve"), std::string::npos) << both;
  EXPECT_NE(both.find("both ux and uy"), std::string::npos) << both;
  const std::string none = error({{"outputs.curve", "left-arc"}});
  EXPECT_NE(none.find("prescribe neither"), std::string::npos) << none;
  const std::string unknown = error({{"outputs.curve", "top-platn"}});
  EXPECT_NE(unknown.find("unknown name"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("top-platen"), std::string::npos) << unknown;
  const std::string corner = error({{"outputs.curve", "top-left"}});
  EXPECT_NE(corner.find("not on one particle"), std::string::npos) << corner;
}

cases::CaseSpec ucs(const std::vector<cases::Override>& extra) {
  std::vector<cases::Override> o = {{"sweeps", "[]"},
                                    {"solver.method", "event-driven"},
                                    {"particles.spacing", "0.005"},
                                    {"material.sliding_friction_angle", "10"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return cases::load_case(std::string(PSM_CASES_DIR) + "/ucs-compression.yaml", o,
                          solver_registries());
}

// Requirement: the state an event records shall be in equilibrium with Eq. 33 in total form:
// the damaged triangles' springs plus every broken pair's Coulomb force (sliding pairs at
// |fs| = fn tan psi, none above it) balance on every free particle, to 1e-7 of the load (the
// pair iteration stops when the displacements move by less than pair_tolerance = 1e-8).
TEST(EventDriven, SettledPairsAreInEquilibriumWithCoulomb) {
  CaseRun r(ucs({{"solver.event_driven.max_events", "120"}}), "");
  r.run();
  const EventDrivenResult& ev = r.event_driven();
  ASSERT_EQ(ev.stop_reason, "max-events");
  const FailureModel& fm = *r.failure_model();
  const std::vector<double>& u = ev.u;
  std::vector<double> f(u.size(), 0.0);
  for (int t = 0; t < fm.elastic().n_triangles(); ++t) {
    const std::array<int, 3>& tri = fm.elastic().triangle(t);
    Vector6 ue;
    for (int c = 0; c < 3; ++c)
      ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
    const Vector6 fe = fm.state().triangle_stiffness(t) * ue;
    for (int c = 0; c < 3; ++c)
      f[2 * tri[c]] += fe[2 * c], f[2 * tri[c] + 1] += fe[2 * c + 1];
  }
  const double tan_psi = std::tan(10.0 * std::numbers::pi / 180.0);
  int n_sliding = 0;
  for (int k = 0; k < fm.pairs().size(); ++k) {
    const Edge& e = fm.topology().edge(fm.pairs().view(k).edge);
    const CoulombForces c = fm.pairs().forces(k, u.data());
    EXPECT_LE(std::abs(c.fs),
              c.fn * std::max(tan_psi, std::tan(30.0 * std::numbers::pi / 180.0)) * (1 + 1e-12) +
                  1e-300)
        << k;
    n_sliding += c.sliding;
    const double rx = c.fn * e.ex + c.fs * e.ey, ry = c.fn * e.ey - c.fs * e.ex;
    f[2 * e.b] -= rx, f[2 * e.b + 1] -= ry;
    f[2 * e.a] += rx, f[2 * e.a + 1] += ry;
  }
  EXPECT_GT(n_sliding, 10) << "the test must exercise sliding pairs";
  std::vector<bool> prescribed(u.size(), false);
  for (int d : r.constraints().dofs)
    prescribed[d] = true;
  double load = 0.0, residual = 0.0;
  for (size_t i = 0; i < u.size(); ++i)
    (prescribed[i] ? load : residual) += std::abs(f[i]);
  ASSERT_GT(load, 0.0);
  EXPECT_LT(residual, 1e-7 * load) << "residual " << residual << " load " << load;
}

// Requirement: a specimen that the damage turns into a mechanism (a block sliding on a band
// steeper than psi between frictionless platens) shall end with stop_reason collapse and force
// 0 at its last displacement; no quantity of the summary or point of the curve is NaN.
TEST(EventDriven, ACollapseEndsTheRunWithForceZeroNeverNaN) {
  CaseRun r(ucs({}), "");
  r.run();
  const EventDrivenResult& ev = r.event_driven();
  EXPECT_EQ(ev.stop_reason, "collapse");
  ASSERT_GT(ev.curve.size(), 3u);
  EXPECT_EQ(ev.curve.back().force, 0.0);
  EXPECT_EQ(ev.curve.back().displacement, ev.curve[ev.curve.size() - 2].displacement);
  for (const io::CurvePoint& p : ev.curve)
    EXPECT_TRUE(std::isfinite(p.force) && std::isfinite(p.displacement)) << p.step;
  EXPECT_EQ(r.summary().number("final_force_ratio"), 0.0);
  EXPECT_NEAR(r.summary().number("peak_stress"), 10.392304845e6, 1e-6 * 10.392304845e6);
}

std::string load_error(const std::vector<cases::Override>& o, const std::string& file) {
  try {
    cases::load_case(std::string(PSM_CASES_DIR) + "/" + file, o, solver_registries());
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  return "";
}

// Requirement: the keys that select the driver and the stress measure shall be refused where
// they do not apply, naming the key, the value and what is valid.
TEST(EventDriven, KeysAreRefusedWhereTheyDoNotApply) {
  EXPECT_EQ(
      load_error({{"sweeps", "[]"}, {"solver.method", "event-driven"}}, "dogbone-tension.yaml"),
      "");
  const std::string elastic =
      load_error({{"solver.method", "event-driven"}}, "five-distributions.yaml");
  EXPECT_NE(elastic.find("solver.method = event-driven: drives a failure scene: needs "
                         "model.features = failure"),
            std::string::npos)
      << elastic;
  const std::string conventional = load_error(
      {{"sweeps", "[]"}, {"model.criterion", "conventional"}, {"model.particle_stress", "element"}},
      "dogbone-tension.yaml");
  EXPECT_NE(conventional.find("model.particle_stress = element: is read by the particle-stress "
                              "criterion only"),
            std::string::npos)
      << conventional;
  const std::string unknown =
      load_error({{"sweeps", "[]"}, {"model.particle_stress", "average"}}, "dogbone-tension.yaml");
  EXPECT_NE(unknown.find("cst-average, intact-average, element, eq28"), std::string::npos)
      << unknown;
  for (const std::string& name :
       model::all_names<model::ParticleStress>()) // every table name loads
    EXPECT_EQ(
        load_error({{"sweeps", "[]"}, {"model.particle_stress", name}}, "dogbone-tension.yaml"), "")
        << name;
}

} // namespace
} // namespace psm::solver

// The static solver and the global operator on tiny systems checked by hand.
#include "common/mesh/distributions.h"
#include "solver/integrators/static_solver.h"
#include "solver/model/cst_kernel.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include <gtest/gtest.h>
#include <omp.h>

namespace psm::solver {
namespace {

mesh::Mesh unit_square() {
  mesh::Mesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.region = {0, 0};
  return m;
}

// Requirement: a two-triangle square under uniaxial stress sigma (plane stress, nu free to
// contract) shall give u_x = sigma/E x and u_y = -nu sigma/E y exactly (the CST is exact here).
TEST(Static, TwoTriangleSquareUnderUniaxialStress) {
  const mesh::Mesh m = unit_square();
  model::Material mat;
  mat.youngs_modulus = 1000.0;
  mat.poissons_ratio = 0.25;
  mat.plane_state = model::PlaneState::plane_stress;
  const SpringModel model(m, mat, 1.0, StiffnessSource{false, Calibration::exact});
  // Left side: u_x = 0; node 0 also u_y = 0. Right side pulled by sigma = 2 Pa: 1 N per node.
  model::Constraints c{{0, 1, 6}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  std::vector<double> f(8, 0.0);
  f[2] = 1.0, f[4] = 1.0;
  const StaticResult r = solve_static(model, c, f);
  EXPECT_EQ(r.factorization, "cholesky");
  EXPECT_NEAR(r.u[2], 2.0 / 1000.0, 1e-15); // node 1 (1, 0)
  EXPECT_NEAR(r.u[4], 2.0 / 1000.0, 1e-15); // node 2 (1, 1)
  EXPECT_NEAR(r.u[5], -0.25 * 2.0 / 1000.0, 1e-15);
  EXPECT_NEAR(r.u[7], -0.25 * 2.0 / 1000.0, 1e-15);
  // Reactions balance the load.
  EXPECT_NEAR(r.reactions[0] + r.reactions[6], -2.0, 1e-12);
}

// Requirement: internal forces shall sum to zero (momentum) and carry no moment (angular
// momentum) for the exact calibration, for any displacement; the springs kernel shall equal the
// element kernel.
TEST(Static, OperatorInvariantsAndKernels) {
  mesh::ParticleOptions opt;
  opt.distribution = mesh::Distribution::packed;
  opt.spacing = 0.01;
  const mesh::Mesh m = mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt);
  const SpringModel model(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
                          ForceKernel::element);
  std::vector<double> u(model.n_dofs()), f(model.n_dofs()), g(model.n_dofs());
  for (int i = 0; i < model.n_dofs(); ++i)
    u[i] = 1e-5 * std::sin(12.9898 * i);
  model.internal_forces(u.data(), f.data());
  double fx = 0, fy = 0, moment = 0, scale = 0;
  for (int n = 0; n < m.n_points(); ++n) {
    fx += f[2 * n], fy += f[2 * n + 1];
    moment += m.points[n].x * f[2 * n + 1] - m.points[n].y * f[2 * n];
    scale += std::abs(f[2 * n]) + std::abs(f[2 * n + 1]);
  }
  EXPECT_LT(std::abs(fx), 1e-12 * scale);
  EXPECT_LT(std::abs(fy), 1e-12 * scale);
  EXPECT_LT(std::abs(moment), 1e-12 * scale * 0.2);

  for (ForceKernel k : {ForceKernel::springs, ForceKernel::cst}) {
    const SpringModel other(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
                            k);
    other.internal_forces(u.data(), g.data());
    for (int i = 0; i < model.n_dofs(); ++i)
      ASSERT_NEAR(f[i], g[i], 1e-11 * scale / m.n_points()) << name_of(k) << " dof " << i;
  }
  EXPECT_THROW(SpringModel(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::paper},
                           ForceKernel::cst),
               std::invalid_argument);
}

// A packed (D4) 0.1 x 0.2 m plate of h = 2 mm, above kParallelThreshold, and a displacement of
// every sign at each dof.
struct PackedPlate {
  mesh::Mesh mesh;
  std::vector<double> u;
};
PackedPlate packed_plate() {
  mesh::ParticleOptions opt;
  opt.distribution = mesh::Distribution::packed;
  opt.spacing = 0.002;
  PackedPlate p{mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt), {}};
  p.u.resize(2 * p.mesh.n_points());
  for (size_t i = 0; i < p.u.size(); ++i)
    p.u[i] = 1e-5 * std::sin(12.9898 * i);
  return p;
}

// Requirement: one and two threads shall give the same internal forces bit for bit (the
// conflict-free colour schedule fixes the order of the sums at each particle).
TEST(Static, ThreadCountDoesNotChangeTheBits) {
  const PackedPlate plate = packed_plate();
  const mesh::Mesh& m = plate.mesh;
  const std::vector<double>& u = plate.u;
  std::vector<double> by_schedule[2];
  for (const ForceSchedule schedule : {ForceSchedule::colours, ForceSchedule::gather}) {
    const SpringModel model(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
                            ForceKernel::automatic, schedule);
    ASSERT_GE(model.n_triangles(), kParallelThreshold); // really runs on two threads
    ASSERT_EQ(model.schedule(), schedule);
    std::vector<double> f(model.n_dofs(), 7.0), g(model.n_dofs(), -3.0); // overwritten
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    model.internal_forces(u.data(), g.data());
    omp_set_num_threads(2);
    model.internal_forces(u.data(), f.data());
    omp_set_num_threads(threads);
    for (int i = 0; i < model.n_dofs(); ++i)
      ASSERT_EQ(f[i], g[i]) << "dof " << i;
    if (schedule == ForceSchedule::colours) {
      EXPECT_GT(model.n_colors(), 1);
    }
    by_schedule[schedule == ForceSchedule::gather] = f;
  }
  // The two schedules add the same terms in another order: equal to round-off, and to K u.
  const SpringModel model(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact});
  const Eigen::VectorXd ku =
      model.assemble_stiffness() * Eigen::Map<const Eigen::VectorXd>(u.data(), u.size());
  const double scale = ku.cwiseAbs().maxCoeff();
  for (int i = 0; i < model.n_dofs(); ++i) {
    EXPECT_NEAR(by_schedule[0][i], by_schedule[1][i], 1e-13 * scale) << "dof " << i;
    EXPECT_NEAR(by_schedule[1][i], ku[i], 1e-12 * scale) << "dof " << i;
  }
}

// The bits of a double (ASSERT_EQ on doubles takes -0.0 for +0.0).
std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// The cst kernel of the exact calibration on m on the gather and on the scatter schedule.
struct GatherAndScatter {
  explicit GatherAndScatter(const mesh::Mesh& m)
      : gather(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
               ForceKernel::cst, ForceSchedule::gather),
        scatter(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
                ForceKernel::cst, ForceSchedule::scatter) {}
  const SpringModel gather;
  const SpringModel scatter;
};

// Requirement: the scatter schedule shall give the gather's forces bit for bit on 1, 2 and 3
// threads (its seam particles summed in the gather's order), overwriting whatever f held.
TEST(Static, ScatterEqualsGatherBitForBit) {
  const PackedPlate plate = packed_plate();
  const mesh::Mesh& m = plate.mesh;
  const std::vector<double>& u = plate.u;
  const GatherAndScatter models(m);
  const SpringModel& gather = models.gather;
  const SpringModel& scatter = models.scatter;
  ASSERT_GE(scatter.n_triangles(), kParallelThreshold); // really runs on the threads asked for
  ASSERT_EQ(scatter.schedule(), ForceSchedule::scatter);
  EXPECT_FALSE(scatter.has_corner_forces()); // the integrator's unfused step
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  std::vector<double> f_gather(gather.n_dofs());
  gather.internal_forces(u.data(), f_gather.data());
  std::vector<double> f(scatter.n_dofs(), std::numeric_limits<double>::quiet_NaN());
  for (const int n_threads : {1, 2, 3, 2, 1}) { // a team size again: its cached plan
    omp_set_num_threads(n_threads);
    scatter.internal_forces(u.data(), f.data()); // over the last call's f, NaN at first
    for (int i = 0; i < scatter.n_dofs(); ++i)
      ASSERT_EQ(bits(f[i]), bits(f_gather[i])) << "dof " << i << " threads " << n_threads;
    std::fill(f.begin(), f.end(), -1.0); // stale values the next call must overwrite
  }
  omp_set_num_threads(threads);
}

// Requirement: the scatter schedule shall zero a block's first particles before it where they are
// consecutive indices (particles in the order of first use: every block on one thread) and mask
// its first corners where they are not (the seam's blocks on two threads; the particles along
// their own curve), with the gather's bits either way, whatever f held before.
TEST(Static, ScatterZeroedAndMaskedBlocksGiveTheGathersBits) {
  const int threads = omp_get_max_threads();
  for (const mesh::Renumbering numbering :
       {mesh::Renumbering::hilbert, mesh::Renumbering::hilbert_points}) {
    mesh::ParticleOptions opt;
    opt.distribution = mesh::Distribution::packed;
    opt.spacing = 0.002;
    opt.renumbering = numbering;
    const mesh::Mesh m = mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt);
    std::vector<double> u(2 * m.n_points());
    for (size_t i = 0; i < u.size(); ++i)
      u[i] = 1e-5 * std::sin(12.9898 * i);
    const GatherAndScatter models(m);
    const int n_blocks =
        (models.scatter.n_triangles() + SpringModel::kBlock - 1) / SpringModel::kBlock;
    ASSERT_GE(n_blocks, 20);
    omp_set_num_threads(1);
    std::vector<double> f_gather(models.gather.n_dofs());
    models.gather.internal_forces(u.data(), f_gather.data());
    for (const int n_threads : {1, 2}) {
      const int n_masked = models.scatter.n_masked_scatter_blocks(n_threads);
      if (numbering == mesh::Renumbering::hilbert && n_threads == 1) {
        EXPECT_EQ(n_masked, 0);
      } else if (numbering == mesh::Renumbering::hilbert) {
        EXPECT_GT(n_masked, 0);            // the blocks next to the seam
        EXPECT_LT(n_masked, n_blocks / 2); // and only those
      } else {
        EXPECT_GT(n_masked, n_blocks / 2);
      }
      omp_set_num_threads(n_threads);
      std::vector<double> f(models.scatter.n_dofs(), std::numeric_limits<double>::quiet_NaN());
      models.scatter.internal_forces(u.data(), f.data());
      for (int i = 0; i < models.scatter.n_dofs(); ++i)
        ASSERT_EQ(bits(f[i]), bits(f_gather[i]))
            << "dof " << i << " threads " << n_threads << " masked blocks " << n_masked;
    }
  }
  omp_set_num_threads(threads);
}

// Requirement: the cst kernel, which evaluates triangles two at a time (cst_kernel.h), shall give
// the forces of the one-triangle evaluation summed in increasing triangle order from 0.0 (the
// gather's sums) bit for bit, on an odd number of triangles (the last one alone), for the gather
// and the scatter schedule on 1 and 2 threads: the lanes are wired to the right triangles.
TEST(Static, CstPairsGiveTheOneTriangleSums) {
  PackedPlate plate = packed_plate();
  mesh::Mesh& m = plate.mesh;
  if (m.n_triangles() % 2 == 0) m.triangles.pop_back();
  const std::vector<double>& u = plate.u;
  const GatherAndScatter models(m);
  const SpringModel& gather = models.gather;
  const SpringModel& scatter = models.scatter;
  ASSERT_EQ(gather.n_triangles() % 2, 1);
  ASSERT_GE(gather.n_triangles(), kParallelThreshold);
  const Elasticity& d = gather.elasticity();
  std::vector<double> expected(gather.n_dofs(), 0.0);
  for (int t = 0; t < gather.n_triangles(); ++t) {
    const std::array<double, 7> gt = gather.cst_gradient(t);
    ASSERT_NE(gt[6], 0.0); // t A: the cst kernel's numbers
    double g[7], ux[3], uy[3];
    std::copy(gt.begin(), gt.end(), g);
    const std::array<int, 3>& tri = gather.triangle(t);
    for (int c = 0; c < 3; ++c)
      ux[c] = u[2 * tri[c]], uy[c] = u[2 * tri[c] + 1];
    const cst::TriangleResult<double> r = cst::triangle_forces(g, ux, uy, d.d11, d.d12, d.d33);
    for (int c = 0; c < 3; ++c)
      expected[2 * tri[c]] += r.fx[c], expected[2 * tri[c] + 1] += r.fy[c];
  }
  const int threads = omp_get_max_threads();
  for (const SpringModel* model : {&gather, &scatter})
    for (const int n_threads : {1, 2}) {
      omp_set_num_threads(n_threads);
      std::vector<double> f(model->n_dofs(), -1.0);
      model->internal_forces(u.data(), f.data());
      for (int i = 0; i < model->n_dofs(); ++i)
        ASSERT_EQ(bits(f[i]), bits(expected[i]))
            << "dof " << i << " schedule " << static_cast<int>(model->schedule()) << " threads "
            << n_threads;
    }
  omp_set_num_threads(threads);
}

// Requirement: the hooked corner pass of the failure model shall give, around deactivated
// triangles, each active triangle's one-triangle forces and stress and each deactivated one's
// hook forces, bit for bit, on 1 and 2 threads: the runs of active triangles between them start
// at odd triangles as well as even ones (the kernel's pairs start at an even triangle; the
// gradients are stored by pairs).
TEST(Static, HookedPassGivesTheOneTriangleForcesAroundDeactivatedTriangles) {
  const PackedPlate plate = packed_plate();
  const std::vector<double>& u = plate.u;
  SpringModel model(plate.mesh, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
                    ForceKernel::cst, ForceSchedule::gather);
  const Elasticity d = model.elasticity();
  const int n_tri = model.n_triangles();
  ASSERT_GT(n_tri, 2 * SpringModel::kBlock);
  // The one-triangle evaluations, before any triangle's numbers are zeroed by deactivation.
  std::vector<cst::TriangleResult<double>> one(n_tri);
  for (int t = 0; t < n_tri; ++t) {
    const std::array<double, 7> gt = model.cst_gradient(t);
    double g[7], ux[3], uy[3];
    std::copy(gt.begin(), gt.end(), g);
    for (int c = 0; c < 3; ++c)
      ux[c] = u[2 * model.triangle(t)[c]], uy[c] = u[2 * model.triangle(t)[c] + 1];
    one[t] = cst::triangle_forces(g, ux, uy, d.d11, d.d12, d.d33);
  }
  const std::vector<int> off = {0, 5, 6, 9, SpringModel::kBlock + 1, SpringModel::kBlock + 2};
  for (int t : off)
    model.deactivate_triangle(t);
  struct Hook : SpringModel::TriangleHook {
    void triangle_forces(int t, const double*, double fe[6]) const override {
      for (int k = 0; k < 6; ++k)
        fe[k] = 1e-3 * (t + 1) * (k + 1);
    }
  } hook;
  std::vector<double> expected(model.n_dofs(), 0.0); // the gather's sums: increasing t from 0.0
  for (int t = 0; t < n_tri; ++t) {
    const bool is_off = std::find(off.begin(), off.end(), t) != off.end();
    double fe[6];
    hook.triangle_forces(t, u.data(), fe);
    for (int c = 0; c < 3; ++c) {
      const int p = model.triangle(t)[c];
      expected[2 * p] += is_off ? fe[2 * c] : one[t].fx[c];
      expected[2 * p + 1] += is_off ? fe[2 * c + 1] : one[t].fy[c];
    }
  }
  const int threads = omp_get_max_threads();
  for (const int n_threads : {1, 2}) {
    std::vector<double> stress(3 * static_cast<size_t>(n_tri), -1.0);
#pragma omp parallel num_threads(n_threads)
    model.corner_forces_team(u.data(), hook, stress.data());
    for (int t = 0; t < n_tri; ++t) {
      if (std::find(off.begin(), off.end(), t) != off.end()) continue;
      ASSERT_EQ(bits(stress[3 * t]), bits(one[t].sxx)) << "triangle " << t;
      ASSERT_EQ(bits(stress[3 * t + 1]), bits(one[t].syy)) << "triangle " << t;
      ASSERT_EQ(bits(stress[3 * t + 2]), bits(one[t].sxy)) << "triangle " << t;
    }
    const ForceOperator::CornerForces corners = model.corner_forces();
    for (int p = 0; p < plate.mesh.n_points(); ++p) {
      double fx = 0.0, fy = 0.0;
      gather_corner_forces(corners, p, fx, fy);
      ASSERT_EQ(bits(fx), bits(expected[2 * p])) << "particle " << p << " threads " << n_threads;
      ASSERT_EQ(bits(fy), bits(expected[2 * p + 1])) << "particle " << p;
    }
  }
  omp_set_num_threads(threads);
}

// Requirement: the gather's padded slots (kGatherSlots at least a particle, the unused +0.0) shall
// give each particle the sum of its corner forces from 0.0 in increasing triangle order, bit for
// bit, through the fixed-count loop of the fused update (gather_padded_corner_forces) as through
// the plain one, for particles of fewer corners than kGatherSlots (the rim of a fan: 2) and of
// more (its hub: 12, whose last four take the loop after the fixed count).
TEST(Static, PaddedGatherGivesEachParticlesSumOfCorners) {
  mesh::Mesh m;
  constexpr int kSpokes = 12;
  m.points.push_back({0, 0});
  for (int k = 0; k < kSpokes; ++k)
    m.points.push_back({std::cos(2 * M_PI * k / kSpokes), std::sin(2 * M_PI * k / kSpokes)});
  for (int k = 0; k < kSpokes; ++k)
    m.triangles.push_back({0, 1 + k, 1 + (k + 1) % kSpokes});
  m.region.assign(kSpokes, 0);
  const SpringModel model(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact},
                          ForceKernel::cst, ForceSchedule::gather);
  std::vector<double> u(model.n_dofs());
  for (size_t i = 0; i < u.size(); ++i)
    u[i] = 1e-5 * std::sin(12.9898 * i + 1.0);
  model.corner_forces_team(u.data());
  const ForceOperator::CornerForces corners = model.corner_forces();
  ASSERT_TRUE(corners.padded);
  ASSERT_EQ(corners.node_begin[1] - corners.node_begin[0], kSpokes); // the hub: its 12 corners
  ASSERT_GT(kSpokes, kGatherSlots);
  std::vector<double> expected(model.n_dofs(), 0.0);
  const Elasticity& d = model.elasticity();
  for (int t = 0; t < model.n_triangles(); ++t) {
    const std::array<double, 7> gt = model.cst_gradient(t);
    double g[7], ux[3], uy[3];
    std::copy(gt.begin(), gt.end(), g);
    for (int c = 0; c < 3; ++c)
      ux[c] = u[2 * model.triangle(t)[c]], uy[c] = u[2 * model.triangle(t)[c] + 1];
    const cst::TriangleResult<double> r = cst::triangle_forces(g, ux, uy, d.d11, d.d12, d.d33);
    for (int c = 0; c < 3; ++c)
      expected[2 * model.triangle(t)[c]] += r.fx[c],
          expected[2 * model.triangle(t)[c] + 1] += r.fy[c];
  }
  for (int p = 0; p < m.n_points(); ++p) {
    EXPECT_GE(corners.node_begin[p + 1] - corners.node_begin[p], kGatherSlots);
    double fx = 0.0, fy = 0.0, px = 0.0, py = 0.0;
    gather_corner_forces(corners, p, fx, fy);
    gather_padded_corner_forces(corners, p, px, py);
    ASSERT_EQ(bits(fx), bits(expected[2 * p])) << "particle " << p;
    ASSERT_EQ(bits(fy), bits(expected[2 * p + 1])) << "particle " << p;
    ASSERT_EQ(bits(px), bits(expected[2 * p])) << "particle " << p;
    ASSERT_EQ(bits(py), bits(expected[2 * p + 1])) << "particle " << p;
  }
}

// Requirement: the scatter schedule shall give +0.0 where the gather does, at a particle whose
// only corner force is -0.0 (the gather adds it to 0.0: a plain store would keep -0.0) and at a
// particle of no triangle. A -0.0 corner force arises in the cst kernel from a displacement of
// signed zeros (here u = (+0, -0, -0) in x and (-0, +0, -0) in y on the corners of triangle 0,
// which makes e_xx = e_yy = -0, g_xy = +0 and f_x = b_1 t_xx + c_1 t_xy = (-0) + (-0) at its
// corner 1, particle 1, of no other triangle); the element kernel starts each sum from +0.0 and
// cannot give one.
TEST(Static, ScatterGivesTheGathersSignOfZero) {
  mesh::Mesh m = unit_square();
  m.points.push_back({2, 2}); // particle 4: in no triangle
  const StiffnessSource exact{false, Calibration::exact};
  const SpringModel gather(m, model::Material{}, 1.0, exact, ForceKernel::cst,
                           ForceSchedule::gather);
  const SpringModel scatter(m, model::Material{}, 1.0, exact, ForceKernel::cst,
                            ForceSchedule::scatter);
  std::vector<double> u(gather.n_dofs(), 0.0);
  u[1] = -0.0, u[2] = -0.0, u[4] = -0.0, u[5] = -0.0; // ux = (+0, -0, -0), uy = (-0, +0, -0)
  gather.corner_forces_team(u.data());
  const ForceOperator::CornerForces corners = gather.corner_forces();
  ASSERT_EQ(gather.triangle(0)[1], 1); // particle 1, corner 1 of triangle 0, of no other triangle
  for (int t = 1; t < gather.n_triangles(); ++t)
    ASSERT_EQ(std::count(gather.triangle(t).begin(), gather.triangle(t).end(), 1), 0);
  const double corner_fx = corners.force[2 * corners.node_begin[1]]; // its first slot
  ASSERT_EQ(corner_fx, 0.0);
  ASSERT_TRUE(std::signbit(corner_fx)); // the case this test is about does arise
  std::vector<double> f_gather(gather.n_dofs()), f(scatter.n_dofs(), -7.0);
  gather.internal_forces(u.data(), f_gather.data());
  EXPECT_FALSE(std::signbit(f_gather[2])); // 0.0 + (-0.0) = +0.0
  scatter.internal_forces(u.data(), f.data());
  for (int i = 0; i < scatter.n_dofs(); ++i)
    ASSERT_EQ(bits(f[i]), bits(f_gather[i])) << "dof " << i;
}

// Requirement: the automatic schedule shall depend on the mesh size only (gather below
// kScatterThreshold triangles, scatter from it: the same bits, never a choice by thread count);
// the colour and the scatter schedule stay available when asked for, neither offering corner
// forces.
TEST(Static, AutomaticScheduleDependsOnTheMeshSizeOnly) {
  mesh::ParticleOptions opt;
  opt.distribution = mesh::Distribution::hex;
  opt.spacing = 0.01;
  const mesh::Mesh small = mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt);
  const SpringModel model(small, model::Material{}, 1.0,
                          StiffnessSource{false, Calibration::exact});
  EXPECT_EQ(model.schedule(), ForceSchedule::gather);
  EXPECT_TRUE(model.has_corner_forces());
  const SpringModel coloured(small, model::Material{}, 1.0,
                             StiffnessSource{false, Calibration::exact}, ForceKernel::automatic,
                             ForceSchedule::colours);
  EXPECT_FALSE(coloured.has_corner_forces());
  const SpringModel scattered(small, model::Material{}, 1.0,
                              StiffnessSource{false, Calibration::exact}, ForceKernel::automatic,
                              ForceSchedule::scatter);
  EXPECT_EQ(scattered.schedule(), ForceSchedule::scatter);
  EXPECT_FALSE(scattered.has_corner_forces());
  opt.spacing = 0.0008; // about 6e4 triangles: above kScatterThreshold
  const mesh::Mesh large = mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt);
  const SpringModel big(large, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact});
  ASSERT_GE(big.n_triangles(), kScatterThreshold);
  EXPECT_EQ(big.schedule(), ForceSchedule::scatter);
  EXPECT_FALSE(big.has_corner_forces());
}

// Requirement: where a calibration makes the stiffness indefinite the static solver shall say so
// and still solve (sparse LU), with a small residual. A flat obtuse triangle (angle 169 degrees)
// with Eq. 16 springs, one node fixed and one roller, has an indefinite reduced stiffness
// (eigenvalue -2.4e9 N/m, measured). On the five distributions Eq. 16 makes single elements
// indefinite but the assembled stiffness stayed positive definite.
TEST(Static, IndefiniteStiffnessIsReportedAndSolved) {
  mesh::Mesh m;
  m.points = {{0, 0}, {2, 0}, {1, 0.1}};
  m.triangles = {{0, 1, 2}};
  m.region = {0};
  const SpringModel model(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::paper});
  EXPECT_EQ(model.n_indefinite_triangles(), 1);
  const model::Constraints c{{0, 1, 3}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  std::vector<double> f(6, 0.0);
  f[4] = 1e3, f[5] = -2e3;
  const StaticResult r = solve_static(model, c, f);
  EXPECT_FALSE(r.positive_definite);
  EXPECT_NE(r.factorization.find("not positive definite"), std::string::npos);
  EXPECT_LT(r.relative_residual, 1e-12);
  // The exact calibration on the same triangle is positive definite.
  const SpringModel exact(m, model::Material{}, 1.0, StiffnessSource{false, Calibration::exact});
  EXPECT_TRUE(solve_static(exact, c, f).positive_definite);
}

} // namespace
} // namespace psm::solver

namespace psm::solver {
namespace {

// Requirement: with region materials each triangle shall carry its own region's CST stiffness,
// the cst kernel (E folded into t A) shall equal the element kernel, and a second Poisson's ratio
// shall make auto choose the element kernel and cst be refused. Checked on a packed block whose
// right half is 1000x stiffer.
TEST(Static, RegionMaterialsGiveEachTriangleItsOwnStiffness) {
  mesh::ParticleOptions opt;
  opt.distribution = mesh::Distribution::packed;
  opt.spacing = 0.01;
  mesh::Mesh m = mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    m.region[t] = m.points[m.triangles[t][0]].x > 0.05 ? 1 : 0;
  model::Material soft, stiff;
  stiff.youngs_modulus = 1000 * soft.youngs_modulus;
  stiff.density = 3 * soft.density;
  const SpringModel cst(m, {soft, stiff}, 1.0, StiffnessSource{false, Calibration::exact},
                        ForceKernel::automatic);
  EXPECT_EQ(cst.kernel(), ForceKernel::cst);
  const SpringModel element(m, {soft, stiff}, 1.0, StiffnessSource{false, Calibration::exact},
                            ForceKernel::element);
  mesh::Mesh one_region = m;
  one_region.region.assign(m.triangles.size(), 0);
  const SpringModel one(one_region, soft, 1.0, StiffnessSource{false, Calibration::exact});
  double mass = 0.0, mass_expected = 0.0;
  for (int t = 0; t < element.n_triangles(); ++t) {
    const double factor = m.region[t] == 1 ? 1000.0 : 1.0;
    const Matrix6 diff = element.element_stiffness(t) - factor * one.element_stiffness(t);
    EXPECT_LT(diff.norm(), 1e-12 * factor * one.element_stiffness(t).norm()) << "triangle " << t;
    const auto& tri = m.triangles[t];
    const mesh::Point &p = m.points[tri[0]], &q = m.points[tri[1]], &r = m.points[tri[2]];
    mass_expected += (m.region[t] == 1 ? 3.0 : 1.0) * soft.density * 0.5 *
                     std::abs((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y));
  }
  for (int i = 0; i < element.n_dofs(); i += 2)
    mass += element.lumped_mass()[i];
  EXPECT_NEAR(mass, mass_expected, 1e-12 * mass_expected); // Eq. 7 with rho per region
  std::vector<double> u(cst.n_dofs()), f_cst(cst.n_dofs()), f_element(cst.n_dofs());
  for (int i = 0; i < cst.n_dofs(); ++i)
    u[i] = 1e-6 * std::cos(3.7 * i);
  cst.internal_forces(u.data(), f_cst.data());
  element.internal_forces(u.data(), f_element.data());
  double scale = 0.0;
  for (double v : f_element)
    scale = std::max(scale, std::abs(v));
  for (int i = 0; i < cst.n_dofs(); ++i)
    EXPECT_NEAR(f_cst[i], f_element[i], 1e-11 * scale);

  model::Material other_nu = stiff;
  other_nu.poissons_ratio = 0.3;
  const SpringModel mixed(m, {soft, other_nu}, 1.0, StiffnessSource{false, Calibration::exact},
                          ForceKernel::automatic);
  EXPECT_EQ(mixed.kernel(), ForceKernel::element);
  EXPECT_THROW(SpringModel(m, {soft, other_nu}, 1.0, StiffnessSource{false, Calibration::exact},
                           ForceKernel::cst),
               std::invalid_argument);
  m.region[0] = 2; // a region without a material
  EXPECT_THROW(SpringModel(m, {soft, stiff}, 1.0, StiffnessSource{false, Calibration::exact}),
               std::invalid_argument);
}

} // namespace
} // namespace psm::solver

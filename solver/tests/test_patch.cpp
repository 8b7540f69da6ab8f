// Patch test: a uniform strain imposed on the boundary of each distribution is reproduced inside
// to round-off with the exact calibration (and, measured for contrast, not with Eq. 16).
#include "common/mesh/distributions.h"
#include "solver/integrators/static_solver.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace psm::solver {
namespace {

struct PatchResult {
  double max_error; ///< max |u - eps x| over interior particles / max |eps x|
  int n_interior;
};

PatchResult patch_test(mesh::Distribution dist, Calibration cal) {
  mesh::ParticleOptions opt;
  opt.distribution = dist;
  opt.spacing = 0.01;
  opt.seed = 3;
  const mesh::Mesh m = mesh::generate(mesh::Domain::rectangle(0, 0, 0.1, 0.2), opt);
  model::Material mat; // rock-38, plane strain
  const SpringModel model(m, mat, 1.0, StiffnessSource{false, cal});
  // u = eps x with exx = 1e-4, eyy = -3e-5, gxy = 5e-5 (and a rotation, which must cost nothing).
  const auto exact = [](const mesh::Point& p) {
    return std::array<double, 2>{1e-4 * p.x + 2.5e-5 * p.y - 1e-5 * p.y,
                                 -3e-5 * p.y + 2.5e-5 * p.x + 1e-5 * p.x};
  };
  std::set<int> boundary;
  for (const mesh::BoundaryEdge& e : mesh::boundary_edges(m))
    boundary.insert({e.a, e.b});
  model::Constraints c;
  for (int n : boundary) {
    const std::array<double, 2> u = exact(m.points[n]);
    c.dofs.push_back(2 * n), c.values.push_back(u[0]);
    c.dofs.push_back(2 * n + 1), c.values.push_back(u[1]);
  }
  const StaticResult r = solve_static(model, c, std::vector<double>(model.n_dofs(), 0.0));
  double max_err = 0.0, max_u = 0.0;
  for (int n = 0; n < m.n_points(); ++n) {
    const std::array<double, 2> u = exact(m.points[n]);
    max_u = std::max({max_u, std::abs(u[0]), std::abs(u[1])});
    if (boundary.count(n)) continue;
    max_err = std::max({max_err, std::abs(r.u[2 * n] - u[0]), std::abs(r.u[2 * n + 1] - u[1])});
  }
  return {max_err / max_u, m.n_points() - static_cast<int>(boundary.size())};
}

// Requirement: the exact calibration shall pass the patch test to round-off (1e-10) on every
// particle distribution.
TEST(PatchTest, ExactCalibrationReproducesUniformStrainOnAllDistributions) {
  for (const mesh::DistributionInfo& d : mesh::distribution_registry()) {
    const PatchResult r = patch_test(d.id, Calibration::exact);
    EXPECT_GT(r.n_interior, 50) << d.name;
    EXPECT_LT(r.max_error, 1e-10) << d.name;
  }
}

// Eq. 16 is not a consistent discretisation off the equilateral triangle: it fails the patch
// test on the jittered lattice. On the alternating-diagonal grid its errors cancel between the
// mirrored right triangles and the patch test passes (measured), though E2 and nu2 are still
// off there (Table 1): passing the patch test is not the same as the right stiffness.
TEST(PatchTest, PaperCalibrationFailsOnIrregularMeshes) {
  EXPECT_LT(patch_test(mesh::Distribution::grid, Calibration::paper).max_error, 1e-10);
  EXPECT_GT(patch_test(mesh::Distribution::packed, Calibration::paper).max_error, 1e-3);
  EXPECT_GT(patch_test(mesh::Distribution::jitter, Calibration::paper).max_error, 1e-3);
}

} // namespace
} // namespace psm::solver

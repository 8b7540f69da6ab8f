// paper-fit8: the paper's eight coefficients per triangle (kn_1..3, ks_1..3, one K_p, one K_s),
// fitted to the CST (docs/spring-model.md, "paper-fit8"): the rotation, bulk and coupling equations
// are satisfied exactly (in the least-squares sense should they be inconsistent), the remaining
// strain-energy equations are minimised. An entry-wise fit of K is avoided: it can be indefinite.
#include "solver/model/calibration.h"

#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace psm::solver {

namespace {

/// Corner displacements of the linear modes about the centroid: rotation and unit strains
/// (exx, eyy, engineering gxy), scaled by 1/L so that all equations are of one size.
std::array<Vector6, 4> linear_modes(const Corners& x, double length) {
  const double xc = (x[0].x + x[1].x + x[2].x) / 3.0, yc = (x[0].y + x[1].y + x[2].y) / 3.0;
  std::array<Vector6, 4> m;
  for (Vector6& v : m)
    v.setZero();
  for (int i = 0; i < 3; ++i) {
    const double dx = (x[i].x - xc) / length, dy = (x[i].y - yc) / length;
    m[0][2 * i] = -dy, m[0][2 * i + 1] = dx;            // rotation
    m[1][2 * i] = dx;                                   // exx = 1
    m[2][2 * i + 1] = dy;                               // eyy = 1
    m[3][2 * i] = 0.5 * dy, m[3][2 * i + 1] = 0.5 * dx; // gxy = 1, no rotation
  }
  return m;
}

} // namespace

TriangleSprings calibrate_paper_fit8(const Corners& x, const Elasticity& d, double t) {
  const double area = triangle_area(x);
  const double length = std::sqrt(area);
  const std::array<Vector6, 4> m = linear_modes(x, length);
  const Vector6 bulk = m[1] + m[2];

  TriangleSprings geometry;
  for (int i = 0; i < 3; ++i)
    geometry.pair[i] = pair_geometry(x, i);

  // Column k: the equations' values for unit coefficient k (kn_0..2, ks_0..2, Kp, Ks).
  Eigen::Matrix<double, 6, 8> c; // constraints: (r,r) (r,e1) (r,e2) (r,e3) bulk coupling
  Eigen::Matrix<double, 5, 8> a; // objective: (e1,e1) (e2,e2) (e3,e3) (e1,e3) (e2,e3)
  for (int k = 0; k < 8; ++k) {
    TriangleSprings unit = geometry;
    for (int i = 0; i < 3; ++i) {
      SpringPair& p = unit.pair[i];
      p.kn = (k == i) ? 1.0 : 0.0;
      p.ks = (k == 3 + i) ? 1.0 : 0.0;
      p.kp = (k == 6) ? 1.0 : 0.0;
      p.ksh = (k == 7) ? 1.0 : 0.0;
    }
    const Matrix6 kk = stiffness(unit);
    const auto g = [&](const Vector6& p, const Vector6& q) { return p.dot(kk * q); };
    c.col(k) << g(m[0], m[0]), g(m[0], m[1]), g(m[0], m[2]), g(m[0], m[3]), g(bulk, bulk),
        g(m[1], m[2]);
    a.col(k) << g(m[1], m[1]), g(m[2], m[2]), g(m[3], m[3]), g(m[1], m[3]), g(m[2], m[3]);
  }
  // CST targets: t A D_pq per unit strain (modes scaled by 1/L, so by 1/L^2 = 1/A: t D_pq).
  const double scale = 1.0 / (t * d.d11);
  Eigen::Matrix<double, 6, 1> cd;
  cd << 0.0, 0.0, 0.0, 0.0, t * (2.0 * d.d11 + 2.0 * d.d12), t * d.d12;
  Eigen::Matrix<double, 5, 1> ad;
  ad << t * d.d11, t * d.d11, t * d.d33, 0.0, 0.0;
  const Eigen::Matrix<double, 6, 8> cs = c * scale;
  const Eigen::Matrix<double, 5, 8> as = a * scale;
  const Eigen::Matrix<double, 6, 1> cds = cd * scale;
  const Eigen::Matrix<double, 5, 1> ads = ad * scale;

  // Null-space method: coefficients = particular + N z.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(cs, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-12);
  const Eigen::VectorXd particular = svd.solve(cds);
  const int rank = static_cast<int>(svd.rank());
  Eigen::VectorXd coeff = particular;
  if (rank < 8) {
    const Eigen::MatrixXd null_space = svd.matrixV().rightCols(8 - rank);
    const Eigen::MatrixXd an = as * null_space;
    const Eigen::VectorXd rhs = ads - as * particular;
    const Eigen::VectorXd z = an.completeOrthogonalDecomposition().solve(rhs);
    coeff += null_space * z;
  }

  TriangleSprings ts = geometry;
  for (int i = 0; i < 3; ++i) {
    ts.pair[i].kn = coeff[i];
    ts.pair[i].ks = coeff[3 + i];
    ts.pair[i].kp = coeff[6];
    ts.pair[i].ksh = coeff[7];
  }
  return ts;
}

} // namespace psm::solver

#include "solver/model/triangle_springs.h"

#include "solver/model/elasticity.h"

#include <cmath>

namespace psm::solver {

SpringPair pair_geometry(const Corners& x, int i) {
  const mesh::Point& a = x[i];
  const mesh::Point& b = x[(i + 1) % 3];
  const mesh::Point& c = x[(i + 2) % 3];
  const double abx = b.x - a.x, aby = b.y - a.y;
  const double d2 = abx * abx + aby * aby;
  const double d = std::sqrt(d2);
  SpringPair p;
  p.s = ((c.x - a.x) * abx + (c.y - a.y) * aby) / d2;
  p.ex = abx / d;
  p.ey = aby / d;
  const double fx = a.x + p.s * abx, fy = a.y + p.s * aby; // altitude foot x_f
  const double hx = c.x - fx, hy = c.y - fy;
  const double h = std::sqrt(hx * hx + hy * hy);
  p.nx = hx / h;
  p.ny = hy / h;
  return p;
}

MeasureMap measure_map(const SpringPair& p, int i) {
  const int a = i, b = (i + 1) % 3, c = (i + 2) % 3;
  MeasureMap m = MeasureMap::Zero();
  // dn = (u_b - u_a).e, ds = (u_b - u_a).n
  m(0, 2 * b) = p.ex, m(0, 2 * b + 1) = p.ey, m(0, 2 * a) = -p.ex, m(0, 2 * a + 1) = -p.ey;
  m(1, 2 * b) = p.nx, m(1, 2 * b + 1) = p.ny, m(1, 2 * a) = -p.nx, m(1, 2 * a + 1) = -p.ny;
  // an = (u_c - (1-s) u_a - s u_b).n, as = (...).e
  const double wa = -(1.0 - p.s), wb = -p.s;
  m(2, 2 * c) = p.nx, m(2, 2 * c + 1) = p.ny;
  m(2, 2 * a) = wa * p.nx, m(2, 2 * a + 1) = wa * p.ny;
  m(2, 2 * b) = wb * p.nx, m(2, 2 * b + 1) = wb * p.ny;
  m(3, 2 * c) = p.ex, m(3, 2 * c + 1) = p.ey;
  m(3, 2 * a) = wa * p.ex, m(3, 2 * a + 1) = wa * p.ey;
  m(3, 2 * b) = wb * p.ex, m(3, 2 * b + 1) = wb * p.ey;
  return m;
}

namespace {
Eigen::Matrix4d pair_coefficients(const SpringPair& p) {
  Eigen::Matrix4d k = Eigen::Matrix4d::Zero(); // measures (dn, ds, an, as)
  k(0, 0) = p.kn;
  k(1, 1) = p.ks;
  k(0, 2) = k(2, 0) = p.kp;  // 2 Kp an dn
  k(1, 3) = k(3, 1) = p.ksh; // 2 Ks as ds
  return k;
}
} // namespace

double strain_energy(const TriangleSprings& t, const Eigen::Ref<const Vector6>& u) {
  double pi = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector4d m = measure_map(t.pair[i], i) * u;
    pi += 0.5 * m.dot(pair_coefficients(t.pair[i]) * m);
  }
  return pi;
}

Vector6 energy_gradient(const TriangleSprings& t, const Eigen::Ref<const Vector6>& u) {
  Vector6 g = Vector6::Zero();
  for (int i = 0; i < 3; ++i) {
    const SpringPair& p = t.pair[i];
    const int a = i, b = (i + 1) % 3, c = (i + 2) % 3;
    const double dux = u[2 * b] - u[2 * a], duy = u[2 * b + 1] - u[2 * a + 1];
    const double wx = u[2 * c] - ((1.0 - p.s) * u[2 * a] + p.s * u[2 * b]);
    const double wy = u[2 * c + 1] - ((1.0 - p.s) * u[2 * a + 1] + p.s * u[2 * b + 1]);
    const double dn = dux * p.ex + duy * p.ey, ds = dux * p.nx + duy * p.ny;
    const double an = wx * p.nx + wy * p.ny, as = wx * p.ex + wy * p.ey;
    const double fe = p.kn * dn + p.kp * an, fn = p.ks * ds + p.ksh * as;
    const double gex = fe * p.ex + fn * p.nx, gey = fe * p.ey + fn * p.ny; // G_edge
    const double gax = p.kp * dn * p.nx + p.ksh * ds * p.ex;               // G_alt
    const double gay = p.kp * dn * p.ny + p.ksh * ds * p.ey;
    g[2 * b] += gex - p.s * gax, g[2 * b + 1] += gey - p.s * gay;
    g[2 * a] += -gex - (1.0 - p.s) * gax, g[2 * a + 1] += -gey - (1.0 - p.s) * gay;
    g[2 * c] += gax, g[2 * c + 1] += gay;
  }
  return g;
}

Matrix6 stiffness(const TriangleSprings& t) {
  Matrix6 k = Matrix6::Zero();
  for (int i = 0; i < 3; ++i) {
    const MeasureMap b = measure_map(t.pair[i], i);
    k.noalias() += b.transpose() * pair_coefficients(t.pair[i]) * b;
  }
  return k;
}

double triangle_area(const Corners& x) {
  return 0.5 *
         std::abs((x[1].x - x[0].x) * (x[2].y - x[0].y) - (x[2].x - x[0].x) * (x[1].y - x[0].y));
}

Matrix6 cst_stiffness(const Corners& x, const Elasticity& d, double thickness) {
  const double two_a =
      (x[1].x - x[0].x) * (x[2].y - x[0].y) - (x[2].x - x[0].x) * (x[1].y - x[0].y);
  Eigen::Matrix<double, 3, 6> b = Eigen::Matrix<double, 3, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    const mesh::Point& p = x[(i + 1) % 3];
    const mesh::Point& q = x[(i + 2) % 3];
    const double bi = (p.y - q.y) / two_a; // dN_i/dx
    const double ci = (q.x - p.x) / two_a; // dN_i/dy
    b(0, 2 * i) = bi;
    b(1, 2 * i + 1) = ci;
    b(2, 2 * i) = ci;
    b(2, 2 * i + 1) = bi;
  }
  Eigen::Matrix3d dm;
  dm << d.d11, d.d12, 0.0, d.d12, d.d11, 0.0, 0.0, 0.0, d.d33;
  return thickness * 0.5 * std::abs(two_a) * b.transpose() * dm * b;
}

} // namespace psm::solver

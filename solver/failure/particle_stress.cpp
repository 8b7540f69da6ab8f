#include "solver/failure/particle_stress.h"

#include <array>
#include <cmath>
#include <stdexcept>

namespace psm::solver {

StressRecovery::StressRecovery(const EdgeTopology& topology, const BreakageState& state,
                               const CoulombPairs& pairs, const Elasticity& elasticity,
                               bool cst_exact, const FailureSettings& settings)
    : topology_(topology), state_(state), pairs_(pairs), elasticity_(elasticity),
      cst_exact_(cst_exact), settings_(settings) {}

void StressRecovery::triangle_strain(int t, const double* u, double& exx, double& eyy,
                                     double& gxy) const {
  const std::array<int, 3>& tri = topology_.triangle(t);
  const double* g = topology_.shape_gradients(t);
  const double ux0 = u[2 * tri[0]], uy0 = u[2 * tri[0] + 1];
  const double ux1 = u[2 * tri[1]], uy1 = u[2 * tri[1] + 1];
  const double ux2 = u[2 * tri[2]], uy2 = u[2 * tri[2] + 1];
  exx = g[0] * ux0 + g[1] * ux1 + g[2] * ux2;
  eyy = g[3] * uy0 + g[4] * uy1 + g[5] * uy2;
  gxy = g[3] * ux0 + g[4] * ux1 + g[5] * ux2 + g[0] * uy0 + g[1] * uy1 + g[2] * uy2;
}

void StressRecovery::particle_stresses(const double* u, std::vector<double>& s) const {
  if (settings_.particle_stress == model::ParticleStress::eq28) {
    particle_stresses_eq28(u, s);
    return;
  }
  std::vector<double> ts;
  triangle_stresses(u, ts);
  average_to_particles(ts, settings_.particle_stress == model::ParticleStress::intact_average, s);
}

void StressRecovery::triangle_stresses(const double* u, std::vector<double>& ts) const {
  ts.resize(3 * static_cast<size_t>(topology_.n_triangles()));
  for (int t = 0; t < topology_.n_triangles(); ++t)
    triangle_stress(t, u, ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
}

void StressRecovery::triangle_stress(int t, const double* u, double& sxx, double& syy,
                                     double& sxy) const {
  const std::array<int, 3>& tri = topology_.triangle(t);
  if (!state_.is_damaged(t) && cst_exact_) { // the exact calibration is the CST: sigma = D B u
    const Elasticity& d = elasticity_;
    double exx, eyy, gxy;
    triangle_strain(t, u, exx, eyy, gxy);
    sxx = d.d11 * exx + d.d12 * eyy, syy = d.d12 * exx + d.d11 * eyy, sxy = d.d33 * gxy;
    return;
  }
  // Otherwise the virial of the springs the triangle carries now (virial_stress).
  const Matrix6 k = state_.triangle_stiffness(t);
  Vector6 ue;
  for (int c = 0; c < 3; ++c)
    ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
  const Vector6 f = k * ue; // the product FailureModel::triangle_forces forms: the same bits
  virial_stress(t, u, f.data(), false, sxx, syy, sxy);
}

void StressRecovery::damaged_stress_after_forces(int t, const double* u, double& sxx, double& syy,
                                                 double& sxy) const {
  const bool advanced = settings_.pair_law == PairLaw::incremental;
  virial_stress(t, u, &damaged_forces_[6 * static_cast<size_t>(state_.damaged_index(t))], advanced,
                sxx, syy, sxy);
}

// sigma = (1/V) sum_c x_c (x) f_c with f = K u (for the CST this is D B u exactly), plus half the
// virial -d e (x) R of each closed broken pair on its edges (the whole of it on a boundary edge).
void StressRecovery::virial_stress(int t, const double* u, const double* f, bool advanced,
                                   double& sxx, double& syy, double& sxy) const {
  const std::array<int, 3>& tri = topology_.triangle(t);
  const std::vector<mesh::Point>& x0 = topology_.x0();
  double vxx = 0, vxy = 0, vyx = 0, vyy = 0;
  for (int c = 0; c < 3; ++c) {
    vxx += x0[tri[c]].x * f[2 * c], vxy += x0[tri[c]].x * f[2 * c + 1];
    vyx += x0[tri[c]].y * f[2 * c], vyy += x0[tri[c]].y * f[2 * c + 1];
  }
  if (state_.is_damaged(t))
    for (int i = 0; i < 3; ++i) {
      const int e = topology_.triangle_edges(t)[i];
      if (!state_.is_broken(e) || pairs_.of_edge(e) < 0) continue;
      const Edge& ed = topology_.edge(e);
      const int k = pairs_.of_edge(e);
      const CoulombForces c = advanced ? pairs_.advanced(k) : pairs_.forces(k, u);
      if (c.fn <= 0.0) continue; // open
      const double fn = c.fn, fs = c.fs;
      const double rx = fn * ed.ex + fs * ed.ey, ry = fn * ed.ey - fs * ed.ex; // on b
      const double share = (ed.tri[1] >= 0 ? 0.5 : 1.0) * ed.length;
      vxx -= share * ed.ex * rx, vxy -= share * ed.ex * ry;
      vyx -= share * ed.ey * rx, vyy -= share * ed.ey * ry;
    }
  const double v = topology_.thickness() * topology_.area(t);
  sxx = vxx / v, syy = vyy / v, sxy = 0.5 * (vxy + vyx) / v;
}

void StressRecovery::criterion_stresses(const double* u, std::vector<double>& ts,
                                        std::vector<double>& s) const {
  if (settings_.particle_stress == model::ParticleStress::eq28) {
    particle_stresses_eq28(u, s);
    return;
  }
  triangle_stresses(u, ts);
  if (settings_.particle_stress != model::ParticleStress::element)
    average_to_particles(ts, settings_.particle_stress == model::ParticleStress::intact_average, s);
}

void StressRecovery::average_to_particles(const std::vector<double>& ts, bool intact_only,
                                          std::vector<double>& s) const {
  const size_t n = topology_.x0().size();
  s.assign(3 * n, 0.0);
  std::vector<double> weight(n, 0.0);
  std::vector<char> has_intact(n, 0);
  if (intact_only)
    for (int t = 0; t < topology_.n_triangles(); ++t)
      if (!state_.is_damaged(t))
        for (int p : topology_.triangle(t))
          has_intact[p] = 1;
  for (int t = 0; t < topology_.n_triangles(); ++t) {
    const double sxx = ts[3 * t], syy = ts[3 * t + 1], sxy = ts[3 * t + 2];
    const double a = topology_.area(t);
    for (int p : topology_.triangle(t)) {
      if (intact_only && state_.is_damaged(t) && has_intact[p]) continue; // intact-average
      s[3 * p] += a * sxx, s[3 * p + 1] += a * syy, s[3 * p + 2] += a * sxy;
      weight[p] += a;
    }
  }
  for (size_t p = 0; p < n; ++p)
    if (weight[p] > 0.0)
      for (int k = 0; k < 3; ++k)
        s[3 * p + k] /= weight[p];
}

void StressRecovery::particle_stresses_eq28(const double* u, std::vector<double>& s) const {
  // Eq. 28, tension positive: sigma_ij = (1/V) sum_c (x_c - x_p)_i F_j, F the force of bond c on
  // p at its midpoint x_c. In triangle pair i the edge force on a is G_edge and on b -G_edge, and
  // x_c - x_a = (d/2) e = -(x_c - x_b): each endpoint gets (d/2) e (x) G_edge.
  const std::vector<mesh::Point>& x0 = topology_.x0();
  const size_t n = x0.size();
  std::vector<double> sxy_yx(4 * n, 0.0); // xx, xy, yx, yy before symmetrisation
  auto add = [&](int p, double lx, double ly, double fx, double fy) {
    sxy_yx[4 * p] += lx * fx, sxy_yx[4 * p + 1] += lx * fy;
    sxy_yx[4 * p + 2] += ly * fx, sxy_yx[4 * p + 3] += ly * fy;
  };
  for (int t = 0; t < topology_.n_triangles(); ++t) {
    const std::array<int, 3>& tri = topology_.triangle(t);
    const TriangleSprings sp = state_.current_springs(t);
    for (int i = 0; i < 3; ++i) {
      const SpringPair& p = sp.pair[i];
      const int a = tri[i], b = tri[(i + 1) % 3], c = tri[(i + 2) % 3];
      const double dux = u[2 * b] - u[2 * a], duy = u[2 * b + 1] - u[2 * a + 1];
      const double wx = u[2 * c] - ((1.0 - p.s) * u[2 * a] + p.s * u[2 * b]);
      const double wy = u[2 * c + 1] - ((1.0 - p.s) * u[2 * a + 1] + p.s * u[2 * b + 1]);
      const double dn = dux * p.ex + duy * p.ey, ds = dux * p.nx + duy * p.ny;
      const double an = wx * p.nx + wy * p.ny, as = wx * p.ex + wy * p.ey;
      const double fe = p.kn * dn + p.kp * an, ft = p.ks * ds + p.ksh * as;
      const double gx = fe * p.ex + ft * p.nx, gy = fe * p.ey + ft * p.ny; // G_edge
      const double half = 0.5 * std::hypot(x0[b].x - x0[a].x, x0[b].y - x0[a].y);
      add(a, half * p.ex, half * p.ey, gx, gy); // Eq. 28
      add(b, half * p.ex, half * p.ey, gx, gy); // Eq. 28
    }
  }
  for (int k = 0; k < pairs_.size(); ++k) { // broken pairs (Eq. 33)
    const Edge& e = topology_.edge(pairs_.view(k).edge);
    const CoulombForces c = pairs_.forces(k, u);
    if (c.fn <= 0.0) continue; // open
    const double fn = c.fn, fs = c.fs;
    const double rx = fn * e.ex + fs * e.ey, ry = fn * e.ey - fs * e.ex; // on b
    const double half = 0.5 * e.length;
    add(e.b, -half * e.ex, -half * e.ey, rx, ry); // Eq. 28
    add(e.a, half * e.ex, half * e.ey, -rx, -ry); // Eq. 28
  }
  s.assign(3 * n, 0.0);
  for (size_t p = 0; p < n; ++p) {
    const double v = topology_.volume(p);
    s[3 * p] = sxy_yx[4 * p] / v;
    s[3 * p + 1] = sxy_yx[4 * p + 3] / v;
    s[3 * p + 2] = 0.5 * (sxy_yx[4 * p + 1] + sxy_yx[4 * p + 2]) / v;
  }
}

} // namespace psm::solver

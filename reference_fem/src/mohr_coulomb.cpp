#include "reference_fem/src/mohr_coulomb.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace psm::reference_fem {
namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Solves the n x n system G x = r (n <= 3) by Gaussian elimination with partial pivoting.
/// Returns false when G is singular relative to its largest entry.
bool solve_small(int n, Mat3 g, Vec3 r, Vec3& x) {
  double scale = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      scale = std::max(scale, std::abs(g[i][j]));
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int i = col + 1; i < n; ++i)
      if (std::abs(g[i][col]) > std::abs(g[piv][col])) piv = i;
    if (!(std::abs(g[piv][col]) > 1e-10 * scale)) return false;
    std::swap(g[col], g[piv]);
    std::swap(r[col], r[piv]);
    for (int i = col + 1; i < n; ++i) {
      const double f = g[i][col] / g[col][col];
      for (int j = col; j < n; ++j)
        g[i][j] -= f * g[col][j];
      r[i] -= f * r[col];
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = r[i];
    for (int j = i + 1; j < n; ++j)
      s -= g[i][j] * x[j];
    x[i] = s / g[i][i];
  }
  return true;
}

/// All active sets of one, two and three of the nine surfaces, smallest first.
const std::vector<std::vector<int>>& active_sets() {
  static const std::vector<std::vector<int>> sets = [] {
    std::vector<std::vector<int>> s;
    for (int i = 0; i < 9; ++i)
      s.push_back({i});
    for (int i = 0; i < 9; ++i)
      for (int j = i + 1; j < 9; ++j)
        s.push_back({i, j});
    for (int i = 0; i < 9; ++i)
      for (int j = i + 1; j < 9; ++j)
        for (int k = j + 1; k < 9; ++k)
          s.push_back({i, j, k});
    return s;
  }();
  return sets;
}

// The Mohr-Coulomb planes (i, j): sigma_i is the major, sigma_j the minor principal stress.
constexpr std::array<std::array<int, 2>, 6> kPairs = {
    {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}}};

Region classify(const std::vector<int>& set) {
  int n_mc = 0, n_t = 0;
  for (int s : set)
    (s < 6 ? n_mc : n_t)++;
  if (n_t == 0) {
    if (n_mc == 1) return Region::face;
    if (n_mc == 2) {
      const auto& p = kPairs[set[0]];
      const auto& q = kPairs[set[1]];
      if (p[0] == q[0]) return Region::edge_compression; // same major: the two minors equal
      if (p[1] == q[1]) return Region::edge_extension;   // same minor: the two majors equal
      return Region::edge_compression;
    }
    return Region::apex;
  }
  if (n_mc == 0) return n_t == 1 ? Region::tension : n_t == 2 ? Region::tension_edge : Region::apex;
  return Region::tension_corner;
}

} // namespace

std::string to_string(Region r) {
  switch (r) {
  case Region::elastic:
    return "elastic";
  case Region::face:
    return "face";
  case Region::edge_compression:
    return "edge-compression";
  case Region::edge_extension:
    return "edge-extension";
  case Region::tension:
    return "tension";
  case Region::tension_edge:
    return "tension-edge";
  case Region::tension_corner:
    return "tension-corner";
  case Region::apex:
    return "apex";
  }
  return "?";
}

MohrCoulomb::MohrCoulomb(const MohrCoulombParameters& p) {
  const double e = p.youngs_modulus, nu = p.poissons_ratio;
  if (!(e > 0.0) || !(nu > -1.0 && nu < 0.5))
    throw std::invalid_argument("Mohr-Coulomb: needs E > 0 and -1 < nu < 0.5");
  if (!(p.cohesion > 0.0) || !(p.friction_angle >= 0.0 && p.friction_angle < 90.0) ||
      !(p.dilation_angle >= 0.0 && p.dilation_angle <= p.friction_angle) ||
      !(p.tensile_strength >= 0.0))
    throw std::invalid_argument(
        "Mohr-Coulomb: needs c > 0, 0 <= psi <= phi < 90 deg, sigma_t >= 0");
  lambda_ = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  mu_ = e / (2.0 * (1.0 + nu));
  const double deg = std::numbers::pi / 180.0;
  sin_phi_ = std::sin(p.friction_angle * deg);
  cos_phi_ = std::cos(p.friction_angle * deg);
  sin_psi_ = std::sin(p.dilation_angle * deg);
  c_ = p.cohesion;
  c0_ = p.cohesion;
  sigma_t0_ = p.tensile_strength;
  h_c_ = p.cohesion_softening;
  h_t_ = p.tensile_softening;
  if (!(h_c_ >= 0.0) || !(h_t_ >= 0.0))
    throw std::invalid_argument("Mohr-Coulomb: needs softening moduli >= 0");
  // The cut-off cannot lie beyond the Mohr-Coulomb apex c cot(phi): there it is inactive.
  sigma_t_ =
      sin_phi_ > 0.0 ? std::min(p.tensile_strength, c_ * cos_phi_ / sin_phi_) : p.tensile_strength;
  for (int s = 0; s < 6; ++s) {
    const auto [i, j] = kPairs[s];
    a_[s] = {0.0, 0.0, 0.0};
    b_[s] = {0.0, 0.0, 0.0};
    a_[s][i] = 1.0 + sin_phi_; // Eq. f = (s_i - s_j) + (s_i + s_j) sin(phi) - 2 c cos(phi)
    a_[s][j] = -1.0 + sin_phi_;
    b_[s][i] = 1.0 + sin_psi_; // flow potential: the same with the dilation angle
    b_[s][j] = -1.0 + sin_psi_;
    k_[s] = 2.0 * c_ * cos_phi_;
  }
  for (int i = 0; i < 3; ++i) {
    a_[6 + i] = {0.0, 0.0, 0.0};
    a_[6 + i][i] = 1.0; // Eq. f = s_i - sigma_t
    b_[6 + i] = a_[6 + i];
    k_[6 + i] = sigma_t_;
  }
}

MohrCoulomb::Strength MohrCoulomb::strength_at(double ks, double kt, bool floor_shear,
                                               bool floor_tension) const {
  Strength st;
  const double c_min = 1e-3 * c0_;
  double c = c0_ - h_c_ * ks; // Eq. c = c0 - H_c kappa_s
  st.soft_shear = h_c_ > 0.0 && !floor_shear && c > c_min;
  if (h_c_ > 0.0 && !st.soft_shear) c = c_min;
  double t = sigma_t0_ - h_t_ * kt; // Eq. sigma_t = sigma_t0 - H_t kappa_t
  st.soft_tension = h_t_ > 0.0 && !floor_tension && t > 0.0;
  if (h_t_ > 0.0 && !st.soft_tension) t = 0.0;
  if (sin_phi_ > 0.0 && t >= c * cos_phi_ / sin_phi_) { // the cut-off beyond the apex
    t = c * cos_phi_ / sin_phi_;
    st.soft_tension = false;
  }
  for (int s = 0; s < 6; ++s) {
    st.k[s] = 2.0 * c * cos_phi_;
    st.h[s] = st.soft_shear ? 2.0 * cos_phi_ * h_c_ : 0.0;
  }
  for (int i = 6; i < 9; ++i) {
    st.k[i] = t;
    st.h[i] = st.soft_tension ? h_t_ : 0.0;
  }
  return st;
}

std::array<double, 9> MohrCoulomb::yield_values(const Vec3& s, double ks, double kt) const {
  const Strength st = strength_at(ks, kt, false, false);
  std::array<double, 9> f{};
  for (int k = 0; k < 9; ++k)
    f[k] = dot(a_[k], s) - st.k[k];
  return f;
}

Mat4 MohrCoulomb::elastic_tangent() const {
  Mat4 d{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      d[i][j] = lambda_;
    d[i][i] += 2.0 * mu_;
  }
  d[3][3] = mu_;
  return d;
}

// ---- update: trial state, return mapping, consistent tangent --------------------------------

struct MohrCoulomb::Trial {
  Vec3 s{};         ///< principal trial stresses: in-plane major, minor, then zz [Pa]
  double r = 0.0;   ///< radius of the in-plane Mohr circle [Pa]
  double cos = 1.0; ///< of the angle theta of the major principal direction to x
  double sin = 0.0;
  std::array<Vec4, 3> m{}; ///< the principal directions' dyads in Voigt form
  double scale = 0.0;      ///< of the stresses, for the tolerances [Pa]
  double tol = 0.0;        ///< of the yield check [Pa]
  Mat3 c{};                ///< the elasticity in principal space
};

struct MohrCoulomb::Candidate {
  const std::vector<int>* set = nullptr;
  int n = 0;
  Mat3 g{};                              ///< G = A^T C B - H
  std::array<Vec3, 3> cb{};              ///< C b of each active surface
  Vec3 dl{};                             ///< the plastic multipliers
  Vec3 s{};                              ///< the returned principal stress
  double d_shear = 0.0, d_tension = 0.0; ///< multipliers of the shear and cut-off planes
  double dist = 0.0;                     ///< (s_trial - s)^T C^-1 (s_trial - s)
};

struct MohrCoulomb::Returned {
  Vec3 s{};   ///< principal stress
  Mat3 d{};   ///< principal tangent
  Vec3 dep{}; ///< principal plastic strain increment
  double d_shear = 0.0, d_tension = 0.0;
  Region region = Region::elastic;
};

MohrCoulomb::Trial MohrCoulomb::trial_state(const Vec4& strain,
                                            const Vec4& plastic_strain_old) const {
  Trial t;
  Vec4 e{};
  for (int i = 0; i < 4; ++i)
    e[i] = strain[i] - plastic_strain_old[i]; // Eq. eps_e = eps - eps_p
  const double tr = e[0] + e[1] + e[2];
  const Vec4 st = {lambda_ * tr + 2.0 * mu_ * e[0], lambda_ * tr + 2.0 * mu_ * e[1],
                   lambda_ * tr + 2.0 * mu_ * e[2],
                   mu_ * e[3]}; // Eq. sigma = lambda tr 1 + 2 mu eps
  // In-plane principal stresses and direction (the trial stress and strain share them).
  const double m = 0.5 * (st[0] + st[1]);
  const double d = 0.5 * (st[0] - st[1]);
  t.r = std::hypot(d, st[3]);
  const double theta = 0.5 * std::atan2(st[3], d);
  const double c = std::cos(theta), s = std::sin(theta);
  t.cos = c;
  t.sin = s;
  t.s = {m + t.r, m - t.r, st[2]};
  t.m = {Vec4{c * c, s * s, 0.0, c * s}, Vec4{s * s, c * c, 0.0, -c * s}, Vec4{0.0, 0.0, 1.0, 0.0}};
  t.scale = std::max({c_, sigma_t_, std::abs(t.s[0]), std::abs(t.s[1]), std::abs(t.s[2])});
  t.tol = 1e-12 * t.scale;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      t.c[i][j] = lambda_;
    t.c[i][i] += 2.0 * mu_;
  }
  return t;
}

namespace {
Vec3 apply(const Mat3& c, const Vec3& v) {
  return Vec3{dot(c[0], v), dot(c[1], v), dot(c[2], v)};
}
} // namespace

bool MohrCoulomb::return_to_set(const std::vector<int>& set, const Trial& trial,
                                const Strength& str, const std::array<double, 9>& f_trial,
                                Candidate& out) const {
  const int n = static_cast<int>(set.size());
  Mat3 g{};
  Vec3 rhs{}, dl{};
  std::array<Vec3, 3> cb{};
  for (int l = 0; l < n; ++l)
    cb[l] = apply(trial.c, b_[set[l]]);
  for (int k = 0; k < n; ++k) {
    rhs[k] = f_trial[set[k]];
    for (int l = 0; l < n; ++l)
      g[k][l] = dot(a_[set[k]], cb[l]) - // Eq. G = A^T C B - H (softening)
                ((set[k] < 6) == (set[l] < 6) ? str.h[set[k]] : 0.0);
  }
  if (!solve_small(n, g, rhs, dl)) return false; // Eq. G dlambda = f(s_trial)
  bool ok = true;
  for (int l = 0; l < n; ++l)
    ok = ok && dl[l] >= -trial.tol / (2.0 * mu_);
  if (!ok) return false;
  Vec3 sn = trial.s;
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < 3; ++i)
      sn[i] -= dl[l] * cb[l][i]; // Eq. s = s_trial - C B dlambda
  double ds = 0.0, dt = 0.0;
  for (int l = 0; l < n; ++l)
    (set[l] < 6 ? ds : dt) += dl[l];
  for (int q = 0; q < 9 && ok; ++q) {
    const double f = dot(a_[q], sn) - str.k[q] + str.h[q] * (q < 6 ? ds : dt);
    ok = f <= 1e-10 * trial.scale;
  }
  if (!ok) return false;
  double dist = 0.0; // (s_trial - s)^T C^-1 (s_trial - s) = dl^T (B^T C B) dl
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l)
      dist += dl[k] * dot(b_[set[k]], cb[l]) * dl[l];
  out = {&set, n, g, cb, dl, sn, ds, dt, dist};
  return true;
}

void MohrCoulomb::principal_tangent(const Candidate& cand, const Trial& trial,
                                    Returned& out) const {
  const std::vector<int>& set = *cand.set;
  const int n = cand.n;
  const Mat3& cp = trial.c;
  // Consistent tangent in principal space: D = C - C B G^-1 A^T C.
  Mat3 ginv{};
  for (int col = 0; col < n; ++col) {
    Vec3 unit{0.0, 0.0, 0.0}, x{};
    unit[col] = 1.0;
    solve_small(n, cand.g, unit, x);
    for (int row = 0; row < n; ++row)
      ginv[row][col] = x[row];
  }
  std::array<Vec3, 3> ca{};
  for (int k = 0; k < n; ++k)
    ca[k] = apply(cp, a_[set[k]]);
  Mat3 dp{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = cp[i][j];
      for (int l = 0; l < n; ++l)
        for (int k = 0; k < n; ++k)
          v -= cand.cb[l][i] * ginv[l][k] * ca[k][j]; // Eq. D = C - C B G^-1 A^T C
      dp[i][j] = v;
    }
  out.d = dp;
}

MohrCoulomb::Returned MohrCoulomb::return_at_strength(const Trial& trial,
                                                      const Strength& str) const {
  Returned out{trial.s, trial.c, {0.0, 0.0, 0.0}, 0.0, 0.0, Region::elastic};
  std::array<double, 9> f_trial{};
  for (int k = 0; k < 9; ++k)
    f_trial[k] = dot(a_[k], trial.s) - str.k[k]; // Eq. f = a . s - k
  bool plastic = false;
  for (double f : f_trial)
    plastic = plastic || f > trial.tol;
  if (!plastic) return out;
  // Every active set that satisfies the Kuhn-Tucker conditions; with softening there may be
  // more than one, and the closest (in the energy norm) is taken.
  bool found = false;
  double best = std::numeric_limits<double>::infinity();
  Candidate cand, chosen;
  for (const auto& set : active_sets()) {
    if (!return_to_set(set, trial, str, f_trial, cand)) continue;
    if (found && !(cand.dist < best * (1.0 - 1e-12))) continue;
    best = cand.dist;
    chosen = cand;
    found = true;
    if (str.h == Strength{}.h) break; // perfect plasticity: the solution is unique
  }
  if (!found)
    throw std::runtime_error("Mohr-Coulomb return mapping: no admissible active set (trial "
                             "principal stresses " +
                             std::to_string(trial.s[0]) + ", " + std::to_string(trial.s[1]) + ", " +
                             std::to_string(trial.s[2]) + " Pa)");
  principal_tangent(chosen, trial, out);
  const std::vector<int>& set = *chosen.set;
  for (int l = 0; l < chosen.n; ++l)
    for (int i = 0; i < 3; ++i)
      out.dep[i] += chosen.dl[l] * b_[set[l]][i]; // Eq. d eps_p = B dlambda
  out.s = chosen.s;
  out.d_shear = chosen.d_shear;
  out.d_tension = chosen.d_tension;
  out.region = classify(set);
  return out;
}

MohrCoulomb::Returned MohrCoulomb::return_mapping(const Trial& trial, double kappa_shear_old,
                                                  double kappa_tension_old) const {
  Returned ret;
  bool floor_shear = false, floor_tension = false;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const Strength str =
        strength_at(kappa_shear_old, kappa_tension_old, floor_shear, floor_tension);
    ret = return_at_strength(trial, str);
    // Softened past the residual strength within this step: redo at the residual strength.
    const bool past_c = str.soft_shear && c0_ - h_c_ * (kappa_shear_old + ret.d_shear) < 1e-3 * c0_;
    const bool past_t =
        str.soft_tension && sigma_t0_ - h_t_ * (kappa_tension_old + ret.d_tension) < 0.0;
    if (!past_c && !past_t) break;
    floor_shear = floor_shear || past_c;
    floor_tension = floor_tension || past_t;
  }
  return ret;
}

StressUpdate MohrCoulomb::to_cartesian(const Trial& trial, const Returned& ret,
                                       const Vec4& plastic_strain_old, double kappa_shear_old,
                                       double kappa_tension_old) const {
  StressUpdate out;
  out.region = ret.region;
  out.kappa_shear = kappa_shear_old + ret.d_shear;
  out.kappa_tension = kappa_tension_old + ret.d_tension;
  const std::array<Vec4, 3>& mv = trial.m;
  const Vec3& s_new = ret.s;
  const Vec3& s_trial = trial.s;
  const Mat3& dp = ret.d;
  // Back to x, y, z: stress = sum s_a m_a; tangent = sum D_ab m_a m_b^T + beta S (spin term).
  for (int i = 0; i < 4; ++i)
    out.stress[i] = s_new[0] * mv[0][i] + s_new[1] * mv[1][i] + s_new[2] * mv[2][i];
  const double beta = trial.r > 1e-12 * trial.scale
                          ? (s_new[0] - s_new[1]) / ((s_trial[0] - s_trial[1]) / (2.0 * mu_))
                          : dp[0][0] - dp[0][1]; // Eq. beta = (s_1 - s_2) / (eps_1 - eps_2)
  const Vec4 ident = {1.0, 1.0, 0.0, 0.5};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double v = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          v += dp[a][b] * mv[a][i] * mv[b][j];
      const double spin = (i == j ? ident[i] : 0.0) - mv[0][i] * mv[0][j] - mv[1][i] * mv[1][j];
      out.tangent[i][j] = v + beta * spin;
    }
  // Plastic strain in x, y, z with the engineering shear.
  const double c = trial.cos, s = trial.sin;
  out.plastic_strain = plastic_strain_old;
  const std::array<Vec4, 3> qv = {Vec4{c * c, s * s, 0.0, 2 * c * s},
                                  Vec4{s * s, c * c, 0.0, -2 * c * s}, Vec4{0.0, 0.0, 1.0, 0.0}};
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 4; ++i)
      out.plastic_strain[i] += ret.dep[a] * qv[a][i];
  double fmax = -std::numeric_limits<double>::infinity();
  for (double f : yield_values(s_new, out.kappa_shear, out.kappa_tension))
    fmax = std::max(fmax, f);
  out.max_yield_value = fmax;
  return out;
}

StressUpdate MohrCoulomb::update(const Vec4& strain, const Vec4& plastic_strain_old,
                                 double kappa_shear_old, double kappa_tension_old) const {
  const Trial trial = trial_state(strain, plastic_strain_old);
  const Returned ret = return_mapping(trial, kappa_shear_old, kappa_tension_old);
  return to_cartesian(trial, ret, plastic_strain_old, kappa_shear_old, kappa_tension_old);
}

} // namespace psm::reference_fem

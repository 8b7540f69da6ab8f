#include "solver/failure/failure_criteria.h"

#include "common/model/events.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace psm::solver {

std::string_view name_of(FailureMode m) {
  switch (m) {
  case FailureMode::tension:
    return "tension";
  case FailureMode::shear:
    return "shear";
  default:
    return "none";
  }
}

Strength make_strength(const model::Material& m) {
  const double deg = std::numbers::pi / 180.0;
  Strength s;
  s.tensile_strength = m.tensile_strength;
  s.cohesion = m.cohesion;
  s.friction = m.friction_angle * deg;
  s.sliding_friction = m.sliding_friction_angle * deg;
  s.g_ft = m.tensile_fracture_energy;
  s.g_fc = m.shear_fracture_energy;
  s.youngs_modulus = m.youngs_modulus;
  s.poissons_ratio = m.poissons_ratio;
  s.plane_strain = m.plane_state == model::PlaneState::plane_strain;
  return s;
}

namespace {
/// tan(pi/4 + phi/2), cached for the last phi (the criterion runs for every edge every step).
double mohr_coulomb_k(double phi) {
  static thread_local double last_phi = NAN, last_k = 0.0;
  if (phi != last_phi) last_phi = phi, last_k = std::tan(std::numbers::pi / 4.0 + phi / 2.0);
  return last_k;
}
/// tan(phi), cached for the last phi; one cache a kSlot, so that the friction angle (slot 0) and
/// the sliding friction angle (slot 1), used in turn by the Coulomb pairs, do not evict each other.
template <int kSlot = 0> double cached_tan(double phi) {
  static thread_local double last_phi = NAN, last_tan = 0.0;
  if (phi != last_phi) last_phi = phi, last_tan = std::tan(phi);
  return last_tan;
}
/// tan of the pair's friction angle: psi once it has slid, phi before (Eq. 33).
double pair_tan(const Strength& s, bool has_slid) {
  return has_slid ? cached_tan<1>(s.sliding_friction) : cached_tan<0>(s.friction);
}
} // namespace

FailureMode conventional_criterion(double fn, double fs, double contact_area, const Strength& s) {
  if (fn >= s.tensile_strength * contact_area)
    return FailureMode::tension; // Eq. 18: -F_n >= sigma_t A_c
  if (std::abs(fs) >= -fn * cached_tan(s.friction) + s.cohesion * contact_area) // Eq. 18
    return FailureMode::shear;
  return FailureMode::none;
}

Eigen::Vector3d principal_stresses(double sxx, double syy, double sxy, const Strength& s) {
  const double mean = 0.5 * (sxx + syy), half = 0.5 * (sxx - syy);
  const double radius = std::sqrt(half * half + sxy * sxy);
  const double szz = s.plane_strain ? s.poissons_ratio * (sxx + syy) : 0.0;
  const double hi = mean + radius, lo = mean - radius; // hi >= lo
  if (szz >= hi) return {szz, hi, lo};
  if (szz <= lo) return {hi, lo, szz};
  return {hi, szz, lo};
}

FailureMode particle_stress_criterion(const Eigen::Ref<const Eigen::Vector3d>& sig, double d,
                                      const Strength& s) {
  const double e = s.youngs_modulus, nu = s.poissons_ratio;
  if (sig[0] > s.tensile_strength) {                           // Eq. 30
    const double eps1 = (sig[0] - nu * (sig[1] + sig[2])) / e; // Eq. 32
    if (s.g_ft <= 0.0 || sig[0] * eps1 * d / 2.0 > s.g_ft)     // Eq. 30
      return FailureMode::tension;
  }
  const double k = mohr_coulomb_k(s.friction);
  if (-sig[2] > -sig[0] * k * k + 2.0 * s.cohesion * k) { // Eq. 31
    if (s.g_fc <= 0.0) return FailureMode::shear;
    const double eps1 = (sig[0] - nu * (sig[1] + sig[2])) / e;                     // Eq. 32
    const double eps3 = (sig[2] - nu * (sig[0] + sig[1])) / e;                     // Eq. 32
    if ((sig[0] - sig[2]) * (eps1 - eps3) * d > s.g_fc) return FailureMode::shear; // Eq. 31
  }
  return FailureMode::none;
}

bool may_fail_at_a_mean(const Eigen::Ref<const Eigen::Vector3d>& sig, const Strength& s) {
  const double k = mohr_coulomb_k(s.friction);
  const double slack =
      1e-12 * (std::abs(sig[0]) + std::abs(sig[2]) + s.tensile_strength + s.cohesion) * (1 + k * k);
  const double tension = sig[0] - s.tensile_strength;                   // Eq. 30: > 0 fails
  const double shear = -sig[2] + sig[0] * k * k - 2.0 * s.cohesion * k; // Eq. 31: > 0 fails
  return tension > -slack || shear > -slack;
}

MeanScreen::MeanScreen(const Strength& s)
    : ft_(s.tensile_strength), c_(s.cohesion), k_(mohr_coulomb_k(s.friction)),
      nu_(s.poissons_ratio), slack_(1e-12), plane_strain_(s.plane_strain) {}

namespace {
constexpr double kNever = std::numeric_limits<double>::infinity();
CriticalFactor first_of(double tension, double shear) {
  if (tension == kNever && shear == kNever) return {kNever, FailureMode::none};
  return tension <= shear ? CriticalFactor{tension, FailureMode::tension}
                          : CriticalFactor{shear, FailureMode::shear};
}
} // namespace

CriticalFactor conventional_factor(double fn, double fs, double contact_area, const Strength& s) {
  const double tension = fn > 0.0 ? s.tensile_strength * contact_area / fn : kNever; // Eq. 18
  const double drive = std::abs(fs) + fn * cached_tan(s.friction);
  const double shear = drive > 0.0 ? s.cohesion * contact_area / drive : kNever; // Eq. 18
  return first_of(tension, shear);
}

CriticalFactor particle_stress_factor(const Eigen::Ref<const Eigen::Vector3d>& sig, double d,
                                      const Strength& s) {
  const double e = s.youngs_modulus, nu = s.poissons_ratio;
  const double eps1 = (sig[0] - nu * (sig[1] + sig[2])) / e;            // Eq. 32 (times lambda)
  const double eps3 = (sig[2] - nu * (sig[0] + sig[1])) / e;            // Eq. 32
  double tension = sig[0] > 0.0 ? s.tensile_strength / sig[0] : kNever; // Eq. 30
  if (tension < kNever && s.g_ft > 0.0) {
    const double w = sig[0] * eps1 * d / 2.0; // Eq. 30: lambda^2 w > G_ft
    tension = w > 0.0 ? std::max(tension, std::sqrt(s.g_ft / w)) : kNever;
  }
  const double k = mohr_coulomb_k(s.friction);
  const double drive = sig[0] * k * k - sig[2]; // Eq. 31: lambda drive > 2 c k
  double shear = drive > 0.0 ? 2.0 * s.cohesion * k / drive : kNever;
  if (shear < kNever && s.g_fc > 0.0) {
    const double w = (sig[0] - sig[2]) * (eps1 - eps3) * d; // Eq. 31: lambda^2 w > G_fc
    shear = w > 0.0 ? std::max(shear, std::sqrt(s.g_fc / w)) : kNever;
  }
  return first_of(tension, shear);
}

TotalCoulomb coulomb_total(double dn, double ds, double kn, double ks, const Strength& s,
                           bool& has_slid) {
  TotalCoulomb out{PairState::open, {}};
  if (dn >= 0.0) return out; // Eq. 33: open, F_n = F_s = 0
  out.forces.fn = -kn * dn;
  const double trial = ks * ds;
  const double cap = out.forces.fn * pair_tan(s, has_slid);
  if (std::abs(trial) < cap) { // Eq. 33: stick
    out.state = PairState::stick;
    out.forces.fs = trial;
  } else { // Eq. 33: F_s = F_n tan(psi)
    has_slid = true;
    out.state = PairState::slip;
    out.forces.fs = std::copysign(out.forces.fn * cached_tan<1>(s.sliding_friction), trial);
    out.forces.sliding = true;
  }
  return out;
}

CoulombForces coulomb_update(double dn, double ds, double kn, double ks, const Strength& s,
                             CoulombState& st) {
  CoulombForces out;
  if (dn >= 0.0) { // Eq. 33: -F_n >= 0 (open): F_n = F_s = 0
    st.fs = 0.0;
    st.ds_last = ds;
    return out;
  }
  out.fn = -kn * dn; // Eq. 19, integrated from the unstressed state
  const double trial = st.fs + ks * (ds - st.ds_last); // Eq. 19
  st.ds_last = ds;
  const double cap = out.fn * pair_tan(s, st.has_slid);
  if (std::abs(trial) < cap) { // Eq. 33: stick
    st.fs = trial;
  } else { // Eq. 33: F_s = F_n tan(psi)
    st.has_slid = true;
    st.fs = std::copysign(out.fn * cached_tan<1>(s.sliding_friction), trial);
    out.sliding = true;
  }
  out.fs = st.fs;
  return out;
}

std::size_t critical_edge(const std::vector<CriticalFactor>& factors) {
  std::vector<double> lambda(factors.size());
  for (std::size_t e = 0; e < factors.size(); ++e)
    lambda[e] = factors[e].factor;
  return model::critical_event(lambda);
}

} // namespace psm::solver

#pragma once
// Failure criteria of a particle pair (paper section 2.4) and the Coulomb law of a broken pair
// (Eq. 33), as pure functions of the pair's forces or stresses, so that each can be tested alone.
// Inside the code stresses and normal forces are tension-positive; each criterion converts where
// the paper's printed form reads compression-positive quantities (Eq. 18, 28, 31).
#include "common/model/material.h"
#include "common/model/options.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace psm::solver {

/// The failure criterion of a pair (model.criterion): Eq. 18 or Eq. 28-32.

enum class FailureMode { none, tension, shear };
std::string_view name_of(FailureMode m);

/// Strength parameters (SI; angles in radians).
struct Strength {
  double tensile_strength = 0.0; ///< sigma_t [Pa]
  double cohesion = 0.0;         ///< c [Pa]
  double friction = 0.0;         ///< phi, static / internal friction [rad]
  double sliding_friction = 0.0; ///< psi, sliding after failure (Eq. 33) [rad]
  double g_ft = 0.0;             ///< tensile fracture energy [J/m^2]; 0: strength only
  double g_fc = 0.0;             ///< shear fracture energy [J/m^2]; 0: strength only
  double youngs_modulus = 0.0;   ///< E for the strains of Eq. 32 (3D constants)
  double poissons_ratio = 0.0;   ///< nu
  bool plane_strain = true;      ///< sigma_zz = nu (sigma_xx + sigma_yy), else 0
};
Strength make_strength(const model::Material& m);

/// Eq. 18 with tension-positive normal force fn [N] and tangential force fs [N] of the pair:
/// tension when fn >= sigma_t A_c, shear when |fs| >= (-fn) tan(phi) + c A_c (tension first).
/// A_c [m^2] is the pair's equivalent contact area (the barycentric dual edge length times t).
FailureMode conventional_criterion(double fn, double fs, double contact_area, const Strength& s);

/// Principal stresses sigma_1 >= sigma_2 >= sigma_3 of the plane stress (sxx, syy, sxy) together
/// with sigma_zz of the plane state (tension positive).
Eigen::Vector3d principal_stresses(double sxx, double syy, double sxy, const Strength& s);

/// Eq. 30-32 on the pair's stress (Eq. 29: the mean of its two particles'), d the distance of the
/// two particles [m]. Tension (Eq. 30) is checked first, then shear (Eq. 31, Mohr-Coulomb, read
/// with sigma_3 the most compressive principal stress). An energy condition with G = 0 is left
/// out (pure strength criterion, the paper's examples).
FailureMode particle_stress_criterion(const Eigen::Ref<const Eigen::Vector3d>& principal,
                                      double distance, const Strength& s);

/// Can Eq. 30 or Eq. 31 hold at the mean of this stress and another one? Both criteria are
/// convex functions of the stress tensor (sigma_1 is the largest eigenvalue, -sigma_3 the largest
/// of -sigma, and sigma_zz is linear in it), so at the mean of two stresses each is at most the
/// mean of its values there: a pair whose two particles are both below both criteria by more
/// than the round-off of their evaluation (1e-12 of the stresses) cannot fail. Returns false
/// only then (the energy conditions only ever add to the stress conditions).
bool may_fail_at_a_mean(const Eigen::Ref<const Eigen::Vector3d>& principal, const Strength& s);

/// may_fail_at_a_mean(principal_stresses(sxx, syy, sxy)) with the constants of Eq. 30-31 taken
/// once: the per-particle screen of the fused failure step, inlined, the same arithmetic in the
/// same order (so the same answer bit for bit).
class MeanScreen {
public:
  explicit MeanScreen(const Strength& s);
  bool may_fail(double sxx, double syy, double sxy) const {
    const double mean = 0.5 * (sxx + syy), half = 0.5 * (sxx - syy);
    const double radius = std::sqrt(half * half + sxy * sxy);
    const double szz = plane_strain_ ? nu_ * (sxx + syy) : 0.0;
    const double hi = mean + radius, lo = mean - radius;
    const double s1 = std::max(hi, szz), s3 = std::min(lo, szz); // principal_stresses' values
    const double slack = slack_ * (std::abs(s1) + std::abs(s3) + ft_ + c_) * (1 + k_ * k_);
    const double tension = s1 - ft_;                         // Eq. 30: > 0 fails
    const double shear = -s3 + s1 * k_ * k_ - 2.0 * c_ * k_; // Eq. 31: > 0 fails
    return (tension > -slack) | (shear > -slack);            // no branch: the loops vectorize
  }

  /// A wider screen without a square root, for the triangles: true wherever may_fail would be
  /// with three times the slack (the principal radius bounded by |half| + |sxy|, the slack's
  /// stresses by |mean| + that + |szz|, and a fourth slack for the round-off of evaluating it
  /// at the corners of a box of stresses: it is convex), so false proves that one false.
  bool may_fail_wide(double sxx, double syy, double sxy) const {
    return wide_excess(sxx, syy, sxy) > 0.0;
  }
  /// The larger of Eq. 30's and Eq. 31's values plus the wide slack: may_fail_wide is excess > 0
  /// (a max over many of them vectorizes).
  double wide_excess(double sxx, double syy, double sxy) const {
    const double mean = 0.5 * (sxx + syy), half = 0.5 * (sxx - syy);
    const double radius = std::abs(half) + std::abs(sxy); // >= the principal radius
    const double szz = plane_strain_ ? nu_ * (sxx + syy) : 0.0;
    const double s1 = std::max(mean + radius, szz), s3 = std::min(mean - radius, szz);
    const double size = std::abs(mean) + radius + std::abs(szz); // >= |sigma_1|, |sigma_3|
    const double slack = 4.0 * slack_ * (2.0 * size + ft_ + c_) * (1 + k_ * k_);
    const double tension = s1 - ft_;
    const double shear = -s3 + s1 * k_ * k_ - 2.0 * c_ * k_;
    return std::max(tension, shear) + slack;
  }

  /// A bound on the round-off of wide_excess at stresses whose components sum to at most size
  /// in magnitude (1e-13 of what enters it).
  double round_off(double size) const { return 1e-13 * (4.0 * size + ft_ + c_) * (1 + k_ * k_); }

private:
  double ft_, c_, k_, nu_, slack_;
  bool plane_strain_;
};

/// The load factor at which a pair meets its criterion, for a state that scales with the load
/// (sequentially linear analysis: every quantity is the reference value times the factor), and
/// the mode it fails in; factor = +infinity when it never does. At equal factors tension wins,
/// the order of Eq. 18 and of Eq. 30-31.
struct CriticalFactor {
  double factor;
  FailureMode mode;
};
/// Eq. 18 at fn = lambda fn_ref, fs = lambda fs_ref: tension at lambda = sigma_t A_c / fn_ref
/// (fn_ref > 0), shear at lambda = c A_c / (|fs_ref| + fn_ref tan(phi)) (denominator > 0).
CriticalFactor conventional_factor(double fn_ref, double fs_ref, double contact_area,
                                   const Strength& s);
/// Eq. 30-32 at sigma = lambda sigma_ref: tension at lambda = sigma_t / sigma_1 (Eq. 30), and
/// where G_ft > 0 not before sigma_1 eps_1 d / 2 = G_ft, i.e. lambda^2 sigma_1 eps_1 d / 2 = G_ft;
/// shear at lambda = 2 c sqrt(N) / (N sigma_1 - sigma_3), N = tan^2(45 deg + phi / 2) (Eq. 31),
/// and where G_fc > 0 not before lambda^2 (sigma_1 - sigma_3)(eps_1 - eps_3) d = G_fc.
CriticalFactor particle_stress_factor(const Eigen::Ref<const Eigen::Vector3d>& principal_ref,
                                      double distance, const Strength& s);
/// The candidate that fails first: model::critical_event on the factors (the lowest index within
/// the tie width of the smallest); factors.size() when none is finite.
std::size_t critical_edge(const std::vector<CriticalFactor>& factors);

/// The state of a broken pair under Eq. 33.
struct CoulombState {
  double fs = 0.0;       ///< tangential force [N] (restoring sense: opposes +ds)
  double ds_last = 0.0;  ///< tangential relative displacement at the last update [m]
  bool has_slid = false; ///< after the first slip the cap is fn tan(psi) for good
};
struct CoulombForces {
  double fn = 0.0; ///< compressive normal force >= 0 [N]
  double fs = 0.0; ///< tangential force [N]
  bool sliding = false;
};
/// Eq. 33 for a broken pair of normal and tangential stiffness kn, ks [N/m]: dn is the normal
/// relative displacement (opening positive), ds the tangential one. No tension: an open pair
/// (dn >= 0) carries nothing and forgets its shear. Closed: fn = -kn dn, a trial fs + ks (ds -
/// ds_last) (Eq. 19); it sticks below fn tan(phi) (tan(psi) once it has slid) and otherwise slides
/// with |fs| = fn tan(psi). Updates `state`.
CoulombForces coulomb_update(double dn, double ds, double kn, double ks, const Strength& s,
                             CoulombState& state);

/// Eq. 33 in total (holonomic) form, for the event-driven driver, where the load is a factor
/// and not a history: open (dn >= 0) carries nothing; closed, fn = -kn dn and the trial
/// fs = ks ds sticks while |ks ds| < fn tan(phi) (tan(psi) once the pair has slid), else it
/// slides with |fs| = fn tan(psi) and `has_slid` is set. Positively homogeneous of degree one in
/// (dn, ds): scaling the displacements scales the forces, so the load factor still scales the
/// state.
enum class PairState { open, stick, slip };
struct TotalCoulomb {
  PairState state;
  CoulombForces forces;
};
TotalCoulomb coulomb_total(double dn, double ds, double kn, double ks, const Strength& s,
                           bool& has_slid);

} // namespace psm::solver

#pragma once
// Mohr-Coulomb elastoplasticity with a Rankine tension cut-off, perfectly plastic, for plane
// strain (the out-of-plane stress sigma_zz is carried), small strains. The return mapping is
// done in principal stresses: every surface is a plane there, so for a given set of active
// surfaces the closest-point return is one small linear system; the active set is the one that
// satisfies the Kuhn-Tucker conditions (Koiter's multi-surface rule, de Souza Neto, Peric and
// Owen, Computational Methods for Plasticity, 2008, section 8.2). No deal.II here.
#include <array>
#include <string>
#include <vector>

namespace psm::reference_fem {

/// Voigt vectors in the order xx, yy, zz, xy. Strains carry the engineering shear gamma_xy.
using Vec4 = std::array<double, 4>;
using Mat4 = std::array<Vec4, 4>;

struct MohrCoulombParameters {
  double youngs_modulus = 38e9;  ///< E [Pa]
  double poissons_ratio = 0.23;  ///< nu [-]
  double cohesion = 3e6;         ///< c [Pa]
  double friction_angle = 30.0;  ///< phi [degrees]
  double dilation_angle = 30.0;  ///< psi [degrees] (= phi: associated)
  double tensile_strength = 1e6; ///< sigma_t [Pa]; capped at the apex c cot(phi)
  /// Linear softening [Pa]: c = c0 - H_c kappa_s (down to 1e-3 c0), sigma_t = sigma_t0 -
  /// H_t kappa_t (down to 0); kappa_s, kappa_t are the accumulated plastic multipliers of the
  /// Mohr-Coulomb and of the cut-off planes. 0: perfect plasticity.
  double cohesion_softening = 0.0;
  double tensile_softening = 0.0;
};

/// Which surfaces the returned stress lies on.
enum class Region {
  elastic,
  face,             ///< one Mohr-Coulomb plane
  edge_compression, ///< two planes, sigma_1 > sigma_2 = sigma_3 (triaxial compression edge)
  edge_extension,   ///< two planes, sigma_1 = sigma_2 > sigma_3 (triaxial extension edge)
  tension,          ///< the tension cut-off sigma_1 = sigma_t
  tension_edge,     ///< the cut-off edge sigma_1 = sigma_2 = sigma_t
  tension_corner,   ///< the cut-off meets a Mohr-Coulomb plane (or two)
  apex              ///< sigma_1 = sigma_2 = sigma_3 = sigma_t
};
std::string to_string(Region r);

struct StressUpdate {
  Vec4 stress{};         ///< [Pa]
  Mat4 tangent{};        ///< consistent tangent d stress / d strain
  Vec4 plastic_strain{}; ///< updated plastic strain (engineering shear)
  Region region = Region::elastic;
  double max_yield_value = 0.0; ///< max over surfaces of f(stress) after the return [Pa]
  double kappa_shear = 0.0;     ///< updated softening variables
  double kappa_tension = 0.0;
};

class MohrCoulomb {
public:
  /// Throws std::invalid_argument for parameters outside their range.
  explicit MohrCoulomb(const MohrCoulombParameters& p);

  /// The stress of total strain `strain` with the plastic strain and softening variables of the
  /// last converged state.
  StressUpdate update(const Vec4& strain, const Vec4& plastic_strain_old,
                      double kappa_shear_old = 0.0, double kappa_tension_old = 0.0) const;

  /// The yield functions at principal stresses s (and softening variables): 6 Mohr-Coulomb
  /// planes (i, j), i != j, then 3 tension planes; f <= 0 is admissible.
  std::array<double, 9> yield_values(const std::array<double, 3>& s, double kappa_shear = 0.0,
                                     double kappa_tension = 0.0) const;
  Mat4 elastic_tangent() const;
  double tensile_strength() const { return sigma_t_; } ///< initial, after the apex cap

private:
  /// The strength constants k (f = a . s - k) and their softening slopes h (dk/dkappa = -h) at
  /// kappa; `floor_*` forces the residual value (no further softening).
  struct Strength {
    std::array<double, 9> k{}, h{};
    bool soft_shear = false, soft_tension = false;
  };
  Strength strength_at(double kappa_shear, double kappa_tension, bool floor_shear,
                       bool floor_tension) const;

  // The stages of update (mohr_coulomb.cpp), as step-42 splits its constitutive law.
  struct Trial;     ///< the elastic trial state in principal stresses
  struct Candidate; ///< the closest-point return onto one active set
  struct Returned;  ///< the principal stress, tangent and plastic increments of a return
  /// The elastic trial stress of `strain` - `plastic_strain_old`, in principal stresses.
  Trial trial_state(const Vec4& strain, const Vec4& plastic_strain_old) const;
  /// The closest-point return of the trial state onto the surfaces of `set` (one plane, an
  /// edge of two, a corner or the apex of three); false where it violates Kuhn-Tucker.
  bool return_to_set(const std::vector<int>& set, const Trial& trial, const Strength& strength,
                     const std::array<double, 9>& f_trial, Candidate& out) const;
  /// The return at the given strength: elastic, or the admissible active set (the closest).
  Returned return_at_strength(const Trial& trial, const Strength& strength) const;
  /// The return with softening: redone at the residual strength where a step softens past it.
  Returned return_mapping(const Trial& trial, double kappa_shear_old,
                          double kappa_tension_old) const;
  /// The consistent tangent in principal stresses of an accepted active set.
  void principal_tangent(const Candidate& c, const Trial& trial, Returned& out) const;
  /// The returned state rotated back to x, y, z: stress, tangent (spin term), plastic strain.
  StressUpdate to_cartesian(const Trial& trial, const Returned& ret, const Vec4& plastic_strain_old,
                            double kappa_shear_old, double kappa_tension_old) const;

  double lambda_, mu_;
  double c0_, sigma_t0_, h_c_, h_t_;
  double sin_phi_, cos_phi_, sin_psi_, c_, sigma_t_;
  std::array<std::array<double, 3>, 9> a_{}, b_{}; ///< gradients of f and of the flow potential
  std::array<double, 9> k_{};                      ///< f = a . s - k (initial)
};

} // namespace psm::reference_fem

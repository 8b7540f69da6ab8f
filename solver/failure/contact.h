#pragma once
// Contact of particles whose bonds have all failed (paper section 2.5: the contact search runs
// only for such particles). A uniform grid over the free particles only (cell = the largest
// contact diameter), rebuilt at every evaluation: linear in the number of free particles plus a
// sort; no other particle is searched ("model only what the scene needs").
//
// A contact is a normal penalty spring kn on the overlap of two discs (radius R = half the
// shortest initial bond of the particle) and an incremental tangential spring ks capped by
// Coulomb friction fn tan(psi). Stiffness: kn = D11 t / sqrt(3), ks = D33 t / sqrt(3), the edge
// springs of the exact calibration on an equilateral lattice. Stable step: a free particle of mass
// m with n contacts adds at most 2 n kn / m to lambda_max(M^-1 K); with n <= 6 this stays below
// the lattice's own lambda_max, so the step of the intact model stays stable (documented in
// solver/README.md; the guard would stop a run where it does not).
#include "common/mesh/geometry.h"

#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace psm::solver {

struct ContactParameters {
  double kn = 0.0;           ///< normal penalty stiffness [N/m]
  double ks = 0.0;           ///< tangential stiffness [N/m]
  double tan_friction = 0.0; ///< tan(psi)
};

class ContactSet {
public:
  explicit ContactSet(ContactParameters p = {}) : p_(p) {}
  void set_parameters(ContactParameters p) { p_ = p; }
  /// Particle p takes part in the contact search from now on (its bonds have all failed).
  void add_particle(int p, double radius);
  /// Pairs for which `excluded(i, j)` is true (former bonds: they follow Eq. 33) are skipped.
  void set_exclusion(std::function<bool(int, int)> excluded) { excluded_ = std::move(excluded); }
  int n_particles() const { return static_cast<int>(particles_.size()); }
  long n_contacts() const { return static_cast<long>(shear_.size()); }
  /// f += dPi/du of the contacts at positions x0 + u (interleaved dofs); advances the tangential
  /// history (called once per step by the integrator).
  void add_forces(const std::vector<mesh::Point>& x0, const double* u, double* f);

private:
  ContactParameters p_;
  std::vector<int> particles_;
  std::vector<double> radius_;
  std::vector<double> u_last_; ///< 2 per free particle: displacement at the last evaluation
  std::map<std::pair<int, int>, double> shear_; ///< tangential force of each touching pair
  std::function<bool(int, int)> excluded_;
};

} // namespace psm::solver

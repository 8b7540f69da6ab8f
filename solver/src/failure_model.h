#pragma once
// The particle-spring system with failure (paper sections 2.4-2.5): the elastic SpringModel for
// the intact triangles (its fast kernels untouched), plus what failure adds, modelled only where
// the scene has it:
//  - a damaged triangle (one using a broken edge) leaves the fast path (its data there is zeroed)
//    and keeps, in a separate list, only the conventional springs of its intact edges (Fig. 7:
//    the unconventional springs of the triangles using a broken edge are removed); negative
//    conventional springs of the exact calibration (obtuse angles) are clamped at 0 there;
//  - a broken edge follows the Coulomb law of Eq. 33 (no tension, static phi, sliding psi), with
//    kn = D11 A_c / d, ks = D33 A_c / d, for good (it never heals);
//  - a particle whose edges have all failed joins the contact search (contact.h).
// Breakage rule (deterministic): after each step every intact edge is checked against the state
// at the end of the step; all edges that fail break together, in edge order (edges are numbered
// in order of first appearance in the Hilbert-ordered triangle list), and stresses are not
// updated within the step. The same run gives the same crack pattern for any thread count.
#include "solver/src/contact.h"
#include "solver/src/failure_criteria.h"
#include "solver/src/spring_model.h"

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace psm::spring {

enum class ParticleStressKind {
  cst_average, ///< area-weighted mean of the CST stresses of the intact triangles around it
  eq28         ///< Eq. 28 with the sign fixed (tension positive), bond forces at the midpoints
};
ParticleStressKind parse_particle_stress(const std::string& name);

/// An edge of the mesh: one particle pair with its conventional springs in one or two triangles.
struct Edge {
  int a = 0, b = 0;          ///< particles, a < b
  int tri[2] = {-1, -1};     ///< triangles using it (tri[1] = -1 on the boundary)
  int pair[2] = {-1, -1};    ///< its pair index in each triangle
  double length = 0.0;       ///< d [m]
  double ex = 0.0, ey = 0.0; ///< unit vector a -> b
  double contact_area = 0.0; ///< A_c = t * barycentric dual length [m^2]
};

struct FailureSettings {
  bool enabled = true; ///< false: an elastic scene under displacement control (no breakage)
  Criterion criterion = Criterion::particle_stress;
  ParticleStressKind particle_stress = ParticleStressKind::cst_average;
  Strength strength;
};

class FailureModel : public ForceOperator {
public:
  FailureModel(const mesh::Mesh& mesh, const cases::Material& material, double thickness,
               StiffnessSource source, ForceKernel kernel, FailureSettings settings);
  FailureModel(const FailureModel&) = delete; // the contact exclusion refers to this
  FailureModel& operator=(const FailureModel&) = delete;

  int n_dofs() const override { return elastic_.n_dofs(); }
  void internal_forces_team(const double* u, double* f) const override;
  bool use_threads() const override { return elastic_.use_threads(); }
  const std::vector<double>& lumped_mass() const override { return elastic_.lumped_mass(); }

  const SpringModel& elastic() const { return elastic_; }
  const FailureSettings& settings() const { return settings_; }
  int n_edges() const { return static_cast<int>(edges_.size()); }
  const Edge& edge(int e) const { return edges_[e]; }
  int find_edge(int p, int q) const; ///< -1 if p, q share no edge
  bool is_broken(int e) const { return broken_[e] != 0; }
  FailureMode broken_mode(int e) const { return mode_[e]; }
  bool is_damaged(int t) const { return damaged_index_[t] >= 0; }
  int n_broken() const { return n_broken_; }
  int n_damaged_triangles() const { return static_cast<int>(damaged_.size()); }
  int n_free_particles() const { return contacts_.n_particles(); }
  long n_contacts() const { return contacts_.n_contacts(); }
  /// The springs triangle t carries now: the calibration's while intact; once damaged, only the
  /// conventional springs of its intact edges (clamped at >= 0).
  TriangleSprings current_springs(int t) const;

  /// Checks every intact edge at u (the rule above) and breaks those that fail; returns how many.
  int update_failure(const double* u);
  void break_edge(int e, FailureMode mode);

  /// Per particle stress (sxx, syy, sxy; tension positive) by the chosen kind.
  void particle_stresses(const double* u, std::vector<double>& s) const;
  void particle_stresses_cst(const double* u, std::vector<double>& s) const;
  void particle_stresses_eq28(const double* u, std::vector<double>& s) const;
  /// Conventional (normal, tangential) spring force of edge e, tension positive (Eq. 18's input).
  void conventional_forces(int e, const double* u, double& fn, double& fs) const;
  /// Broken edges / all edges of each particle.
  std::vector<double> particle_damage() const;
  /// Eq. 36: (1 / N_c) sum over the particle's pairs of |u_s| / R.
  std::vector<double> equivalent_shear_strain(const double* u) const;
  double radius(int p) const { return radius_[p]; }

private:
  void add_failure_forces(const double* u, double* f) const;
  void triangle_strain(int t, const double* u, double& exx, double& eyy, double& gxy) const;
  /// Stress of triangle t (tension positive): D B u while intact with a CST-exact calibration,
  /// else the virial of its current springs and of the closed broken pairs on its edges.
  void triangle_stress(int t, const double* u, double& sxx, double& syy, double& sxy) const;

  SpringModel elastic_;
  FailureSettings settings_;
  std::vector<mesh::Point> x0_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<TriangleSprings> springs0_; ///< the calibration's springs of every triangle
  std::vector<double> geometry_;          ///< 7 per triangle: b_0..2, c_0..2, area
  double thickness_ = 1.0;
  std::vector<Edge> edges_;
  std::unordered_map<std::uint64_t, int> edge_of_;
  std::vector<std::array<int, 3>> triangle_edges_;
  std::vector<char> broken_;
  std::vector<FailureMode> mode_;
  int n_broken_ = 0;
  std::vector<int> damaged_index_; ///< per triangle: index into damaged_, or -1
  struct Damaged {
    int triangle;
    Matrix6 k;
  };
  std::vector<Damaged> damaged_;
  struct BrokenPair {
    int edge;
    double kn, ks;
    CoulombState state;
  };
  mutable std::vector<BrokenPair> pairs_;
  std::vector<int> pair_index_; ///< per edge: index into pairs_, or -1
  bool cst_exact_ = false; ///< the calibration equals the CST (exact)  ///< Eq. 33 history advances
                           ///< at each evaluation
  mutable ContactSet contacts_;
  std::vector<int> intact_edges_; ///< per particle
  std::vector<double> radius_;    ///< half the shortest initial bond of each particle
  std::vector<double> volume_;    ///< t * sum of A/3 over the particle's triangles
};

} // namespace psm::spring

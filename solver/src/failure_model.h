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

/// The stress a pair's criterion reads (model.particle_stress; docs/failure.md).
using ParticleStressKind = model::ParticleStress;

/// How a broken pair follows Eq. 33: incrementally along the time steps of an explicit run
/// (Eq. 19), or in total form for the event-driven driver (coulomb_total).
enum class PairLaw { incremental, total };

/// A broken edge, in the order the edges broke.
struct BreakRecord {
  int edge = -1;
  FailureMode mode = FailureMode::none;
};

/// A break with where the loading was when it happened (broken_springs.csv; both drivers).
struct BreakEvent {
  long step = 0;             ///< explicit: the time step; event-driven: the event (from 1)
  double time = 0.0;         ///< loading time [s] (event-driven: load factor x duration)
  double load_factor = 0.0;  ///< event-driven: the event's load factor; explicit: time / duration
  double displacement = 0.0; ///< the curve's displacement [m] and force [N] then
  double force = 0.0;
  int edge = -1;
  FailureMode mode = FailureMode::none;
};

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
  PairLaw pair_law = PairLaw::incremental;
  /// The fused failure step (docs/failure.md): the explicit integrator sums the corner forces in
  /// its update loop and the failure check reads the stresses of the last force pass. false: the
  /// unfused reference (a separate gather, the check recomputes every stress); the same bits.
  bool fused = true;
  /// The fused check screens the particles of the triangles near their criterion only while
  /// these are at most this fraction of all triangles, else every particle (the same bits;
  /// 0: always every particle, the reference of the tests and benchmarks).
  double sparse_screen_limit = 0.125;
};

class FailureModel : public ForceOperator, private SpringModel::TriangleHook {
public:
  FailureModel(const mesh::Mesh& mesh, const model::Material& material, double thickness,
               StiffnessSource source, ForceKernel kernel, FailureSettings settings);
  FailureModel(const FailureModel&) = delete; // the contact exclusion refers to this
  FailureModel& operator=(const FailureModel&) = delete;

  int n_dofs() const override { return elastic_.n_dofs(); }
  void internal_forces_team(const double* u, double* f) const override;
  bool use_threads() const override { return elastic_.use_threads(); }
  const std::vector<double>& lumped_mass() const override { return elastic_.lumped_mass(); }
  /// The corner-force form (fused with the integrator's update) while no contact is active.
  bool has_corner_forces() const override {
    return settings_.fused && contacts_.n_particles() <= 1;
  }
  CornerForces corner_forces() const override { return elastic_.corner_forces(); }
  /// Intact triangles on the elastic kernel (writing their stresses for the check), damaged ones
  /// with their broken pairs on triangle_forces.
  void corner_forces_team(const double* u) const override;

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

  /// Checks every intact edge at u (the breakage rule at the top of this file) and breaks those
  /// that fail; returns how many.
  int update_failure(const double* u);
  /// The same check and breaks as update_failure(u), for a u at which the forces were the last
  /// ones evaluated (the explicit driver, right after a step): the intact triangles' stresses come
  /// from that force pass, the rest runs on the thread team; bitwise the same result.
  int update_failure_after_forces(const double* u);
  void break_edge(int e, FailureMode mode);
  /// The edges broken so far, in the order they broke.
  const std::vector<BreakRecord>& breaks() const { return breaks_; }

  /// For an event-driven step: the load factor at which each intact edge meets the criterion if
  /// every quantity is lambda times its value at u (infinity for broken edges); the state at u
  /// must be one of the current damage (docs/failure.md).
  std::vector<CriticalFactor> edge_factors(const double* u) const;
  /// The 6x6 stiffness triangle t carries now (intact: the calibration's; damaged: the
  /// conventional springs of its intact edges, clamped at >= 0).
  Matrix6 triangle_stiffness(int t) const;
  /// What broken_pair(k) shows of a broken pair.
  struct PairView {
    int edge;
    double kn, ks;  ///< [N/m]
    bool has_slid;  ///< the cap is fn tan(psi) for good
  };
  /// The broken pairs (Eq. 33), k = 0 ... n_broken_pairs() - 1 in the order their edges broke.
  int n_broken_pairs() const { return static_cast<int>(pairs_.size()); }
  PairView broken_pair(int k) const {
    const BrokenPair& p = pairs_[k];
    return {p.edge, p.kn, p.ks, p.state.has_slid};
  }
  void set_has_slid(int k, bool slid) { pairs_[k].state.has_slid = slid; }
  int pair_of_edge(int e) const { return pair_index_[e]; }  ///< -1 for an intact edge
  void set_pair_law(PairLaw law) { settings_.pair_law = law; }
  /// Normal (opening positive) and tangential relative displacement of edge e at u.
  void relative_displacement(int e, const double* u, double& dn, double& ds) const;

  /// Per particle stress (sxx, syy, sxy; tension positive) by the chosen kind (element: the
  /// cst-average, for output).
  void particle_stresses(const double* u, std::vector<double>& s) const;
  /// Per triangle stress (sxx, syy, sxy) at u.
  void triangle_stresses(const double* u, std::vector<double>& ts) const;
  /// Conventional (normal, tangential) spring force of edge e, tension positive (Eq. 18's input).
  void conventional_forces(int e, const double* u, double& fn, double& fs) const;
  /// Broken edges / all edges of each particle.
  std::vector<double> particle_damage() const;
  /// Eq. 36: (1 / N_c) sum over the particle's pairs of |u_s| / R.
  std::vector<double> equivalent_shear_strain(const double* u) const;
  double radius(int p) const { return radius_[p]; }

  /// Forces (fn >= 0 compressive, fs) of broken pair k at u by the pair law.
  CoulombForces pair_forces(int k, const double* u) const;

private:
  /// SpringModel::TriangleHook: damaged triangle t (its remaining springs) and the broken pairs
  /// whose first triangle it is (each pair's Eq. 33 state is updated by one triangle only).
  void triangle_forces(int t, const double* u, double fe[6]) const override;
  /// SpringModel::TriangleHook: the wide screen of the block's intact triangles, while their
  /// stresses are in cache (the fused check's first stage).
  void stresses_written(int t0, int t1, const double* stress) const override;
  /// The criterion of intact edge e at u (s, ts: the particle and triangle stresses it reads).
  FailureMode edge_check(int e, const double* u, const std::vector<double>& s,
                         const std::vector<double>& ts) const;
  /// update_failure_after_forces: the edges that fail at u, in edge order.
  void failing_edges(const double* u, std::vector<std::pair<int, FailureMode>>& failing) const;
  bool particle_stress_screened(int p, const MeanScreen& screen, bool intact_only) const;
  void list_screened_particles() const;
  /// Area-weighted particle means of the triangle stresses ts; intact_only leaves damaged
  /// triangles out where a particle has an intact one.
  void average_to_particles(const std::vector<double>& ts, bool intact_only,
                            std::vector<double>& s) const;
  void particle_stresses_eq28(const double* u, std::vector<double>& s) const;
  /// What the particle-stress criterion reads at u: the triangle stresses ts (not for eq28) and
  /// the particle stresses s (not for element).
  void criterion_stresses(const double* u, std::vector<double>& ts, std::vector<double>& s) const;
  /// The principal stresses that edge e's particle-stress criterion reads at u: one (the pair's
  /// Eq. 29 mean) for the particle measures, one per triangle for `element`.
  int edge_principal(int e, const std::vector<double>& particle, const std::vector<double>& ts,
                     Eigen::Vector3d out[2]) const;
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
  std::vector<BreakRecord> breaks_;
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
  bool cst_exact_ = false; ///< the calibration equals the CST (exact)
  mutable ContactSet contacts_;
  std::vector<int> intact_edges_; ///< per particle
  std::vector<double> radius_;    ///< half the shortest initial bond of each particle
  std::vector<double> volume_;    ///< t * sum of A/3 over the particle's triangles
  // The fused step: triangles of each particle in increasing order (the summation order of
  // average_to_particles), the stresses of the last force pass and the check's scratch.
  std::vector<int> particle_tri_begin_, particle_tri_;
  std::vector<int> particle_edge_begin_, particle_edge_; ///< edges of each particle, increasing
  bool emit_stress_ = false;            ///< the force pass writes the intact triangles' stresses
  mutable std::vector<double> ts_, s_;  ///< triangle and particle stresses (3 each)
  mutable std::vector<char> candidate_; ///< per particle: near its criterion (may_fail_at_a_mean)
  std::vector<double> area_;            ///< per triangle [m^2] (contiguous for the gather)
  mutable std::vector<std::vector<std::pair<int, FailureMode>>> failing_by_thread_;
  mutable std::vector<std::vector<int>> candidates_by_thread_;
  mutable std::vector<char> tri_flag_; ///< per triangle: near its criterion (the wide screen)
  mutable std::vector<int> block_flagged_; ///< per block of the force pass: its flagged triangles
  MeanScreen screen_;                      ///< Eq. 30-31's screen of settings_.strength
  mutable std::vector<int> screened_; ///< the sparse screen's particles (list_screened_particles)
  mutable std::vector<char> mark_;    ///< per particle: 0, or its mark in screened_
};

} // namespace psm::spring

#pragma once
// The particle-spring system with failure (paper sections 2.4-2.5): the elastic SpringModel for
// the intact triangles (its fast kernels untouched), plus what failure adds, modelled only where
// the scene has it, each part in its own class:
//  - EdgeTopology (edge_topology.h): the edges, numbered in order of first appearance in the
//    Hilbert-ordered triangle list, and what each particle and triangle touches;
//  - BreakageState (breakage_state.h): the broken edges and the damaged triangles (one using a
//    broken edge), which leave the fast path (their data there is zeroed) and keep only the
//    conventional springs of their intact edges (Fig. 7);
//  - CoulombPairs (coulomb_pairs.h): a broken edge follows the Coulomb law of Eq. 33 for good;
//  - ContactSet (contact.h): a particle whose edges have all failed joins the contact search;
//  - StressRecovery (particle_stress.h) and FailureCheck (failure_check.h): the stresses the
//    criterion reads and the check of every intact edge against it.
// Breakage rule (deterministic): after each step every intact edge is checked against the state
// at the end of the step; all edges that fail break together, in edge order, and stresses are
// not updated within the step. The same run gives the same crack pattern for any thread count.
#include "solver/failure/breakage_state.h"
#include "solver/failure/contact.h"
#include "solver/failure/coulomb_pairs.h"
#include "solver/failure/edge_topology.h"
#include "solver/failure/failure_check.h"
#include "solver/failure/failure_criteria.h"
#include "solver/failure/failure_output.h"
#include "solver/failure/failure_settings.h"
#include "solver/failure/particle_stress.h"
#include "solver/model/spring_model.h"

#include <vector>

namespace psm::solver {

class FailureModel : public ForceOperator, private SpringModel::TriangleHook {
public:
  FailureModel(const mesh::Mesh& mesh, const model::Material& material, double thickness,
               StiffnessSource source, ForceKernel kernel, FailureSettings settings);
  FailureModel(const FailureModel&) = delete; // the parts refer to each other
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
  void set_pair_law(PairLaw law) { settings_.pair_law = law; }
  const EdgeTopology& topology() const { return topology_; }
  const BreakageState& state() const { return state_; }
  const CoulombPairs& pairs() const { return pairs_; }
  CoulombPairs& pairs() { return pairs_; } ///< the event-driven driver settles has_slid
  const StressRecovery& stresses() const { return stresses_; }
  const FailureCheck& check() const { return check_; }
  const ContactSet& contacts() const { return contacts_; }

  /// Checks every intact edge at u (the breakage rule at the top of this file) and breaks those
  /// that fail; returns how many.
  int update_failure(const double* u);
  /// The same check and breaks as update_failure(u), for a u at which the forces were the last
  /// ones evaluated (the explicit driver, right after a step): the intact triangles' stresses
  /// come from that force pass, the rest runs on the thread team; bitwise the same result.
  int update_failure_after_forces(const double* u);
  /// The check of update_failure_after_forces(u), but of the failing edges only the most critical
  /// breaks: the smallest load factor of FailureCheck::edge_factors at u (ties: the lowest edge
  /// index within 1e-9, model::critical_event, as the event-driven driver); returns 0 or 1.
  int break_most_critical_after_forces(const double* u);
  /// Breaks edge e in mode m (nothing if it is broken): its pair follows Eq. 33, its triangles
  /// are damaged, a particle left without an intact edge joins the contact search.
  void break_edge(int e, FailureMode mode);

private:
  /// SpringModel::TriangleHook: damaged triangle t (its remaining springs) and the broken pairs
  /// whose first triangle it is (each pair's Eq. 33 state is advanced by one triangle only).
  void triangle_forces(int t, const double* u, double fe[6]) const override;
  /// SpringModel::TriangleHook: FailureCheck::screen_block.
  void stresses_written(int t0, int t1, const double* stress) const override;
  int break_all(const FailingEdges& failing);
  /// The failing edges at u (into failing_), by the check update_failure_after_forces uses.
  void find_failing_after_forces(const double* u);

  SpringModel elastic_;
  FailureSettings settings_;
  EdgeTopology topology_;
  BreakageState state_;
  mutable CoulombPairs pairs_; ///< the force pass advances the pairs' Eq. 33 state
  StressRecovery stresses_;
  FailureCheck check_;
  mutable ContactSet contacts_; ///< the force pass advances the contacts' tangential history
  FailingEdges failing_;        ///< update_failure's scratch
};

} // namespace psm::solver

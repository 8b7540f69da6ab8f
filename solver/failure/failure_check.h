#pragma once
// The breakage criterion check of a failure scene (docs/failure.md): every intact edge against
// the conventional criterion (Eq. 18) or the particle-stress criterion (Eq. 29-31) at a state u,
// the load factors at which the edges meet it (event-driven), and the fused check after a force
// pass: the pass writes the intact triangles' stresses and screens them block by block
// (screen_block), the check then screens the particles and checks only the edges of those near
// their criterion (Eq. 30-31 are convex in the stress), the same edges in the same order as the
// check of every edge.
#include "solver/failure/breakage_state.h"
#include "solver/failure/edge_topology.h"
#include "solver/failure/failure_settings.h"
#include "solver/failure/particle_stress.h"

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace psm::solver {

/// The edges that fail at a state, in edge order.
using FailingEdges = std::vector<std::pair<int, FailureMode>>;

class FailureCheck {
public:
  /// use_threads: the fused check runs on a thread team; emit_stress: the force pass writes the
  /// intact triangles' stresses to force_pass_stresses() and screens them (screen_block).
  FailureCheck(const EdgeTopology& topology, const BreakageState& state,
               const StressRecovery& stresses, const FailureSettings& settings, bool use_threads,
               bool emit_stress);

  /// Conventional (normal, tangential) spring force of edge e, tension positive (Eq. 18's input).
  void conventional_forces(int e, const double* u, double& fn, double& fs) const;
  /// Every intact edge that fails at u (the unfused reference).
  void failing_edges(const double* u, FailingEdges& failing) const;
  /// The same edges for a u at which the forces were the last ones evaluated (the fused check):
  /// the intact triangles' stresses come from that force pass, the rest runs on the thread team.
  void failing_edges_after_forces(const double* u, FailingEdges& failing) const;
  /// For an event-driven step: the load factor at which each intact edge meets the criterion if
  /// every quantity is lambda times its value at u (infinity for broken edges).
  std::vector<CriticalFactor> edge_factors(const double* u) const;

  /// Where the force pass writes the intact triangles' stresses (nullptr: it writes none).
  double* force_pass_stresses() const { return emit_stress_ ? ts_.data() : nullptr; }
  /// The wide screen of the force pass's block [t0, t1) of intact triangles, while their
  /// stresses ts are in cache (the fused check's first stage).
  void screen_block(int t0, int t1, const double* ts) const;

private:
  /// The criterion of intact edge e at u (s, ts: the particle and triangle stresses it reads).
  FailureMode edge_check(int e, const double* u, const std::vector<double>& s,
                         const std::vector<double>& ts) const;
  /// The principal stresses that edge e's particle-stress criterion reads at u: one (the pair's
  /// Eq. 29 mean) for the particle measures, one per triangle for `element`.
  int edge_principal(int e, const std::vector<double>& particle, const std::vector<double>& ts,
                     Eigen::Vector3d out[2]) const;
  // The stages of failing_edges_after_forces, called by each thread of its team.
  void screen_triangles(const double* u, bool screened, int& n_flagged) const;
  void screen_particles(int n_flagged, std::vector<int>& candidates) const;
  void check_candidate_edges(const double* u, const std::vector<int>& candidates,
                             FailingEdges& failing) const;
  bool particle_stress_screened(int p, const MeanScreen& screen, bool intact_only) const;
  void list_screened_particles() const;

  const EdgeTopology& topology_;
  const BreakageState& state_;
  const StressRecovery& stresses_;
  const FailureSettings& settings_;
  bool use_threads_;
  bool emit_stress_;
  MeanScreen screen_; ///< Eq. 30-31's screen of settings_.strength
  // The fused check's scratch: the stresses of the last force pass (triangles, particles: 3
  // each), the screens' flags and lists, each thread's findings.
  mutable std::vector<double> ts_, s_;
  mutable std::vector<char> candidate_; ///< per particle: near its criterion (may_fail_at_a_mean)
  mutable std::vector<char> tri_flag_;  ///< per triangle: near its criterion (the wide screen)
  mutable std::vector<int> block_flagged_; ///< per block of the force pass: its flagged triangles
  mutable std::vector<int> screened_; ///< the sparse screen's particles (list_screened_particles)
  mutable std::vector<char> mark_;    ///< per particle: 0, or its mark in screened_
  mutable std::vector<FailingEdges> failing_by_thread_;
  mutable std::vector<std::vector<int>> candidates_by_thread_;
};

} // namespace psm::solver

#pragma once
// The breakage state of a failure scene (paper section 2.4, Fig. 7): which edges are broken, in
// which mode and order; which triangles are damaged (use a broken edge) and the springs they
// still carry: only the conventional springs of their intact edges, negative ones of the exact
// calibration (obtuse angles) clamped at 0; how many intact edges each particle has left. An
// edge never heals and never breaks twice.
#include "solver/failure/edge_topology.h"
#include "solver/failure/failure_criteria.h"
#include "solver/model/spring_model.h"

#include <vector>

namespace psm::solver {

/// A broken edge, in the order the edges broke.
struct BreakRecord {
  int edge = -1;
  FailureMode mode = FailureMode::none;
};

class BreakageState {
public:
  /// Every edge intact; the triangles carry the springs of elastic's calibration.
  BreakageState(const EdgeTopology& topology, const SpringModel& elastic);

  bool is_broken(int e) const { return broken_[e] != 0; }
  FailureMode mode(int e) const { return mode_[e]; }
  int n_broken() const { return static_cast<int>(breaks_.size()); }
  /// The edges broken so far, in the order they broke.
  const std::vector<BreakRecord>& breaks() const { return breaks_; }
  bool is_damaged(int t) const { return damaged_index_[t] >= 0; }
  /// Triangle t's place in the order of damage (damaged_triangle's k), or -1 while intact.
  int damaged_index(int t) const { return damaged_index_[t]; }
  int n_damaged() const { return static_cast<int>(damaged_.size()); }
  int damaged_triangle(int k) const { return damaged_[k].triangle; } ///< in order of damage
  /// The 6x6 stiffness of damaged triangle t (its current springs).
  const Matrix6& damaged_stiffness(int t) const { return damaged_[damaged_index_[t]].k; }
  /// The calibration's springs of triangle t.
  const TriangleSprings& calibrated_springs(int t) const { return springs0_[t]; }
  /// The springs triangle t carries now: the calibration's while intact; once damaged, only the
  /// conventional springs of its intact edges (clamped at >= 0).
  TriangleSprings current_springs(int t) const;
  /// The 6x6 stiffness of current_springs(t).
  Matrix6 triangle_stiffness(int t) const {
    return is_damaged(t) ? damaged_stiffness(t) : stiffness(springs0_[t]);
  }

  /// Marks edge e broken in mode m; false (and no change) if it already is.
  bool mark_broken(int e, FailureMode m);
  /// Recomputes the stiffness of triangle t after one of its edges broke; true if t was intact.
  bool damage_triangle(int t);
  /// Particle p loses one intact edge; true if it has none left.
  bool lose_edge(int p) { return --intact_edges_[p] == 0; }

private:
  const EdgeTopology& topology_;
  std::vector<TriangleSprings> springs0_; ///< the calibration's springs of every triangle
  std::vector<char> broken_;
  std::vector<FailureMode> mode_;
  std::vector<BreakRecord> breaks_;
  std::vector<int> damaged_index_; ///< per triangle: index into damaged_, or -1
  struct Damaged {
    int triangle;
    Matrix6 k;
  };
  std::vector<Damaged> damaged_;
  std::vector<int> intact_edges_; ///< per particle
};

} // namespace psm::solver

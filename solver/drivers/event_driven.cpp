#include "solver/drivers/event_driven.h"

#include "solver/integrators/updatable_cholesky.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace psm::solver {

namespace {

/// The tie to the ground of every free dof, relative to its intact diagonal stiffness.
constexpr double kGroundTie = 1e-12;
/// A pair that changed its springs this many times in one event is held (see solve()).
constexpr int kMaxFlips = 4;
/// More pair changes than this in one solve are applied by a fresh factorization, not by rank
/// updates (measured: a rank-two update of a pair costs about 1/50 of a factorization).
constexpr size_t kMaxPairUpdates = 32;
/// A reference state this many times larger than the first is a mechanism held only by the
/// ground ties (1e-12: a free mode moves ~1e12 times more than a supported one): collapse.
constexpr double kCollapseGrowth = 1e6;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The stages of the driver over one model; run() is the event loop.
class EventDriver {
public:
  EventDriver(FailureModel& model, const model::Constraints& c, const std::vector<double>& f_ext,
              const EventDrivenOptions& opt);
  EventDrivenResult run();

private:
  void setup_system(const model::Constraints& c);
  void assemble_system();
  void factorize();
  /// K += dk on the global dofs `dofs`: the full matrix and, on the free dofs, the factor
  /// (unless `factor` is false: the caller factorizes afresh).
  void add_block(const std::vector<int>& dofs, const Eigen::MatrixXd& dk, bool factor = true);
  /// A broken pair in the system: its springs in K, normal kn and tangential ks (closed) or none
  /// (open); and, sliding, the part of its friction fn tan(psi) that K does not carry,
  /// fs - ks ds, a load on the right-hand side (K stays symmetric).
  struct PairSprings {
    double kn = 0.0, kt = 0.0;
    double fs = 0.0; ///< sliding: the friction force minus ks ds (not in K)
    bool slip = false;
    bool same_springs(const PairSprings& o) const { return kn == o.kn && kt == o.kt; }
  };
  /// Broken pair k at state u (Eq. 33 in total form), has_slid settled.
  /// `held`: the pair keeps ks in K also when it slides (the initial-stiffness form).
  PairSprings pair_springs(int k, const std::vector<double>& u, bool held = false);
  /// The sliding pairs' friction not carried by K, as internal forces (b: +fs t, a: -fs t).
  std::vector<double> friction_forces() const;
  /// The stiffness block of broken pair k with springs s on its dofs (ax, ay, bx, by).
  Eigen::Matrix4d pair_block(int k, const PairSprings& s, std::vector<int>& dofs) const;
  /// The reference state of the current damage, its pairs settled; returns the solves needed.
  long solve(long event);
  double curve_force() const;
  /// The internal force on dof d at u_ (K u plus the broken pairs' friction `fric`).
  double internal_force(int d, const std::vector<double>& fric) const;
  /// The reactions of opt_.reaction_dofs at u_ (the reference state, load factor 1).
  std::vector<double> reactions() const;
  double curve_displacement() const;
  /// The reference state of event `event` at curve displacement d_ref and force f_ref shows a
  /// mechanism: the damage left the specimen carrying no load (a block sliding on a
  /// through-going band steeper than psi, or a piece cut free). u_scale: the largest
  /// displacement of the first (intact) reference state, set at event 1; throws there if the
  /// intact system gives no finite, non-zero displacement.
  bool collapsed(long event, double d_ref, double f_ref, double& u_scale) const;
  void break_edge(int e, FailureMode mode);

  FailureModel& model_;
  const std::vector<double>& f_ext_;
  const EventDrivenOptions& opt_;
  int n_ = 0;
  std::vector<int> free_index_;   ///< global dof -> free dof, or -1 (prescribed)
  std::vector<int> free_dofs_;    ///< free dof -> global
  std::vector<double> u0_;        ///< the prescribed displacements at load factor 1
  std::vector<double> ground_;    ///< per free dof
  Eigen::SparseMatrix<double> k_; ///< all dofs, symmetric, the current damage and pair states
  UpdatableCholesky factor_;
  std::vector<PairSprings> pair_springs_; ///< per broken pair of the model, as in k_
  std::vector<double> u_;                 ///< the reference state
  double sign_ = 1.0;
  long n_refactor_fallbacks_ = 0; ///< downdates replaced by a factorization (the result's count)
};

EventDriver::EventDriver(FailureModel& model, const model::Constraints& c,
                         const std::vector<double>& f_ext, const EventDrivenOptions& opt)
    : model_(model), f_ext_(f_ext), opt_(opt) {
  setup_system(c);
  assemble_system();
  factorize();
}

void EventDriver::setup_system(const model::Constraints& c) {
  if (!(opt_.duration > 0.0))
    throw std::invalid_argument("the event-driven driver needs loading.duration > 0");
  if (opt_.curve_dofs.empty())
    throw std::invalid_argument("the event-driven driver needs curve dofs");
  if (model_.state().n_broken() > 0)
    throw std::invalid_argument("the model already has broken edges");
  n_ = model_.n_dofs();
  free_index_.assign(n_, 0);
  u0_.assign(n_, 0.0);
  double moving = 0.0;
  for (size_t k = 0; k < c.dofs.size(); ++k) {
    if (c.values[k] != 0.0)
      throw std::invalid_argument(
          "the event-driven driver scales the loading by a factor: prescribed displacements must "
          "start at 0 (ux/uy = 0, or vx/vy)");
    free_index_[c.dofs[k]] = -1;
    const double v = k < c.velocities.size() ? c.velocities[k] : 0.0;
    u0_[c.dofs[k]] = v * opt_.duration;
    moving += std::abs(v);
  }
  double loads = 0.0;
  for (double f : f_ext_)
    loads += std::abs(f);
  if (moving == 0.0 && loads == 0.0)
    throw std::invalid_argument("the event-driven driver needs a moving boundary (vx/vy) or loads");
  for (int i = 0; i < n_; ++i)
    if (free_index_[i] == 0)
      free_index_[i] = static_cast<int>(free_dofs_.size()), free_dofs_.push_back(i);
  double v_sum = 0.0;
  for (int d : opt_.curve_dofs)
    v_sum += u0_[d];
  sign_ = v_sum < 0.0 ? -1.0 : 1.0;
  u_.assign(n_, 0.0);
}

void EventDriver::assemble_system() {
  const SpringModel& m = model_.elastic();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(36 * static_cast<size_t>(m.n_triangles()));
  for (int t = 0; t < m.n_triangles(); ++t) {
    const Matrix6 k = model_.state().triangle_stiffness(t);
    const std::array<int, 3>& tri = m.triangle(t);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        triplets.emplace_back(2 * tri[i / 2] + i % 2, 2 * tri[j / 2] + j % 2, k(i, j));
  }
  k_.resize(n_, n_);
  k_.setFromTriplets(triplets.begin(), triplets.end());
  k_.makeCompressed();
  ground_.assign(free_dofs_.size(), 0.0);
  for (size_t f = 0; f < free_dofs_.size(); ++f)
    ground_[f] = kGroundTie * k_.coeff(free_dofs_[f], free_dofs_[f]);
}

void EventDriver::factorize() {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(k_.nonZeros()));
  for (int col = 0; col < n_; ++col) {
    const int fc = free_index_[col];
    if (fc < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(k_, col); it; ++it) {
      const int fr = free_index_[it.row()];
      if (fr >= fc) triplets.emplace_back(fr, fc, it.value() + (fr == fc ? ground_[fc] : 0.0));
    }
  }
  Eigen::SparseMatrix<double> kff(static_cast<int>(free_dofs_.size()),
                                  static_cast<int>(free_dofs_.size()));
  kff.setFromTriplets(triplets.begin(), triplets.end());
  if (factor_.n_factorizations() == 0)
    factor_.factorize(kff);
  else
    factor_.refactorize(kff); // the pattern of k_ never changes: the analysis is kept
}

void EventDriver::add_block(const std::vector<int>& dofs, const Eigen::MatrixXd& dk, bool factor) {
  std::vector<int> local, index;
  for (size_t i = 0; i < dofs.size(); ++i) {
    for (size_t j = 0; j < dofs.size(); ++j)
      if (dk(i, j) != 0.0) k_.coeffRef(dofs[i], dofs[j]) += dk(i, j);
    if (free_index_[dofs[i]] >= 0)
      local.push_back(static_cast<int>(i)), index.push_back(free_index_[dofs[i]]);
  }
  if (!factor) return;
  Eigen::MatrixXd sub(local.size(), local.size());
  for (size_t i = 0; i < local.size(); ++i)
    for (size_t j = 0; j < local.size(); ++j)
      sub(i, j) = dk(local[i], local[j]);
  try {
    factor_.modify(index, sub);
  } catch (const std::runtime_error&) {
    // A downdate that round-off left not positive definite (a particle freed to its ground
    // tie): factorize the matrix afresh, which k_ holds exactly.
    factorize();
    ++n_refactor_fallbacks_;
  }
}

EventDriver::PairSprings EventDriver::pair_springs(int k, const std::vector<double>& u, bool held) {
  const CoulombPairs::PairView p = model_.pairs().view(k);
  double dn, ds;
  relative_displacement(model_.topology().edge(p.edge), u.data(), dn, ds);
  bool slid = p.has_slid;
  const TotalCoulomb c = coulomb_total(dn, ds, p.kn, p.ks, model_.settings().strength, slid);
  if (slid != p.has_slid) model_.pairs().set_has_slid(k, slid);
  switch (c.state) {
  case PairState::open:
    return {};
  case PairState::stick:
    return {p.kn, p.ks};
  case PairState::slip:                                           // Eq. 33: F_s = F_n tan(psi)
    if (held) return {p.kn, p.ks, c.forces.fs - p.ks * ds, true}; // K carries ks ds
    return {p.kn, 0.0, c.forces.fs, true};
  }
  return {};
}

Eigen::Matrix4d EventDriver::pair_block(int k, const PairSprings& s, std::vector<int>& dofs) const {
  const Edge& e = model_.topology().edge(model_.pairs().view(k).edge);
  dofs = {2 * e.a, 2 * e.a + 1, 2 * e.b, 2 * e.b + 1};
  const Eigen::Vector2d n(e.ex, e.ey), t(-e.ey, e.ex);
  const Eigen::Matrix2d rel = s.kn * n * n.transpose() + s.kt * t * t.transpose(); // on u_b - u_a
  Eigen::Matrix4d b;
  b << rel, -rel, -rel, rel;
  return b;
}

std::vector<double> EventDriver::friction_forces() const {
  std::vector<double> f(static_cast<size_t>(n_), 0.0);
  for (int k = 0; k < model_.pairs().size(); ++k) {
    const PairSprings& s = pair_springs_[k];
    if (!s.slip) continue;
    const Edge& e = model_.topology().edge(model_.pairs().view(k).edge);
    const double tx = -e.ey, ty = e.ex;
    f[2 * e.b] += s.fs * tx, f[2 * e.b + 1] += s.fs * ty;
    f[2 * e.a] -= s.fs * tx, f[2 * e.a + 1] -= s.fs * ty;
  }
  return f;
}

double EventDriver::internal_force(int d, const std::vector<double>& fric) const {
  double f = 0.0;
  for (Eigen::SparseMatrix<double>::InnerIterator it(k_, d); it; ++it)
    f += it.value() * u_[it.row()]; // the internal force on dof d (column d = row d)
  return f + fric[d];
}

double EventDriver::curve_force() const {
  const std::vector<double> fric = friction_forces();
  double f = 0.0;
  for (int d : opt_.curve_dofs) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(k_, d); it; ++it)
      f += it.value() * u_[it.row()]; // the internal force on the curve dof (column d = row d)
    f += fric[d];
  }
  return sign_ * f;
}

std::vector<double> EventDriver::reactions() const {
  const std::vector<double> fric = friction_forces();
  std::vector<double> r;
  for (const std::vector<int>& group : opt_.reaction_dofs) {
    double sum = 0.0;
    for (int d : group)
      sum += internal_force(d, fric) - f_ext_[d]; // f_int = f_ext + r
    r.push_back(sum);
  }
  return r;
}

double EventDriver::curve_displacement() const {
  double d = 0.0;
  for (int c : opt_.curve_dofs)
    d += u_[c];
  return sign_ * d / static_cast<double>(opt_.curve_dofs.size());
}

long EventDriver::solve(long event) {
  const int n_free = static_cast<int>(free_dofs_.size());
  const Eigen::Map<const Eigen::VectorXd> u0(u0_.data(), n_);
  std::vector<double> u_prev;
  std::vector<int> flips(static_cast<size_t>(model_.pairs().size()), 0);
  std::vector<bool> held(static_cast<size_t>(model_.pairs().size()), false);
  for (long it = 1; it <= opt_.max_pair_iterations; ++it) {
    // K_ff u_f = f - K_fp u_p - f_friction: u0_ holds the prescribed values only; the friction
    // of the sliding pairs is that of the previous solve (a fixed point on the friction forces).
    const Eigen::VectorXd ku0 = k_ * u0;
    const std::vector<double> fric = friction_forces();
    Eigen::VectorXd rhs(n_free);
    for (int f = 0; f < n_free; ++f)
      rhs[f] = f_ext_[free_dofs_[f]] - ku0[free_dofs_[f]] - fric[free_dofs_[f]];
    const Eigen::VectorXd x = factor_.solve(rhs);
    u_ = u0_;
    for (int f = 0; f < n_free; ++f)
      u_[free_dofs_[f]] = x[f];
    // Settle the pairs at this state. A sliding pair has no tangential spring and carries its
    // friction fn tan(psi) as a load on the next right-hand side (a fixed point on the friction
    // forces; K stays symmetric and updatable, and a band that slides through the specimen
    // leaves K singular but for the ground ties: a collapse, found by run()). A pair whose
    // sliding the last friction reversed, or that kept sticking and sliding, is held: it keeps
    // ks in K also while it slides and carries fs - ks ds as the load (a return mapping from the
    // elastic trial, the initial-stiffness method: no overshoot). A pair that keeps opening and
    // closing is held closed without friction (grazing).
    bool springs_changed = false;
    std::vector<std::pair<int, PairSprings>> changes;
    for (int k = 0; k < model_.pairs().size(); ++k) {
      PairSprings now = pair_springs(k, u_, held[k]);
      const PairSprings& was = pair_springs_[k];
      if (!held[k] && was.slip && now.slip && (now.fs > 0.0) != (was.fs > 0.0)) {
        held[k] = true; // the last friction reversed the sliding: return-map it from now on
        now = pair_springs(k, u_, true);
      }
      if (!now.same_springs(was) && ++flips[k] > kMaxFlips) {
        if (now.kn == 0.0 || was.kn == 0.0)
          now = {model_.pairs().view(k).kn, 0.0, 0.0, false}; // grazing: closed, no friction
        else if (!held[k])
          held[k] = true, now = pair_springs(k, u_, true);
      }
      if (!now.same_springs(was)) {
        springs_changed = true;
        changes.emplace_back(k, now);
      } else {
        pair_springs_[k].fs = now.fs, pair_springs_[k].slip = now.slip;
      }
    }
    // Few changes: rank updates of the factor; many: a fresh factorization is cheaper.
    const bool update = changes.size() <= kMaxPairUpdates;
    for (const auto& [k, now] : changes) {
      std::vector<int> dofs;
      const Eigen::Matrix4d before = pair_block(k, pair_springs_[k], dofs);
      add_block(dofs, pair_block(k, now, dofs) - before, update);
      pair_springs_[k] = now;
    }
    if (!update && !changes.empty()) factorize();
    // Converged when the springs stay and the state (so the friction) stops moving.
    double du = 0.0, umax = 0.0;
    for (double v : u_)
      umax = std::max(umax, std::abs(v));
    if (!u_prev.empty())
      for (int i = 0; i < n_; ++i)
        du = std::max(du, std::abs(u_[i] - u_prev[i]));
    bool sliding = false;
    for (const PairSprings& ps : pair_springs_)
      sliding = sliding || ps.slip;
    if (!springs_changed && (!sliding || (!u_prev.empty() && du <= opt_.pair_tolerance * umax)))
      return it;
    u_prev = u_;
  }
  std::ostringstream msg;
  msg << "event-driven driver: at event " << event << " the broken pairs (Eq. 33) did not settle "
      << "after solver.event_driven.max_pair_iterations = " << opt_.max_pair_iterations
      << " solves (pairs opening and closing, or sliding that does not converge)";
  throw std::runtime_error(msg.str());
}

void EventDriver::break_edge(int e, FailureMode mode) {
  const Edge& ed = model_.topology().edge(e);
  std::vector<int> dofs; // the dofs of the edge's triangles
  for (int t : ed.tri)
    if (t >= 0)
      for (int p : model_.elastic().triangle(t))
        for (int c = 0; c < 2; ++c)
          if (std::find(dofs.begin(), dofs.end(), 2 * p + c) == dofs.end())
            dofs.push_back(2 * p + c);
  const auto position = [&](int dof) {
    return static_cast<int>(std::find(dofs.begin(), dofs.end(), dof) - dofs.begin());
  };
  Eigen::MatrixXd dk = Eigen::MatrixXd::Zero(dofs.size(), dofs.size());
  const auto scatter = [&](int t, const Matrix6& k, double sign) {
    const std::array<int, 3>& tri = model_.elastic().triangle(t);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        dk(position(2 * tri[i / 2] + i % 2), position(2 * tri[j / 2] + j % 2)) += sign * k(i, j);
  };
  for (int t : ed.tri)
    if (t >= 0) scatter(t, model_.state().triangle_stiffness(t), -1.0);
  model_.break_edge(e, mode);
  for (int t : ed.tri)
    if (t >= 0) scatter(t, model_.state().triangle_stiffness(t), 1.0);
  // The new broken pair starts with the springs the current (homogeneous) reference state gives.
  const int k = model_.pairs().size() - 1;
  pair_springs_.push_back(pair_springs(k, u_));
  std::vector<int> pdofs;
  const Eigen::Matrix4d pb = pair_block(k, pair_springs_.back(), pdofs);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      dk(position(pdofs[i]), position(pdofs[j])) += pb(i, j);
  add_block(dofs, dk);
}

bool EventDriver::collapsed(long event, double d_ref, double f_ref, double& u_scale) const {
  double u_max = 0.0;
  bool finite = std::isfinite(d_ref) && std::isfinite(f_ref);
  for (double v : u_)
    u_max = std::max(u_max, std::abs(v)), finite = finite && std::isfinite(v);
  if (event == 1) {
    if (!finite || !(u_max > 0.0))
      throw std::runtime_error("event-driven driver: the intact system gives no finite, "
                               "non-zero displacement (a mechanism, or no loading)");
    u_scale = u_max;
    return false;
  }
  return !finite || u_max > kCollapseGrowth * u_scale;
}

EventDrivenResult EventDriver::run() {
  const auto t0 = Clock::now();
  EventDrivenResult r;
  const std::vector<double> no_reactions(opt_.reaction_dofs.size(), 0.0);
  r.curve.push_back({0, 0.0, 0.0, 0.0, 0, no_reactions});
  io::FirstPeak first_peak; // the first peak: the largest force up to the first drop
  first_peak.add(r.curve.front());
  double largest_force = 0.0; // stop_after_drop: below that fraction of the largest force
  long largest_event = 0;
  std::vector<double> r_ref; // the reference state's reactions, scaled like its force
  const auto point = [&](long step, double lambda, double d, double f) {
    io::CurvePoint p{step,
                     lambda * opt_.duration,
                     lambda * d,
                     lambda * f,
                     static_cast<long>(model_.state().n_broken()),
                     r_ref};
    for (double& x : p.reactions)
      x *= lambda;
    return p;
  };
  double u_scale = 0.0; // the largest displacement of the first (intact) reference state
  for (long event = 1;; ++event) {
    r.max_pair_iterations = std::max(r.max_pair_iterations, solve(event));
    const double d_ref = curve_displacement(), f_ref = curve_force();
    r_ref = reactions();
    if (collapsed(event, d_ref, f_ref, u_scale)) {
      // The curve ends with force 0 at the last event's displacement.
      const io::CurvePoint& last = r.curve.back();
      r.curve.push_back({event, last.time, last.displacement, 0.0,
                         static_cast<long>(model_.state().n_broken()), no_reactions});
      r.stop_reason = "collapse";
      break;
    }
    const std::vector<CriticalFactor> factors = model_.check().edge_factors(u_.data());
    const std::size_t e = critical_edge(factors);
    if (e == factors.size() ||
        factors[e].factor > 1.0) { // nothing breaks before the end of loading
      r.curve.push_back(point(event, 1.0, d_ref, f_ref));
      r.u = u_;
      r.stop_reason = e == factors.size() ? "no-more-events" : "end-of-loading";
      break;
    }
    const double lam = factors[e].factor;
    const io::CurvePoint p = point(event, lam, d_ref, f_ref);
    r.curve.push_back(p);
    r.events.push_back(
        {event, p.time, lam, p.displacement, p.force, static_cast<int>(e), factors[e].mode});
    if (first_peak.add(p) &&
        first_peak.peak().step == event) { // the curve's peak (io::curve_stats)
      r.peak_force = p.force, r.peak_displacement = p.displacement, r.peak_event = event;
      r.time_to_peak_seconds = seconds_since(t0);
    }
    if (p.force > largest_force) largest_force = p.force, largest_event = event;
    r.u = u_;
    for (double& v : r.u)
      v *= lam;
    if (opt_.stop_after_drop > 0.0 && event > largest_event &&
        p.force < opt_.stop_after_drop * largest_force) { // as the explicit driver's rule
      r.stop_reason = "drop";
      break;
    }
    if (event >= opt_.max_events) {
      r.stop_reason = "max-events";
      break;
    }
    break_edge(static_cast<int>(e), factors[e].mode);
    if (event % opt_.refactor_interval == 0) factorize();
  }
  r.n_factorizations = factor_.n_factorizations();
  r.n_refactor_fallbacks = n_refactor_fallbacks_;
  r.n_rank_one = factor_.n_rank_one();
  r.seconds = seconds_since(t0);
  return r;
}

} // namespace

EventDrivenResult run_event_driven(FailureModel& model, const model::Constraints& constraints,
                                   const std::vector<double>& f_ext,
                                   const EventDrivenOptions& options) {
  if (options.max_events < 1 || options.refactor_interval < 1 || options.max_pair_iterations < 1 ||
      !(options.pair_tolerance > 0.0))
    throw std::invalid_argument("event-driven driver: bad options");
  model.set_pair_law(PairLaw::total);
  EventDriver driver(model, constraints, f_ext, options);
  return driver.run();
}

} // namespace psm::solver

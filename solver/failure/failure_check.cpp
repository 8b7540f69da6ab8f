#include "solver/failure/failure_check.h"

#include "solver/model/spring_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

namespace psm::solver {

FailureCheck::FailureCheck(const EdgeTopology& topology, const BreakageState& state,
                           const StressRecovery& stresses, const FailureSettings& settings,
                           bool use_threads, bool emit_stress)
    : topology_(topology), state_(state), stresses_(stresses), settings_(settings),
      use_threads_(use_threads), emit_stress_(emit_stress), screen_(settings.strength) {
  const int n_tri = topology.n_triangles(), n_pts = topology.n_particles();
  ts_.assign(3 * static_cast<size_t>(n_tri), 0.0);
  s_.assign(3 * static_cast<size_t>(n_pts), 0.0);
  candidate_.assign(n_pts, 1);
  mark_.assign(n_pts, 0);
  tri_flag_.assign(n_tri, 0);
  block_flagged_.assign((n_tri + SpringModel::kBlock - 1) / SpringModel::kBlock, 0);
}

void FailureCheck::conventional_forces(int e, const double* u, double& fn, double& fs) const {
  const Edge& ed = topology_.edge(e);
  fn = fs = 0.0;
  for (int k = 0; k < 2; ++k) {
    const int t = ed.tri[k];
    if (t < 0) continue;
    const int i = ed.pair[k];
    const std::array<int, 3>& tri = topology_.triangle(t);
    const int a = tri[i], b = tri[(i + 1) % 3];
    const SpringPair& p0 = state_.calibrated_springs(t).pair[i];
    const double kn = state_.is_damaged(t) ? std::max(p0.kn, 0.0) : p0.kn;
    const double ks = state_.is_damaged(t) ? std::max(p0.ks, 0.0) : p0.ks;
    const double dux = u[2 * b] - u[2 * a], duy = u[2 * b + 1] - u[2 * a + 1];
    fn += kn * (dux * p0.ex + duy * p0.ey); // conventional normal spring, tension positive
    fs += ks * (dux * p0.nx + duy * p0.ny); // conventional tangential spring
  }
}

int FailureCheck::edge_principal(int e, const std::vector<double>& s, const std::vector<double>& ts,
                                 Eigen::Vector3d out[2]) const {
  const Strength& st = settings_.strength;
  const Edge& ed = topology_.edge(e);
  if (settings_.particle_stress != model::ParticleStress::element) {
    const double sxx = 0.5 * (s[3 * ed.a] + s[3 * ed.b]); // Eq. 29
    const double syy = 0.5 * (s[3 * ed.a + 1] + s[3 * ed.b + 1]);
    const double sxy = 0.5 * (s[3 * ed.a + 2] + s[3 * ed.b + 2]);
    out[0] = principal_stresses(sxx, syy, sxy, st);
    return 1;
  }
  int n = 0;
  for (bool intact : {true, false}) { // the intact triangles; if there are none, the damaged
    for (int t : ed.tri)
      if (t >= 0 && state_.is_damaged(t) != intact)
        out[n++] = principal_stresses(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2], st);
    if (n > 0) break;
  }
  return n;
}

std::vector<CriticalFactor> FailureCheck::edge_factors(const double* u) const {
  const Strength& st = settings_.strength;
  const int n_edges = topology_.n_edges();
  std::vector<CriticalFactor> f(n_edges,
                                {std::numeric_limits<double>::infinity(), FailureMode::none});
  if (settings_.criterion == model::Criterion::conventional) {
    for (int e = 0; e < n_edges; ++e) {
      if (state_.is_broken(e)) continue;
      double fn, fs;
      conventional_forces(e, u, fn, fs);
      f[e] = conventional_factor(fn, fs, topology_.edge(e).contact_area, st);
    }
    return f;
  }
  std::vector<double> ts, s;
  stresses_.criterion_stresses(u, ts, s);
  Eigen::Vector3d p[2];
  for (int e = 0; e < n_edges; ++e) {
    if (state_.is_broken(e)) continue;
    const int n = edge_principal(e, s, ts, p);
    for (int k = 0; k < n; ++k) {
      const CriticalFactor c = particle_stress_factor(p[k], topology_.edge(e).length, st);
      if (c.factor < f[e].factor || (c.factor == f[e].factor && c.mode == FailureMode::tension))
        f[e] = c;
    }
  }
  return f;
}

FailureMode FailureCheck::edge_check(int e, const double* u, const std::vector<double>& s,
                                     const std::vector<double>& ts) const {
  const Strength& st = settings_.strength;
  if (settings_.criterion == model::Criterion::conventional) {
    double fn, fs;
    conventional_forces(e, u, fn, fs);
    return conventional_criterion(fn, fs, topology_.edge(e).contact_area, st); // Eq. 18
  }
  Eigen::Vector3d p[2];
  const int n = edge_principal(e, s, ts, p);
  FailureMode m = FailureMode::none;
  for (int k = 0; k < n && m != FailureMode::tension; ++k) {
    const FailureMode mk =
        particle_stress_criterion(p[k], topology_.edge(e).length, st); // Eq. 30-31
    if (mk != FailureMode::none) m = mk;
  }
  return m;
}

void FailureCheck::failing_edges(const double* u, FailingEdges& failing) const {
  failing.clear();
  std::vector<double> ts, s;
  if (settings_.criterion == model::Criterion::particle_stress)
    stresses_.criterion_stresses(u, ts, s);
  for (int e = 0; e < topology_.n_edges(); ++e) {
    if (state_.is_broken(e)) continue;
    const FailureMode m = edge_check(e, u, s, ts);
    if (m != FailureMode::none) failing.emplace_back(e, m);
  }
}

void FailureCheck::screen_block(int t0, int t1, const double* ts) const {
  const MeanScreen wide = screen_; // a local: no store aliases it
  // The box of the block's stresses: the wide excess is convex, so at most its largest value at
  // the box's eight corners; below 0 there, no triangle of the block is near.
  double lo_xx = INFINITY, lo_yy = INFINITY, lo_xy = INFINITY;
  double hi_xx = -INFINITY, hi_yy = -INFINITY, hi_xy = -INFINITY;
#pragma omp simd reduction(min : lo_xx, lo_yy, lo_xy) reduction(max : hi_xx, hi_yy, hi_xy)
  for (int t = t0; t < t1; ++t) {
    lo_xx = std::min(lo_xx, ts[3 * t]), hi_xx = std::max(hi_xx, ts[3 * t]);
    lo_yy = std::min(lo_yy, ts[3 * t + 1]), hi_yy = std::max(hi_yy, ts[3 * t + 1]);
    lo_xy = std::min(lo_xy, ts[3 * t + 2]), hi_xy = std::max(hi_xy, ts[3 * t + 2]);
  }
  double box = -INFINITY;
  for (int corner = 0; corner < 8; ++corner)
    box = std::max(box, wide.wide_excess(corner & 1 ? hi_xx : lo_xx, corner & 2 ? hi_yy : lo_yy,
                                         corner & 4 ? hi_xy : lo_xy));
  // Below minus the round-off of those eight evaluations (1e-13 of the stresses involved).
  const double size = std::max(-lo_xx, hi_xx) + std::max(-lo_yy, hi_yy) + std::max(-lo_xy, hi_xy);
  int n = 0;
  if (!(box <= -wide.round_off(size))) { // each triangle (a damaged one's stress comes later)
    double excess[SpringModel::kBlock];
#pragma omp simd
    for (int t = t0; t < t1; ++t)
      excess[t - t0] = wide.wide_excess(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
    for (int t = t0; t < t1; ++t) {
      tri_flag_[t] = excess[t - t0] > 0.0 && !state_.is_damaged(t);
      n += tri_flag_[t];
    }
  } else {
    std::fill(tri_flag_.begin() + t0, tri_flag_.begin() + t1, 0);
  }
  block_flagged_[t0 / SpringModel::kBlock] = n;
}

// The mean stress of particle p (average_to_particles as a gather: the same sums in the same,
// triangle, order) and the screen of it.
bool FailureCheck::particle_stress_screened(int p, const MeanScreen& screen,
                                            bool intact_only) const {
  const double* ts = ts_.data();
  const std::span<const int> tris = topology_.particle_triangles(p);
  bool has_intact = false;
  if (intact_only)
    for (int t : tris)
      has_intact = has_intact || !state_.is_damaged(t);
  double sxx = 0.0, syy = 0.0, sxy = 0.0, w = 0.0;
  for (int t : tris) {
    if (intact_only && has_intact && state_.is_damaged(t)) continue; // intact-average
    const double a = topology_.area(t);
    sxx += a * ts[3 * t], syy += a * ts[3 * t + 1], sxy += a * ts[3 * t + 2];
    w += a;
  }
  if (w > 0.0) sxx /= w, syy /= w, sxy /= w;
  double* s = &s_[3 * static_cast<size_t>(p)];
  s[0] = sxx, s[1] = syy, s[2] = sxy;
  return screen.may_fail(sxx, syy, sxy); // the screen (convexity)
}

// The particles whose stress the sparse screen needs: mark 1, a corner of a flagged triangle
// (may be a candidate); mark 2, a neighbour of one (its stress enters an edge's Eq. 29 mean).
void FailureCheck::list_screened_particles() const {
  for (int p : screened_)
    mark_[p] = 0;
  screened_.clear();
  for (int t = 0; t < topology_.n_triangles(); ++t) {
    if (!tri_flag_[t]) continue;
    for (int p : topology_.triangle(t))
      if (mark_[p] != 1) {
        if (mark_[p] == 0) screened_.push_back(p);
        mark_[p] = 1;
      }
  }
  const size_t n_corners = screened_.size();
  for (size_t i = 0; i < n_corners; ++i) {
    const int p = screened_[i];
    for (int e : topology_.particle_edges(p)) {
      const Edge& ed = topology_.edge(e);
      const int q = ed.a == p ? ed.b : ed.a;
      if (mark_[q] == 0) mark_[q] = 2, screened_.push_back(q);
    }
  }
}

// Stage 1: the triangle stresses the check reads and, screened, the wide screen of them; n_flagged
// (shared by the team) sums the flagged triangles.
void FailureCheck::screen_triangles(const double* u, bool screened, int& n_flagged) const {
  const bool particle = settings_.criterion == model::Criterion::particle_stress;
  const int n_tri = topology_.n_triangles(), n_damaged = state_.n_damaged();
  double* ts = ts_.data();
  char* tri_flag = tri_flag_.data();
  const MeanScreen& screen = screen_;
  if (particle && emit_stress_) {
    // The intact triangles' stresses came with the forces, and their screen (screen_block); the
    // damaged ones' spring forces too (FailureModel::triangle_forces).
#pragma omp for schedule(static) reduction(+ : n_flagged)
    for (int k = 0; k < n_damaged; ++k) {
      const int t = state_.damaged_triangle(k);
      stresses_.damaged_stress_after_forces(t, u, ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
      tri_flag[t] = screen.may_fail_wide(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
      n_flagged += tri_flag[t];
    }
    if (screened) {
#pragma omp for schedule(static) reduction(+ : n_flagged)
      for (size_t b = 0; b < block_flagged_.size(); ++b)
        n_flagged += block_flagged_[b];
    }
  } else if (particle) {
#pragma omp for schedule(static)
    for (int t = 0; t < n_tri; ++t)
      stresses_.triangle_stress(t, u, ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
    if (screened) {
      const MeanScreen wide = screen; // a local: the flag stores alias no member of it
#pragma omp for simd schedule(static) reduction(+ : n_flagged)
      for (int t = 0; t < n_tri; ++t) {
        const char f = wide.may_fail_wide(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
        tri_flag[t] = f;
        n_flagged += f;
      }
    }
  }
}

// Stage 2: the particles near their criterion (the candidates), this thread's share of them:
// those of the flagged triangles' corners while few are flagged, else of every particle.
void FailureCheck::screen_particles(int n_flagged, std::vector<int>& candidates) const {
  if (n_flagged == 0) return; // no particle can be a candidate: nothing to check
  const bool intact_only = settings_.particle_stress == model::ParticleStress::intact_average;
  const MeanScreen& screen = screen_;
  char* candidate = candidate_.data();
  if (n_flagged <= settings_.sparse_screen_limit * topology_.n_triangles()) {
#pragma omp single
    list_screened_particles();
    const int n_listed = static_cast<int>(screened_.size());
#pragma omp for schedule(static)
    for (int i = 0; i < n_listed; ++i) {
      const int p = screened_[i];
      const bool may = particle_stress_screened(p, screen, intact_only);
      candidate[p] = mark_[p] == 1 && may; // a neighbour only: no triangle near (convexity)
      if (candidate[p]) candidates.push_back(p);
    }
  } else {
    const int n_pts = topology_.n_particles();
#pragma omp for schedule(static)
    for (int p = 0; p < n_pts; ++p) {
      candidate[p] = particle_stress_screened(p, screen, intact_only);
      if (candidate[p]) candidates.push_back(p);
    }
  }
}

// Stage 3 (after the loops' barrier: every candidate flag and particle stress is written): each
// unbroken edge of a candidate particle, checked once: from its first particle if that one is a
// candidate, else from its second.
void FailureCheck::check_candidate_edges(const double* u, const std::vector<int>& candidates,
                                         FailingEdges& failing) const {
  const char* candidate = candidate_.data();
  for (int p : candidates)
    for (int e : topology_.particle_edges(p)) {
      if (state_.is_broken(e)) continue;
      const Edge& ed = topology_.edge(e);
      if (p != (candidate[ed.a] ? ed.a : ed.b)) continue;
      const FailureMode m = edge_check(e, u, s_, ts_);
      if (m != FailureMode::none) failing.emplace_back(e, m);
    }
}

void FailureCheck::failing_edges_after_forces(const double* u, FailingEdges& failing) const {
  const bool particle = settings_.criterion == model::Criterion::particle_stress;
  const int n_e = topology_.n_edges();
  const int n_parts = use_threads_ ? omp_get_max_threads() : 1;
  failing_by_thread_.resize(n_parts);
  candidates_by_thread_.resize(n_parts);
  // The particle measures screen the edges: only those with a particle near its criterion are
  // checked, found from the candidate particles; and only particles with a triangle near it can
  // be candidates (Eq. 30-31 are convex in the stress: docs/failure.md, "The fused failure step").
  const bool screened = particle && settings_.particle_stress != model::ParticleStress::element;
  int n_flagged = 0;
  failing.clear();
  if (screened && emit_stress_ && state_.n_damaged() == 0) { // the force pass screened them all
    for (int n : block_flagged_)
      n_flagged += n;
    if (n_flagged == 0) return; // no particle can be a candidate: no thread team needed
    n_flagged = 0;
  }
#pragma omp parallel if (use_threads_)
  {
    const int me = omp_get_thread_num();
    FailingEdges& mine = failing_by_thread_[me];
    std::vector<int>& my_candidates = candidates_by_thread_[me];
    mine.clear(), my_candidates.clear();
    screen_triangles(u, screened, n_flagged);
    if (screened) {
      // (every thread sees the reduced n_flagged after the loop's barrier)
      screen_particles(n_flagged, my_candidates);
      check_candidate_edges(u, my_candidates, mine);
    } else {
#pragma omp for schedule(static) nowait
      for (int e = 0; e < n_e; ++e) {
        if (state_.is_broken(e)) continue;
        const FailureMode m = edge_check(e, u, s_, ts_);
        if (m != FailureMode::none) mine.emplace_back(e, m);
      }
    }
  }
  for (const FailingEdges& part : failing_by_thread_)
    failing.insert(failing.end(), part.begin(), part.end());
  // In edge order, whatever the threads and the candidates' order (each edge appears once).
  if (screened)
    std::sort(failing.begin(), failing.end(),
              [](const std::pair<int, FailureMode>& a, const std::pair<int, FailureMode>& b) {
                return a.first < b.first;
              });
}

} // namespace psm::solver

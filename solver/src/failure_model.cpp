#include "solver/src/failure_model.h"

#include <algorithm>
#include <omp.h>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace psm::spring {

namespace {
std::uint64_t edge_key(int p, int q) {
  const std::uint64_t lo = static_cast<std::uint32_t>(std::min(p, q));
  const std::uint64_t hi = static_cast<std::uint32_t>(std::max(p, q));
  return (hi << 32) | lo;
}
} // namespace

FailureModel::FailureModel(const mesh::Mesh& mesh, const model::Material& material,
                           double thickness, StiffnessSource source, ForceKernel kernel,
                           FailureSettings settings)
    : elastic_(mesh, material, thickness, source, kernel, ForceSchedule::gather),
      settings_(settings), x0_(mesh.points),
      triangles_(mesh.triangles), thickness_(thickness), screen_(settings.strength) {
  const int n_tri = static_cast<int>(triangles_.size());
  const int n_pts = mesh.n_points();
  springs0_.resize(n_tri);
  geometry_.resize(7 * static_cast<size_t>(n_tri));
  triangle_edges_.resize(n_tri);
  volume_.assign(n_pts, 0.0);
  radius_.assign(n_pts, INFINITY);
  for (int t = 0; t < n_tri; ++t) {
    springs0_[t] = elastic_.springs(t);
    const std::array<int, 3>& tri = triangles_[t];
    const Corners x = {x0_[tri[0]], x0_[tri[1]], x0_[tri[2]]};
    const double two_a =
        (x[1].x - x[0].x) * (x[2].y - x[0].y) - (x[2].x - x[0].x) * (x[1].y - x[0].y);
    double* g = &geometry_[7 * static_cast<size_t>(t)];
    for (int i = 0; i < 3; ++i) {
      const mesh::Point& p = x[(i + 1) % 3];
      const mesh::Point& q = x[(i + 2) % 3];
      g[i] = (p.y - q.y) / two_a;     // dN_i/dx
      g[3 + i] = (q.x - p.x) / two_a; // dN_i/dy
    }
    g[6] = 0.5 * std::abs(two_a);
    for (int c = 0; c < 3; ++c)
      volume_[tri[c]] += thickness * g[6] / 3.0;
    for (int i = 0; i < 3; ++i) {
      const int a = tri[i], b = tri[(i + 1) % 3];
      const auto [it, inserted] = edge_of_.try_emplace(edge_key(a, b), n_edges());
      if (inserted) {
        Edge e;
        e.a = std::min(a, b), e.b = std::max(a, b);
        const double dx = x0_[e.b].x - x0_[e.a].x, dy = x0_[e.b].y - x0_[e.a].y;
        e.length = std::hypot(dx, dy);
        e.ex = dx / e.length, e.ey = dy / e.length;
        e.tri[0] = t, e.pair[0] = i;
        edges_.push_back(e);
      } else {
        Edge& e = edges_[it->second];
        if (e.tri[1] >= 0) throw std::invalid_argument("mesh edge used by more than two triangles");
        e.tri[1] = t, e.pair[1] = i;
      }
      Edge& e = edges_[it->second];
      e.contact_area += thickness * dual_share(x, i); // A_c = t * barycentric dual length
      triangle_edges_[t][i] = it->second;
    }
  }
  cst_exact_ = source.cst_oracle || source.calibration == Calibration::exact;
  pair_index_.assign(edges_.size(), -1);
  broken_.assign(edges_.size(), 0);
  mode_.assign(edges_.size(), FailureMode::none);
  damaged_index_.assign(n_tri, -1);
  intact_edges_.assign(n_pts, 0);
  for (const Edge& e : edges_) {
    ++intact_edges_[e.a], ++intact_edges_[e.b];
    radius_[e.a] = std::min(radius_[e.a], 0.5 * e.length);
    radius_[e.b] = std::min(radius_[e.b], 0.5 * e.length);
  }
  const Elasticity& d = elastic_.elasticity();
  contacts_.set_parameters({d.d11 * thickness / std::sqrt(3.0), d.d33 * thickness / std::sqrt(3.0),
                            std::tan(settings_.strength.sliding_friction)});
  contacts_.set_exclusion([this](int p, int q) { return find_edge(p, q) >= 0; });
  particle_tri_begin_.assign(n_pts + 1, 0);
  for (const std::array<int, 3>& tri : triangles_)
    for (int p : tri) ++particle_tri_begin_[p + 1];
  for (int p = 0; p < n_pts; ++p) particle_tri_begin_[p + 1] += particle_tri_begin_[p];
  particle_tri_.resize(particle_tri_begin_.back());
  std::vector<int> next(particle_tri_begin_.begin(), particle_tri_begin_.end() - 1);
  for (int t = 0; t < n_tri; ++t)
    for (int p : triangles_[t]) particle_tri_[next[p]++] = t;
  particle_edge_begin_.assign(n_pts + 1, 0);
  for (const Edge& e : edges_) ++particle_edge_begin_[e.a + 1], ++particle_edge_begin_[e.b + 1];
  for (int p = 0; p < n_pts; ++p) particle_edge_begin_[p + 1] += particle_edge_begin_[p];
  particle_edge_.resize(particle_edge_begin_.back());
  next.assign(particle_edge_begin_.begin(), particle_edge_begin_.end() - 1);
  for (int e = 0; e < n_edges(); ++e)
    particle_edge_[next[edges_[e].a]++] = e, particle_edge_[next[edges_[e].b]++] = e;
  emit_stress_ = settings_.criterion == Criterion::particle_stress &&
                 settings_.particle_stress != ParticleStressKind::eq28 &&
                 elastic_.kernel() == ForceKernel::cst && cst_exact_;
  ts_.assign(3 * static_cast<size_t>(n_tri), 0.0);
  s_.assign(3 * static_cast<size_t>(n_pts), 0.0);
  candidate_.assign(n_pts, 1);
  mark_.assign(n_pts, 0);
  tri_flag_.assign(n_tri, 0);
  block_flagged_.assign((n_tri + SpringModel::kBlock - 1) / SpringModel::kBlock, 0);
  area_.resize(n_tri);
  for (int t = 0; t < n_tri; ++t) area_[t] = geometry_[7 * static_cast<size_t>(t) + 6];
}

int FailureModel::find_edge(int p, int q) const {
  const auto it = edge_of_.find(edge_key(p, q));
  return it == edge_of_.end() ? -1 : it->second;
}

TriangleSprings FailureModel::current_springs(int t) const {
  if (!is_damaged(t)) return springs0_[t];
  TriangleSprings s = springs0_[t];
  for (int i = 0; i < 3; ++i) {
    SpringPair& p = s.pair[i];
    p.kp = p.ksh = 0.0; // Fig. 7: the unconventional springs are removed
    if (broken_[triangle_edges_[t][i]]) {
      p.kn = p.ks = 0.0; // the broken pair follows Eq. 33 instead
    } else {
      p.kn = std::max(p.kn, 0.0);
      p.ks = std::max(p.ks, 0.0);
    }
  }
  return s;
}

void FailureModel::break_edge(int e, FailureMode mode) {
  if (broken_[e]) return; // never heals, never breaks twice
  broken_[e] = 1;
  mode_[e] = mode;
  ++n_broken_;
  breaks_.push_back({e, mode});
  const Edge& ed = edges_[e];
  const Elasticity& d = elastic_.elasticity();
  pair_index_[e] = static_cast<int>(pairs_.size());
  pairs_.push_back(
      {e, d.d11 * ed.contact_area / ed.length, d.d33 * ed.contact_area / ed.length, {}});
  for (int k = 0; k < 2; ++k) {
    const int t = ed.tri[k];
    if (t < 0) continue;
    if (damaged_index_[t] < 0) {
      elastic_.deactivate_triangle(t); // leaves the fast elastic path
      damaged_index_[t] = static_cast<int>(damaged_.size());
      damaged_.push_back({t, Matrix6::Zero()});
    }
    damaged_[damaged_index_[t]].k = stiffness(current_springs(t)); // recomputed element data
  }
  for (int p : {ed.a, ed.b})
    if (--intact_edges_[p] == 0) contacts_.add_particle(p, radius_[p]);
}

void FailureModel::triangle_forces(int t, const double* u, double fe[6]) const {
  const std::array<int, 3>& tri = triangles_[t];
  Vector6 ue;
  for (int c = 0; c < 3; ++c)
    ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
  const Vector6 k_u = damaged_[damaged_index_[t]].k * ue;  // what is left of the triangle (Fig. 7)
  for (int i = 0; i < 6; ++i) fe[i] = k_u[i];
  for (int i = 0; i < 3; ++i) {  // edge i joins corners i and i + 1
    const int e = triangle_edges_[t][i];
    if (!broken_[e] || edges_[e].tri[0] != t) continue;  // intact, or the other triangle's pair
    const Edge& ed = edges_[e];
    BrokenPair& bp = pairs_[pair_index_[e]];
    double dn, ds;
    relative_displacement(e, u, dn, ds);
    const CoulombForces c = coulomb_update(dn, ds, bp.kn, bp.ks, settings_.strength, bp.state);
    // Restoring force on b: fn e - fs t with t = (-ey, ex) (Eq. 33); f = dPi/du is its negative.
    const double rx = c.fn * ed.ex + c.fs * ed.ey, ry = c.fn * ed.ey - c.fs * ed.ex;
    const int ca = tri[i] == ed.a ? i : (i + 1) % 3, cb = tri[i] == ed.a ? (i + 1) % 3 : i;
    fe[2 * cb] -= rx, fe[2 * cb + 1] -= ry;
    fe[2 * ca] += rx, fe[2 * ca + 1] += ry;
  }
}

void FailureModel::stresses_written(int t0, int t1, const double* ts) const {
  const MeanScreen wide = screen_;  // a local: no store aliases it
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
  if (!(box <= -wide.round_off(size))) {  // each triangle (a damaged one's stress comes later: failing_edges)
    double excess[SpringModel::kBlock];
#pragma omp simd
    for (int t = t0; t < t1; ++t)
      excess[t - t0] = wide.wide_excess(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
    for (int t = t0; t < t1; ++t) {
      tri_flag_[t] = excess[t - t0] > 0.0 && !is_damaged(t);
      n += tri_flag_[t];
    }
  } else {
    std::fill(tri_flag_.begin() + t0, tri_flag_.begin() + t1, 0);
  }
  block_flagged_[t0 / SpringModel::kBlock] = n;
}

void FailureModel::corner_forces_team(const double* u) const {
  elastic_.corner_forces_team(u, *this, emit_stress_ ? ts_.data() : nullptr);
}

void FailureModel::internal_forces_team(const double* u, double* f) const {
  corner_forces_team(u);  // ends with the implicit barrier of its loop
  const CornerForces c = corner_forces();
  const int n_nodes = n_dofs() / 2;
#pragma omp for schedule(static)
  for (int i = 0; i < n_nodes; ++i) gather_corner_forces(c, i, f[2 * i], f[2 * i + 1]);
  if (contacts_.n_particles() > 1) {
#pragma omp single
    contacts_.add_forces(x0_, u, f);  // serial, fixed order: the same bits for any thread count
  }
}

void FailureModel::conventional_forces(int e, const double* u, double& fn, double& fs) const {
  const Edge& ed = edges_[e];
  fn = fs = 0.0;
  for (int k = 0; k < 2; ++k) {
    const int t = ed.tri[k];
    if (t < 0) continue;
    const int i = ed.pair[k];
    const std::array<int, 3>& tri = triangles_[t];
    const int a = tri[i], b = tri[(i + 1) % 3];
    const SpringPair& p0 = springs0_[t].pair[i];
    const double kn = is_damaged(t) ? std::max(p0.kn, 0.0) : p0.kn;
    const double ks = is_damaged(t) ? std::max(p0.ks, 0.0) : p0.ks;
    const double dux = u[2 * b] - u[2 * a], duy = u[2 * b + 1] - u[2 * a + 1];
    fn += kn * (dux * p0.ex + duy * p0.ey); // conventional normal spring, tension positive
    fs += ks * (dux * p0.nx + duy * p0.ny); // conventional tangential spring
  }
}

Matrix6 FailureModel::triangle_stiffness(int t) const {
  return is_damaged(t) ? damaged_[damaged_index_[t]].k : stiffness(springs0_[t]);
}

void FailureModel::relative_displacement(int e, const double* u, double& dn, double& ds) const {
  const Edge& ed = edges_[e];
  const double dux = u[2 * ed.b] - u[2 * ed.a], duy = u[2 * ed.b + 1] - u[2 * ed.a + 1];
  dn = dux * ed.ex + duy * ed.ey;
  ds = -dux * ed.ey + duy * ed.ex;
}

CoulombForces FailureModel::pair_forces(int k, const double* u) const {
  const BrokenPair& bp = pairs_[k];
  double dn, ds;
  relative_displacement(bp.edge, u, dn, ds);
  if (settings_.pair_law == PairLaw::total) {
    bool slid = bp.state.has_slid;  // the driver settles has_slid; here it is only read
    return coulomb_total(dn, ds, bp.kn, bp.ks, settings_.strength, slid).forces;
  }
  CoulombForces c;
  if (dn >= 0.0) return c;  // open
  c.fn = -bp.kn * dn, c.fs = bp.state.fs;
  return c;
}

int FailureModel::edge_principal(int e, const std::vector<double>& s,
                                 const std::vector<double>& ts, Eigen::Vector3d out[2]) const {
  const Strength& st = settings_.strength;
  const Edge& ed = edges_[e];
  if (settings_.particle_stress != ParticleStressKind::element) {
    const double sxx = 0.5 * (s[3 * ed.a] + s[3 * ed.b]); // Eq. 29
    const double syy = 0.5 * (s[3 * ed.a + 1] + s[3 * ed.b + 1]);
    const double sxy = 0.5 * (s[3 * ed.a + 2] + s[3 * ed.b + 2]);
    out[0] = principal_stresses(sxx, syy, sxy, st);
    return 1;
  }
  int n = 0;
  for (bool intact : {true, false}) { // the intact triangles; if there are none, the damaged
    for (int t : ed.tri)
      if (t >= 0 && is_damaged(t) != intact)
        out[n++] = principal_stresses(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2], st);
    if (n > 0) break;
  }
  return n;
}

void FailureModel::criterion_stresses(const double* u, std::vector<double>& ts,
                                      std::vector<double>& s) const {
  if (settings_.particle_stress == ParticleStressKind::eq28) {
    particle_stresses_eq28(u, s);
    return;
  }
  triangle_stresses(u, ts);
  if (settings_.particle_stress != ParticleStressKind::element)
    average_to_particles(ts, settings_.particle_stress == ParticleStressKind::intact_average, s);
}

std::vector<CriticalFactor> FailureModel::edge_factors(const double* u) const {
  const Strength& st = settings_.strength;
  std::vector<CriticalFactor> f(edges_.size(), {std::numeric_limits<double>::infinity(),
                                                FailureMode::none});
  if (settings_.criterion == Criterion::conventional) {
    for (int e = 0; e < n_edges(); ++e) {
      if (broken_[e]) continue;
      double fn, fs;
      conventional_forces(e, u, fn, fs);
      f[e] = conventional_factor(fn, fs, edges_[e].contact_area, st);
    }
    return f;
  }
  std::vector<double> ts, s;
  criterion_stresses(u, ts, s);
  Eigen::Vector3d p[2];
  for (int e = 0; e < n_edges(); ++e) {
    if (broken_[e]) continue;
    const int n = edge_principal(e, s, ts, p);
    for (int k = 0; k < n; ++k) {
      const CriticalFactor c = particle_stress_factor(p[k], edges_[e].length, st);
      if (c.factor < f[e].factor ||
          (c.factor == f[e].factor && c.mode == FailureMode::tension))
        f[e] = c;
    }
  }
  return f;
}

FailureMode FailureModel::edge_check(int e, const double* u, const std::vector<double>& s,
                                     const std::vector<double>& ts) const {
  const Strength& st = settings_.strength;
  if (settings_.criterion == Criterion::conventional) {
    double fn, fs;
    conventional_forces(e, u, fn, fs);
    return conventional_criterion(fn, fs, edges_[e].contact_area, st);  // Eq. 18
  }
  Eigen::Vector3d p[2];
  const int n = edge_principal(e, s, ts, p);
  FailureMode m = FailureMode::none;
  for (int k = 0; k < n && m != FailureMode::tension; ++k) {
    const FailureMode mk = particle_stress_criterion(p[k], edges_[e].length, st);  // Eq. 30-31
    if (mk != FailureMode::none) m = mk;
  }
  return m;
}

int FailureModel::update_failure(const double* u) {
  if (!settings_.enabled) return 0;
  std::vector<std::pair<int, FailureMode>> failing;
  std::vector<double> ts, s;
  if (settings_.criterion == Criterion::particle_stress) criterion_stresses(u, ts, s);
  for (int e = 0; e < n_edges(); ++e) {
    if (broken_[e]) continue;
    const FailureMode m = edge_check(e, u, s, ts);
    if (m != FailureMode::none) failing.emplace_back(e, m);
  }
  for (const auto& [e, m] : failing)
    break_edge(e, m);
  return static_cast<int>(failing.size());
}

// The mean stress of particle p (average_to_particles as a gather: the same sums in the same,
// triangle, order) and the screen of it.
bool FailureModel::particle_stress_screened(int p, const MeanScreen& screen, bool intact_only) const {
  const double* ts = ts_.data();
  const int b = particle_tri_begin_[p], b_end = particle_tri_begin_[p + 1];
  bool has_intact = false;
  if (intact_only)
    for (int k = b; k < b_end; ++k) has_intact = has_intact || !is_damaged(particle_tri_[k]);
  double sxx = 0.0, syy = 0.0, sxy = 0.0, w = 0.0;
  for (int k = b; k < b_end; ++k) {
    const int t = particle_tri_[k];
    if (intact_only && has_intact && is_damaged(t)) continue; // intact-average
    const double a = area_[t];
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
void FailureModel::list_screened_particles() const {
  for (int p : screened_) mark_[p] = 0;
  screened_.clear();
  const int n_tri = static_cast<int>(triangles_.size());
  for (int t = 0; t < n_tri; ++t) {
    if (!tri_flag_[t]) continue;
    for (int p : triangles_[t])
      if (mark_[p] != 1) {
        if (mark_[p] == 0) screened_.push_back(p);
        mark_[p] = 1;
      }
  }
  const size_t n_corners = screened_.size();
  for (size_t i = 0; i < n_corners; ++i) {
    const int p = screened_[i];
    for (int k = particle_edge_begin_[p]; k < particle_edge_begin_[p + 1]; ++k) {
      const Edge& ed = edges_[particle_edge_[k]];
      const int q = ed.a == p ? ed.b : ed.a;
      if (mark_[q] == 0) mark_[q] = 2, screened_.push_back(q);
    }
  }
}

void FailureModel::failing_edges(const double* u,
                                 std::vector<std::pair<int, FailureMode>>& failing) const {
  const bool particle = settings_.criterion == Criterion::particle_stress;
  const ParticleStressKind kind = settings_.particle_stress;
  const int n_tri = static_cast<int>(triangles_.size()), n_pts = static_cast<int>(x0_.size());
  const int n_damaged = static_cast<int>(damaged_.size()), n_e = n_edges();
  const int n_parts = use_threads() ? omp_get_max_threads() : 1;
  failing_by_thread_.resize(n_parts);
  candidates_by_thread_.resize(n_parts);
  double* ts = ts_.data();
  // The particle measures screen the edges: only those with a particle near its criterion are
  // checked, found from the candidate particles; and only particles with a triangle near it can
  // be candidates (Eq. 30-31 are convex in the stress: docs/failure.md, "The fused failure step").
  const bool screened = particle && kind != ParticleStressKind::element;
  const bool intact_only = kind == ParticleStressKind::intact_average;
  const MeanScreen& screen = screen_;
  const double sparse_limit = settings_.sparse_screen_limit * n_tri;
  char* candidate = candidate_.data();
  char* tri_flag = tri_flag_.data();
  int n_flagged = 0;
  failing.clear();
  if (screened && emit_stress_ && n_damaged == 0) {  // the force pass screened every triangle
    for (int n : block_flagged_) n_flagged += n;
    if (n_flagged == 0) return;  // no particle can be a candidate: no thread team needed
    n_flagged = 0;
  }
#pragma omp parallel if (use_threads())
  {
    const int me = omp_get_thread_num();
    std::vector<std::pair<int, FailureMode>>& mine = failing_by_thread_[me];
    std::vector<int>& my_candidates = candidates_by_thread_[me];
    mine.clear(), my_candidates.clear();
    if (particle && emit_stress_) {
      // The intact triangles' stresses came with the forces, and their screen (stresses_written).
#pragma omp for schedule(static) reduction(+ : n_flagged)
      for (int k = 0; k < n_damaged; ++k) {
        const int t = damaged_[k].triangle;
        triangle_stress(t, u, ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
        tri_flag[t] = screen.may_fail_wide(ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
        n_flagged += tri_flag[t];
      }
      if (screened) {
#pragma omp for schedule(static) reduction(+ : n_flagged)
        for (size_t b = 0; b < block_flagged_.size(); ++b) n_flagged += block_flagged_[b];
      }
    } else if (particle) {
#pragma omp for schedule(static)
      for (int t = 0; t < n_tri; ++t) triangle_stress(t, u, ts[3 * t], ts[3 * t + 1], ts[3 * t + 2]);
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
    if (screened) {
      // (every thread sees the reduced n_flagged after the loop's barrier)
      if (n_flagged == 0) {
        // no particle can be a candidate: nothing to check
      } else if (n_flagged <= sparse_limit) {
#pragma omp single
        list_screened_particles();
        const int n_listed = static_cast<int>(screened_.size());
#pragma omp for schedule(static)
        for (int i = 0; i < n_listed; ++i) {
          const int p = screened_[i];
          const bool may = particle_stress_screened(p, screen, intact_only);
          candidate[p] = mark_[p] == 1 && may; // a neighbour only: no triangle near (convexity)
          if (candidate[p]) my_candidates.push_back(p);
        }
      } else {
#pragma omp for schedule(static)
        for (int p = 0; p < n_pts; ++p) {
          candidate[p] = particle_stress_screened(p, screen, intact_only);
          if (candidate[p]) my_candidates.push_back(p);
        }
      }
      // (the loops' barrier: every candidate flag and particle stress is written)
      // Each unbroken edge of a candidate particle, checked once: from its first particle if
      // that one is a candidate, else from its second.
      for (int p : my_candidates)
        for (int k = particle_edge_begin_[p]; k < particle_edge_begin_[p + 1]; ++k) {
          const int e = particle_edge_[k];
          if (broken_[e]) continue;
          const Edge& ed = edges_[e];
          if (p != (candidate[ed.a] ? ed.a : ed.b)) continue;
          const FailureMode m = edge_check(e, u, s_, ts_);
          if (m != FailureMode::none) mine.emplace_back(e, m);
        }
    } else {
#pragma omp for schedule(static) nowait
      for (int e = 0; e < n_e; ++e) {
        if (broken_[e]) continue;
        const FailureMode m = edge_check(e, u, s_, ts_);
        if (m != FailureMode::none) mine.emplace_back(e, m);
      }
    }
  }
  for (const std::vector<std::pair<int, FailureMode>>& part : failing_by_thread_)
    failing.insert(failing.end(), part.begin(), part.end());
  // In edge order, whatever the threads and the candidates' order (each edge appears once).
  if (screened)
    std::sort(failing.begin(), failing.end(),
              [](const std::pair<int, FailureMode>& a, const std::pair<int, FailureMode>& b) {
                return a.first < b.first;
              });
}

int FailureModel::update_failure_after_forces(const double* u) {
  if (!settings_.enabled) return 0;
  if (!settings_.fused || (settings_.criterion == Criterion::particle_stress &&
                           settings_.particle_stress == ParticleStressKind::eq28))
    return update_failure(u);
  std::vector<std::pair<int, FailureMode>> found;
  failing_edges(u, found);
  for (const auto& [e, m] : found) break_edge(e, m);
  return static_cast<int>(found.size());
}

std::vector<double> FailureModel::particle_damage() const {
  std::vector<double> total(x0_.size(), 0.0), broken(x0_.size(), 0.0);
  for (int e = 0; e < n_edges(); ++e) {
    const Edge& ed = edges_[e];
    total[ed.a] += 1.0, total[ed.b] += 1.0;
    if (broken_[e]) broken[ed.a] += 1.0, broken[ed.b] += 1.0;
  }
  for (size_t p = 0; p < total.size(); ++p)
    broken[p] = total[p] > 0 ? broken[p] / total[p] : 0.0;
  return broken;
}

std::vector<double> FailureModel::equivalent_shear_strain(const double* u) const {
  std::vector<double> sum(x0_.size(), 0.0), count(x0_.size(), 0.0);
  for (const Edge& e : edges_) {
    const double dux = u[2 * e.b] - u[2 * e.a], duy = u[2 * e.b + 1] - u[2 * e.a + 1];
    const double us = std::abs(-dux * e.ey + duy * e.ex);         // shear displacement of the pair
    sum[e.a] += us / radius_[e.a], sum[e.b] += us / radius_[e.b]; // Eq. 36
    count[e.a] += 1.0, count[e.b] += 1.0;
  }
  for (size_t p = 0; p < sum.size(); ++p)
    sum[p] = count[p] > 0 ? sum[p] / count[p] : 0.0; // Eq. 36
  return sum;
}

} // namespace psm::spring

// The scatter schedule of SpringModel's force pass (docs/spring-model.md, "Parallel forces"): each
// thread adds its range of triangles' corner forces into f in the gather's order; the seam
// particles that two ranges share are summed from slots.
#include "solver/model/force_kernels.h"
#include "solver/model/spring_model.h"

#include <algorithm>
#include <bit>
#include <thread>
#include <type_traits>

#include <omp.h>

namespace psm::solver {

namespace {

/// The contiguous ranges of triangles of a team's threads, n_threads + 1 offsets: whole blocks,
/// split as `omp for schedule(static)` splits them (the first n_blocks % n_threads take one more).
std::vector<int> team_ranges(int n_tri, int block, int n_threads) {
  const int n_blocks = (n_tri + block - 1) / block;
  const int q = n_blocks / n_threads, r = n_blocks % n_threads;
  std::vector<int> begin(n_threads + 1);
  for (int k = 0; k <= n_threads; ++k)
    begin[k] = std::min(block * (k * q + std::min(k, r)), n_tri);
  return begin;
}

} // namespace

void SpringModel::assign_seam_sums(ScatterPlan& p, const std::vector<int>& seam_index) const {
  std::vector<int> last(p.seam_particle.size(), 0); // the last range touching seam particle j
  for (int k = 0; k < p.n_threads; ++k)
    for (int t = p.range_begin[k]; t < p.range_begin[k + 1]; ++t)
      for (int v : triangles_[t])
        if (seam_index[v] >= 0) last[seam_index[v]] = k;
  p.seam_sum_begin.assign(p.n_threads + 1, 0);
  for (int k : last)
    ++p.seam_sum_begin[k + 1];
  for (int k = 0; k < p.n_threads; ++k)
    p.seam_sum_begin[k + 1] += p.seam_sum_begin[k];
  std::vector<int> next(p.seam_sum_begin.begin(), p.seam_sum_begin.end() - 1);
  p.seam_sum.resize(p.seam_particle.size());
  for (size_t j = 0; j < p.seam_particle.size(); ++j)
    p.seam_sum[next[last[j]]++] = static_cast<int>(j);
  p.done = std::vector<ScatterPlan::Progress>(p.n_threads);
}

std::vector<int> SpringModel::seam_particles(const std::vector<int>& range_begin) const {
  constexpr int kNoRange = -1, kShared = -2;
  std::vector<int> owner(n_nodes_, kNoRange); // the one range holding all of a particle's corners
  for (int k = 0; k + 1 < static_cast<int>(range_begin.size()); ++k)
    for (int t = range_begin[k]; t < range_begin[k + 1]; ++t)
      for (int v : triangles_[t])
        owner[v] = owner[v] == kNoRange || owner[v] == k ? k : kShared;
  std::vector<int> seam;
  for (int i = 0; i < n_nodes_; ++i)
    if (owner[i] < 0) seam.push_back(i); // shared, or of no triangle (no slot: f = 0, as gathered)
  return seam;
}

SpringModel::ScatterPlan SpringModel::build_scatter_plan(int n_threads) const {
  ScatterPlan p;
  p.n_threads = n_threads;
  p.range_begin = team_ranges(n_triangles(), kBlock, n_threads);
  p.seam_particle = seam_particles(p.range_begin);
  std::vector<int> seam_index(n_nodes_, -1);
  for (size_t j = 0; j < p.seam_particle.size(); ++j)
    seam_index[p.seam_particle[j]] = static_cast<int>(j);
  p.seam_begin.assign(p.seam_particle.size() + 1, 0);
  for (const std::array<int, 3>& tri : triangles_)
    for (int v : tri)
      if (seam_index[v] >= 0) ++p.seam_begin[seam_index[v] + 1];
  for (size_t j = 0; j < p.seam_particle.size(); ++j)
    p.seam_begin[j + 1] += p.seam_begin[j];
  std::vector<int> next(p.seam_begin.begin(), p.seam_begin.end() - 1);
  std::vector<char> seen(n_nodes_, 0);
  p.code.assign(n_triangles(), ScatterPlan::Corners{});
  p.seam_corner_begin.assign(n_threads + 1, 0);
  for (int k = 0; k < n_threads; ++k) {
    p.seam_corner_begin[k] = static_cast<int>(p.seam_slot.size());
    for (int t = p.range_begin[k]; t < p.range_begin[k + 1]; ++t) // by increasing t: the order
      for (int c = 0; c < 3; ++c) {                               // of the gather's sums
        const int v = triangles_[t][c];
        unsigned bits = static_cast<unsigned>(p.code[t]);
        if (seam_index[v] >= 0) {
          bits |= 8u << c;
          p.seam_slot.push_back(next[seam_index[v]]++);
        } else if (!seen[v]) {
          bits |= 1u << c, seen[v] = 1;
        }
        p.code[t] = static_cast<ScatterPlan::Corners>(bits);
      }
  }
  p.seam_corner_begin[n_threads] = static_cast<int>(p.seam_slot.size());
  const int n_blocks = (n_triangles() + kBlock - 1) / kBlock;
  p.zero_begin.assign(n_blocks, 0), p.zero_end.assign(n_blocks, 0);
  for (int b = 0; b < n_blocks; ++b) {
    int lo = n_nodes_, hi = -1, n_first = 0;
    for (int t = kBlock * b; t < std::min(kBlock * (b + 1), n_triangles()); ++t)
      for (int c = 0; c < 3; ++c)
        if (static_cast<unsigned>(p.code[t]) & (1u << c)) {
          const int v = triangles_[t][c];
          lo = std::min(lo, v), hi = std::max(hi, v), ++n_first;
        }
    if (n_first == 0) continue; // nothing to zero
    if (hi - lo + 1 == n_first)
      p.zero_begin[b] = lo, p.zero_end[b] = hi + 1;
    else
      p.zero_begin[b] = -1;
  }
  p.seam_force.assign(2 * p.seam_slot.size(), 0.0);
  assign_seam_sums(p, seam_index);
  return p;
}

int SpringModel::n_masked_scatter_blocks(int n_threads) const {
  const std::vector<int>& zero_begin = scatter_plan(n_threads).zero_begin;
  return static_cast<int>(std::count(zero_begin.begin(), zero_begin.end(), -1));
}

SpringModel::ScatterPlan& SpringModel::scatter_plan(int n_threads) const {
  ScatterPlan* plan = scatter_plans_.last.load(std::memory_order_acquire);
  if (plan != nullptr && plan->n_threads == n_threads) return *plan;
  // A lock, not `omp single`: the threads of a team that find the plan built must not meet a
  // construct the others wait in.
  const std::lock_guard<std::mutex> lock(scatter_plans_.mutex);
  std::unique_ptr<ScatterPlan>& slot = scatter_plans_.by_team_size[n_threads];
  if (!slot) slot = std::make_unique<ScatterPlan>(build_scatter_plan(n_threads));
  scatter_plans_.last.store(slot.get(), std::memory_order_release);
  return *slot;
}

namespace {

/// v, or +0.0 where keep is 0 (all of v's bits or none: whatever a stale v holds, NaN included).
inline double kept_or_zero(double v, std::uint64_t keep) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) & keep);
}

} // namespace

void SpringModel::scatter_forces_team(const double* u, double* f) const {
  ScatterPlan& plan = scatter_plan(omp_get_num_threads());
  const int k = omp_get_thread_num();
  const std::uint32_t* dof = corner_dof_.data();
  const ScatterPlan::Corners* code = plan.code.data();
  const int* seam_slot = plan.seam_slot.data() + plan.seam_corner_begin[k];
  double* seam_force = plan.seam_force.data();
  int n_seam_corners = 0; // this range's seam corners so far: they come in (t, c) order
  // kSeam: the range has seam corners (never on one thread), tested a corner. kMasked: the
  // block's first corners are masked, not zeroed before it (ScatterPlan::zero_begin).
  const auto scatter_block = [&](int t_begin, int t_end, auto has_seam, auto masked) {
    constexpr bool kSeam = decltype(has_seam)::value, kMasked = decltype(masked)::value;
    const auto to_particles = [f, dof, code, seam_slot, seam_force,
                               &n_seam_corners](int t, int c, double fx, double fy) {
      if constexpr (kSeam) {
        if (static_cast<unsigned>(code[t]) & (8u << c)) [[unlikely]] {
          const size_t s = 2 * static_cast<size_t>(seam_slot[n_seam_corners++]);
          seam_force[s] = fx, seam_force[s + 1] = fy;
          return;
        }
      }
      double* fp = f + dof[3 * static_cast<size_t>(t) + c];
      if constexpr (kMasked) {
        const unsigned bits = static_cast<unsigned>(code[t]);
        const std::uint64_t keep = static_cast<std::uint64_t>((bits >> c) & 1u) - 1u; // 0: first
        fp[0] = kept_or_zero(fp[0], keep) + fx; // f_p = (first ? 0 : f_p) + f_c: the gather's sum
        fp[1] = kept_or_zero(fp[1], keep) + fy;
      } else {
        fp[0] += fx; // f_p = +0.0 + f_c at the first corner (zeroed): the same bits as masked
        fp[1] += fy;
      }
    };
    forces(t_begin, t_end, u, to_particles);
  };
  const auto scatter_range = [&](auto has_seam) {
    for (int t0 = plan.range_begin[k]; t0 < plan.range_begin[k + 1]; t0 += kBlock) {
      const int b = t0 / kBlock, t1 = std::min(t0 + kBlock, plan.range_begin[k + 1]);
      if (plan.zero_begin[b] >= 0) {
        std::fill(f + 2 * static_cast<size_t>(plan.zero_begin[b]),
                  f + 2 * static_cast<size_t>(plan.zero_end[b]), 0.0);
        scatter_block(t0, t1, has_seam, std::false_type{});
      } else {
        scatter_block(t0, t1, has_seam, std::true_type{});
      }
    }
  };
  if (plan.seam_corner_begin[k + 1] > plan.seam_corner_begin[k])
    scatter_range(std::true_type{});
  else
    scatter_range(std::false_type{});
  sum_seam(plan, k, f);
#pragma omp barrier
}

void SpringModel::sum_seam(ScatterPlan& plan, int k, double* f) const {
  const long pass = plan.done[k].passes.load(std::memory_order_relaxed) + 1;
  plan.done[k].passes.store(pass, std::memory_order_release); // range k's slots are written
  const int j_begin = plan.seam_sum_begin[k], j_end = plan.seam_sum_begin[k + 1];
  for (int r = 0; r < k && j_end > j_begin; ++r) // its seam slots: written by the ranges before
    for (int spin = 0; plan.done[r].passes.load(std::memory_order_acquire) < pass;) {
      if (spin < 1000)
        ++spin;
      else
        std::this_thread::yield(); // the thread it waits for may share its core
    }
  const CornerForces seam{plan.seam_begin.data(), plan.seam_force.data()};
  for (int j = j_begin; j < j_end; ++j) {
    const int p = plan.seam_particle[plan.seam_sum[j]];
    gather_corner_forces(seam, plan.seam_sum[j], f[2 * p], f[2 * p + 1]);
  }
}

} // namespace psm::solver

#include "solver/model/spring_model.h"

#include "solver/model/cst_kernel.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include <Eigen/Eigenvalues>
#include <omp.h>

namespace psm::solver {

const std::vector<ForceKernelInfo>& force_kernel_registry() {
  static const std::vector<ForceKernelInfo> registry = {
      {ForceKernel::automatic, "auto", "cst for the exact calibration, element otherwise"},
      {ForceKernel::element, "element", "the 6x6 stiffness of each triangle's nine springs"},
      {ForceKernel::springs, "springs", "the nine springs of each triangle one by one"},
      {ForceKernel::cst, "cst",
       "exact calibration only: t A B^T D B, the same stiffness factored (fewest flops and bytes)"},
  };
  return registry;
}

std::vector<std::string> force_kernel_names() {
  std::vector<std::string> names;
  for (const ForceKernelInfo& k : force_kernel_registry())
    names.emplace_back(k.name);
  return names;
}

ForceKernel parse_force_kernel(const std::string& name) {
  for (const ForceKernelInfo& k : force_kernel_registry())
    if (k.name == name) return k.id;
  std::string valid;
  for (const std::string& n : force_kernel_names())
    valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown force kernel '" + name + "' (valid: " + valid + ")");
}

std::string_view name_of(ForceKernel k) {
  for (const ForceKernelInfo& info : force_kernel_registry())
    if (info.id == k) return info.name;
  return "?";
}

SpringModel::SpringModel(const mesh::Mesh& mesh, const model::Material& material, double thickness,
                         StiffnessSource source, ForceKernel kernel, ForceSchedule schedule)
    : SpringModel(mesh, std::vector<model::Material>{material}, thickness, source, kernel,
                  schedule) {}

SpringModel::SpringModel(const mesh::Mesh& mesh,
                         const std::vector<model::Material>& region_materials, double thickness,
                         StiffnessSource source, ForceKernel kernel, ForceSchedule schedule)
    : n_nodes_(mesh.n_points()), kernel_(kernel), triangles_(mesh.triangles),
      elasticity_(make_elasticity(region_materials.at(0))),
      n_regions_(static_cast<int>(region_materials.size())), schedule_(schedule) {
  const model::Material& material = region_materials[0];
  std::vector<Elasticity> region_d;
  bool one_nu = true; // the cst kernel scales region 0's D by E_r / E_0
  for (const model::Material& m : region_materials) {
    region_d.push_back(make_elasticity(m));
    one_nu = one_nu && m.poissons_ratio == material.poissons_ratio &&
             m.plane_state == material.plane_state;
  }
  const bool equals_cst = source.cst_oracle || source.calibration == Calibration::exact;
  if (kernel_ == ForceKernel::automatic)
    kernel_ = equals_cst && one_nu ? ForceKernel::cst : ForceKernel::element;
  if (kernel_ == ForceKernel::cst && !equals_cst)
    throw std::invalid_argument("force kernel 'cst' needs the exact calibration (its stiffness is "
                                "the CST's); use 'element' or 'auto' for " +
                                std::string(name_of(source.calibration)));
  if (kernel_ == ForceKernel::cst && !one_nu)
    throw std::invalid_argument("force kernel 'cst' needs one Poisson's ratio and plane state in "
                                "all regions; use 'element' or 'auto'");
  const auto region_of = [&](int t) {
    const int r = mesh.region.empty() ? 0 : mesh.region[t];
    if (r < 0 || r >= n_regions_)
      throw std::invalid_argument("triangle " + std::to_string(t) + " is in region " +
                                  std::to_string(r) + ", which has no material (regions 0 to " +
                                  std::to_string(n_regions_ - 1) + ")");
    return r;
  };
  const int n_tri = n_triangles();
  springs_.resize(n_tri);
  packed_.resize(21 * static_cast<size_t>(n_tri));
  if (kernel_ == ForceKernel::cst)
    gradient_.assign(14 * ((static_cast<size_t>(n_tri) + 1) / 2), 0.0);
  mass_.assign(2 * static_cast<size_t>(n_nodes_), 0.0);
  for (int t = 0; t < n_tri; ++t)
    add_triangle(t, mesh, region_materials, region_d, region_of(t), thickness, source);
  corner_dof_.reserve(3 * static_cast<size_t>(n_tri));
  for (const std::array<int, 3>& tri : triangles_)
    for (int v : tri)
      corner_dof_.push_back(2 * static_cast<std::uint32_t>(v));
  // Never colours: at 1e6 triangles gather ran 2.1-2.9x the colour schedule on one thread
  // (psm_bench, README.md "Benchmarks"). Scatter from kScatterThreshold: 19 % faster than gather
  // at 1e6 on one thread, 9 % on two, 2-3 % at 1e5, but 10 % slower at 1e4 on two threads (its
  // seam costs a wait where the fused gather needs none; docs/spring-model.md, "Parallel forces").
  if (schedule_ == ForceSchedule::automatic)
    schedule_ = n_tri >= kScatterThreshold ? ForceSchedule::scatter : ForceSchedule::gather;
  if (schedule_ == ForceSchedule::gather)
    build_gather();
  else if (schedule_ == ForceSchedule::colours)
    build_colours(128);
  // scatter: its plan depends on the team size, built on first use (scatter_plan)
  inactive_.assign(n_tri, 0);
  block_inactive_.assign((n_tri + kBlock - 1) / kBlock, 0);
}

void SpringModel::add_triangle(int t, const mesh::Mesh& mesh,
                               const std::vector<model::Material>& region_materials,
                               const std::vector<Elasticity>& region_d, int region,
                               double thickness, const StiffnessSource& source) {
  const model::Material& material = region_materials[0];
  const std::array<int, 3>& tri = triangles_[t];
  const Corners x = {mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
  const double area = triangle_area(x);
  const Elasticity& d = region_d[region];
  const double rho = region_materials[region].density;
  Matrix6 k;
  if (source.cst_oracle) {
    k = cst_stiffness(x, d, thickness);
    springs_[t] = calibrate_exact(x, d, thickness); // same stiffness, kept for the kernel
  } else {
    springs_[t] = calibrate(source.calibration, x, d, thickness);
    k = stiffness(springs_[t]);
  }
  if (kernel_ == ForceKernel::cst) {
    const double two_a =
        (x[1].x - x[0].x) * (x[2].y - x[0].y) - (x[2].x - x[0].x) * (x[1].y - x[0].y);
    for (int i = 0; i < 3; ++i) {
      const mesh::Point& p = x[(i + 1) % 3];
      const mesh::Point& q = x[(i + 2) % 3];
      gradient_[gradient_index(t, i)] = (p.y - q.y) / two_a;     // b_i = dN_i/dx
      gradient_[gradient_index(t, 3 + i)] = (q.x - p.x) / two_a; // c_i = dN_i/dy
    }
    // t A, with the region's D = (E_r / E_0) D_0 folded in (one nu: checked above).
    const double scale = region_materials[region].youngs_modulus / material.youngs_modulus;
    gradient_[gradient_index(t, 6)] = thickness * area * scale; // scale = 1 exactly in region 0
  }
  double* p = &packed_[21 * static_cast<size_t>(t)];
  for (int i = 0, n = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j)
      p[n++] = k(i, j);
  if (Eigen::SelfAdjointEigenSolver<Matrix6>(k, Eigen::EigenvaluesOnly).eigenvalues()[0] <
      -1e-10 * k.diagonal().cwiseAbs().maxCoeff())
    ++n_indefinite_;
  for (int c = 0; c < 3; ++c) { // Eq. 7: m_i = sum_j rho_j S_j t / 3
    mass_[2 * tri[c]] += rho * area * thickness / 3.0;
    mass_[2 * tri[c] + 1] += rho * area * thickness / 3.0;
  }
}

void SpringModel::build_gather() {
  const int n_tri = n_triangles();
  node_corner_begin_.assign(n_nodes_ + 1, 0);
  for (const std::array<int, 3>& tri : triangles_)
    for (int v : tri)
      ++node_corner_begin_[v + 1];
  for (int i = 0; i < n_nodes_; ++i)
    node_corner_begin_[i + 1] += node_corner_begin_[i];
  corner_slot_.resize(3 * static_cast<size_t>(n_tri));
  std::vector<int> next(node_corner_begin_.begin(), node_corner_begin_.end() - 1);
  for (int t = 0; t < n_tri; ++t) // by increasing t: the summation order at each particle
    for (int c = 0; c < 3; ++c)
      corner_slot_[3 * t + c] = next[triangles_[t][c]]++;
  corner_force_.assign(6 * static_cast<size_t>(n_tri), 0.0);
}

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

void SpringModel::build_colours(int chunk_size) {
  const int n_tri = n_triangles();
  const int n_chunks = (n_tri + chunk_size - 1) / chunk_size;
  chunk_begin_.resize(n_chunks + 1);
  for (int c = 0; c <= n_chunks; ++c)
    chunk_begin_[c] = std::min(c * chunk_size, n_tri);
  // Greedy colouring of the chunk conflict graph through the chunks touching each particle.
  std::vector<std::vector<int>> node_chunks(n_nodes_);
  for (int c = 0; c < n_chunks; ++c)
    for (int t = chunk_begin_[c]; t < chunk_begin_[c + 1]; ++t)
      for (int v : triangles_[t])
        if (node_chunks[v].empty() || node_chunks[v].back() != c) node_chunks[v].push_back(c);
  std::vector<int> color(n_chunks, -1);
  std::vector<int> seen; // colours of already coloured neighbours
  for (int c = 0; c < n_chunks; ++c) {
    seen.clear();
    for (int t = chunk_begin_[c]; t < chunk_begin_[c + 1]; ++t)
      for (int v : triangles_[t])
        for (int other : node_chunks[v])
          if (color[other] >= 0) seen.push_back(color[other]);
    std::sort(seen.begin(), seen.end());
    int k = 0;
    for (int s : seen) {
      if (s == k)
        ++k;
      else if (s > k)
        break;
    }
    color[c] = k;
    if (k >= static_cast<int>(color_chunks_.size())) color_chunks_.resize(k + 1);
    color_chunks_[k].push_back(c);
  }
}

template <class Sink>
inline void SpringModel::forces_element(int t_begin, int t_end, const double* u, Sink sink) const {
  for (int t = t_begin; t < t_end; ++t) {
    const std::array<int, 3>& tri = triangles_[t];
    const double* k = &packed_[21 * static_cast<size_t>(t)];
    const double ue[6] = {u[2 * tri[0]],     u[2 * tri[0] + 1], u[2 * tri[1]],
                          u[2 * tri[1] + 1], u[2 * tri[2]],     u[2 * tri[2] + 1]};
    double fe[6] = {0, 0, 0, 0, 0, 0};
    int n = 0;
    for (int i = 0; i < 6; ++i) {
      fe[i] += k[n] * ue[i];
      ++n;
      for (int j = i + 1; j < 6; ++j, ++n) {
        fe[i] += k[n] * ue[j];
        fe[j] += k[n] * ue[i];
      }
    }
    for (int c = 0; c < 3; ++c)
      sink(t, c, fe[2 * c], fe[2 * c + 1]);
  }
}

template <class Sink>
inline void SpringModel::forces_springs(int t_begin, int t_end, const double* u, Sink sink) const {
  for (int t = t_begin; t < t_end; ++t) {
    const std::array<int, 3>& tri = triangles_[t];
    Vector6 ue;
    for (int c = 0; c < 3; ++c)
      ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
    const Vector6 g = energy_gradient(springs_[t], ue);
    for (int c = 0; c < 3; ++c)
      sink(t, c, g[2 * c], g[2 * c + 1]);
  }
}

template <class Sink>
inline void SpringModel::forces_cst(int t_begin, int t_end, const double* u, Sink sink) const {
  forces_cst_stress<Sink, false>(t_begin, t_end, u, sink, nullptr);
}

template <class Sink, bool kStress>
inline void SpringModel::forces_cst_stress(int t_begin, int t_end, const double* u, Sink sink,
                                           double* stress) const {
  const double d11 = elasticity_.d11, d12 = elasticity_.d12, d33 = elasticity_.d33;
  const auto write_stress = [stress](int t, double sxx, double syy, double sxy) {
    if constexpr (kStress) {
      stress[3 * static_cast<size_t>(t)] = sxx;
      stress[3 * static_cast<size_t>(t) + 1] = syy;
      stress[3 * static_cast<size_t>(t) + 2] = sxy;
    }
  };
  int t = t_begin;
  // Two triangles at a time, one a lane (cst_kernel.h): each lane has the scalar bits.
  const cst::Pair p11 = {d11, d11}, p12 = {d12, d12}, p33 = {d33, d33};
  const auto one_triangle = [&](int t1) {
    const std::uint32_t* dof = &corner_dof_[3 * static_cast<size_t>(t1)];
    double g[7], ux[3], uy[3];
    for (int k = 0; k < 7; ++k)
      g[k] = gradient_[gradient_index(t1, k)];
    for (int c = 0; c < 3; ++c)
      ux[c] = u[dof[c]], uy[c] = (u + dof[c])[1];
    const cst::TriangleResult<double> r = cst::triangle_forces(g, ux, uy, d11, d12, d33);
    write_stress(t1, r.sxx, r.syy, r.sxy);
    for (int c = 0; c < 3; ++c)
      sink(t1, c, r.fx[c], r.fy[c]);
  };
  if (t % 2 == 1 && t < t_end) one_triangle(t++); // the pairs start at an even triangle
  for (; t + 1 < t_end; t += 2) {
    const std::uint32_t* da = &corner_dof_[3 * static_cast<size_t>(t)]; // then db = da + 3
    // The pair's 7 numbers, lane by lane: gradient_index(t, 0) = 7 t for an even t.
    const double* ga = &gradient_[7 * static_cast<size_t>(t)];
    cst::Pair g[7], ux[3], uy[3];
    for (int k = 0; k < 7; ++k)
      std::memcpy(&g[k], ga + 2 * k, sizeof(cst::Pair));
    for (int c = 0; c < 3; ++c) { // pointers, so that uy's offset is an address's displacement
      const double* ua = u + da[c];
      const double* ub = u + da[3 + c];
      ux[c] = cst::Pair{ua[0], ub[0]};
      uy[c] = cst::Pair{ua[1], ub[1]};
    }
    const cst::TriangleResult<cst::Pair> r = cst::triangle_forces(g, ux, uy, p11, p12, p33);
    write_stress(t, r.sxx[0], r.syy[0], r.sxy[0]);
    write_stress(t + 1, r.sxx[1], r.syy[1], r.sxy[1]);
    for (int c = 0; c < 3; ++c) // the sink sees the corners in the scalar loop's order
      sink(t, c, r.fx[c][0], r.fy[c][0]);
    for (int c = 0; c < 3; ++c)
      sink(t + 1, c, r.fx[c][1], r.fy[c][1]);
  }
  if (t < t_end) one_triangle(t); // the odd one out
}

template <class Sink>
inline void SpringModel::forces(int t_begin, int t_end, const double* u, Sink sink) const {
  switch (kernel_) {
  case ForceKernel::cst:
    forces_cst(t_begin, t_end, u, sink);
    break;
  case ForceKernel::springs:
    forces_springs(t_begin, t_end, u, sink);
    break;
  default:
    forces_element(t_begin, t_end, u, sink);
  }
}

void SpringModel::corner_forces_team(const double* u) const {
  double* corner = corner_force_.data();
  const int* slot = corner_slot_.data();
  const auto to_buffer = [corner, slot](int t, int c, double fx, double fy) {
    corner[2 * static_cast<size_t>(slot[3 * t + c])] = fx;
    corner[2 * static_cast<size_t>(slot[3 * t + c]) + 1] = fy;
  };
  const int n_tri = n_triangles();
  const int n_blocks = (n_tri + 255) / 256;
#pragma omp for schedule(static)
  for (int b = 0; b < n_blocks; ++b)
    forces(256 * b, std::min(256 * (b + 1), n_tri), u, to_buffer);
}

void SpringModel::corner_forces_team(const double* u, const TriangleHook& hook,
                                     double* stress) const {
  if (schedule_ != ForceSchedule::gather)
    throw std::logic_error("SpringModel: the hooked corner pass needs the gather schedule");
  double* corner = corner_force_.data();
  const int* slot = corner_slot_.data();
  const auto to_buffer = [corner, slot](int t, int c, double fx, double fy) {
    corner[2 * static_cast<size_t>(slot[3 * t + c])] = fx;
    corner[2 * static_cast<size_t>(slot[3 * t + c]) + 1] = fy;
  };
  const bool with_stress = stress != nullptr && kernel_ == ForceKernel::cst;
  const auto run = [&](int t0, int t1) {
    if (with_stress)
      forces_cst_stress<decltype(to_buffer), true>(t0, t1, u, to_buffer, stress);
    else
      forces(t0, t1, u, to_buffer);
  };
  const int n_tri = n_triangles();
  const int n_blocks = (n_tri + kBlock - 1) / kBlock;
#pragma omp for schedule(static)
  for (int b = 0; b < n_blocks; ++b) {
    const int t_end = std::min(kBlock * (b + 1), n_tri);
    if (block_inactive_[b] == 0) { // the plain kernel: no branch per triangle
      run(kBlock * b, t_end);
      if (with_stress) hook.stresses_written(kBlock * b, t_end, stress);
      continue;
    }
    for (int t = kBlock * b; t < t_end;) {
      if (inactive_[t]) {
        double fe[6];
        hook.triangle_forces(t, u, fe);
        for (int c = 0; c < 3; ++c)
          to_buffer(t, c, fe[2 * c], fe[2 * c + 1]);
        ++t;
        continue;
      }
      int run_end = t + 1; // the run of active triangles starting at t
      while (run_end < t_end && !inactive_[run_end])
        ++run_end;
      run(t, run_end);
      t = run_end;
    }
    if (with_stress) hook.stresses_written(kBlock * b, t_end, stress);
  }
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

void SpringModel::internal_forces_team(const double* u, double* f) const {
  if (schedule_ == ForceSchedule::scatter) {
    scatter_forces_team(u, f);
    return;
  }
  if (schedule_ == ForceSchedule::gather) {
    corner_forces_team(u);
    const CornerForces c = corner_forces();
#pragma omp for schedule(static)
    for (int i = 0; i < n_nodes_; ++i)
      gather_corner_forces(c, i, f[2 * i], f[2 * i + 1]);
    return;
  }
  const int n_dof = n_dofs();
#pragma omp for schedule(static)
  for (int i = 0; i < n_dof; ++i)
    f[i] = 0.0;
  const std::array<int, 3>* tri = triangles_.data();
  const auto to_particles = [f, tri](int t, int c, double fx, double fy) {
    f[2 * tri[t][c]] += fx;
    f[2 * tri[t][c] + 1] += fy;
  };
  for (const std::vector<int>& chunks : color_chunks_) {
    const int n_chunks = static_cast<int>(chunks.size());
#pragma omp for schedule(static)
    for (int k = 0; k < n_chunks; ++k)
      forces(chunk_begin_[chunks[k]], chunk_begin_[chunks[k] + 1], u, to_particles);
  }
}

void ForceOperator::internal_forces(const double* u, double* f) const {
#pragma omp parallel if (use_threads())
  internal_forces_team(u, f);
}

double ForceOperator::strain_energy(const double* u) const {
  std::vector<double> f(n_dofs());
  internal_forces(u, f.data());
  double e = 0.0;
  for (int i = 0; i < n_dofs(); ++i)
    e += u[i] * f[i];
  return 0.5 * e;
}

Matrix6 SpringModel::element_stiffness(int t) const {
  Matrix6 k;
  const double* p = &packed_[21 * static_cast<size_t>(t)];
  for (int i = 0, n = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j, ++n)
      k(i, j) = k(j, i) = p[n];
  return k;
}

void SpringModel::deactivate_triangle(int t) {
  if (!inactive_[t]) ++block_inactive_[t / kBlock];
  inactive_[t] = 1;
  std::fill_n(&packed_[21 * static_cast<size_t>(t)], 21, 0.0);
  if (!gradient_.empty()) gradient_[gradient_index(t, 6)] = 0.0; // t A = 0
  springs_[t] = TriangleSprings{};
}

Eigen::SparseMatrix<double> SpringModel::assemble_stiffness() const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(36 * static_cast<size_t>(n_triangles()));
  for (int t = 0; t < n_triangles(); ++t) {
    const Matrix6 k = element_stiffness(t);
    const std::array<int, 3>& tri = triangles_[t];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        triplets.emplace_back(2 * tri[i / 2] + i % 2, 2 * tri[j / 2] + j % 2, k(i, j));
  }
  Eigen::SparseMatrix<double> k(n_dofs(), n_dofs());
  k.setFromTriplets(triplets.begin(), triplets.end());
  return k;
}

} // namespace psm::solver

#include "solver/model/spring_model.h"

#include "solver/model/force_kernels.h"

#include <algorithm>
#include <stdexcept>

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
  for (int i = 0; i < n_nodes_; ++i) // padded to kGatherSlots (gather_padded_corner_forces)
    node_corner_begin_[i + 1] =
        node_corner_begin_[i] + std::max(node_corner_begin_[i + 1], kGatherSlots);
  corner_slot_.resize(3 * static_cast<size_t>(n_tri));
  std::vector<int> next(node_corner_begin_.begin(), node_corner_begin_.end() - 1);
  for (int t = 0; t < n_tri; ++t) // by increasing t: the summation order at each particle
    for (int c = 0; c < 3; ++c)
      corner_slot_[3 * t + c] = next[triangles_[t][c]]++;
  corner_force_.assign(2 * static_cast<size_t>(node_corner_begin_[n_nodes_]), 0.0);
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

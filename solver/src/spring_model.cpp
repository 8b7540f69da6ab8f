#include "solver/src/spring_model.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <omp.h>

namespace psm::spring {

ForceKernel parse_force_kernel(const std::string& name) {
  if (name == "element") return ForceKernel::element;
  if (name == "springs") return ForceKernel::springs;
  throw std::invalid_argument("unknown force kernel '" + name + "' (valid: element, springs)");
}

SpringModel::SpringModel(const mesh::Mesh& mesh, const cases::Material& material,
                         double thickness, StiffnessSource source, ForceKernel kernel,
                         int chunk_size)
    : n_nodes_(mesh.n_points()), kernel_(kernel), triangles_(mesh.triangles) {
  const Elasticity d = make_elasticity(material);
  const int n_tri = n_triangles();
  springs_.resize(n_tri);
  packed_.resize(21 * static_cast<size_t>(n_tri));
  mass_.assign(2 * static_cast<size_t>(n_nodes_), 0.0);
  for (int t = 0; t < n_tri; ++t) {
    const std::array<int, 3>& tri = triangles_[t];
    const Corners x = {mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
    const double area = triangle_area(x);
    Matrix6 k;
    if (source.cst_oracle) {
      k = cst_stiffness(x, d, thickness);
      springs_[t] = calibrate_exact(x, d, thickness);  // same stiffness, kept for the kernel
    } else {
      springs_[t] = calibrate(source.calibration, x, d, thickness);
      k = stiffness(springs_[t]);
    }
    double* p = &packed_[21 * static_cast<size_t>(t)];
    for (int i = 0, n = 0; i < 6; ++i)
      for (int j = i; j < 6; ++j) p[n++] = k(i, j);
    if (Eigen::SelfAdjointEigenSolver<Matrix6>(k, Eigen::EigenvaluesOnly).eigenvalues()[0] <
        -1e-10 * k.diagonal().cwiseAbs().maxCoeff())
      ++n_indefinite_;
    for (int c = 0; c < 3; ++c) {  // Eq. 7: m_i = sum_j rho_j S_j t / 3
      mass_[2 * tri[c]] += material.density * area * thickness / 3.0;
      mass_[2 * tri[c] + 1] += material.density * area * thickness / 3.0;
    }
  }
  build_schedule(chunk_size);
}

void SpringModel::build_schedule(int chunk_size) {
  const int n_tri = n_triangles();
  const int n_chunks = (n_tri + chunk_size - 1) / chunk_size;
  chunk_begin_.resize(n_chunks + 1);
  for (int c = 0; c <= n_chunks; ++c) chunk_begin_[c] = std::min(c * chunk_size, n_tri);
  // Greedy colouring of the chunk conflict graph through the chunks touching each particle.
  std::vector<std::vector<int>> node_chunks(n_nodes_);
  for (int c = 0; c < n_chunks; ++c)
    for (int t = chunk_begin_[c]; t < chunk_begin_[c + 1]; ++t)
      for (int v : triangles_[t])
        if (node_chunks[v].empty() || node_chunks[v].back() != c) node_chunks[v].push_back(c);
  std::vector<int> color(n_chunks, -1);
  std::vector<int> seen;  // colours of already coloured neighbours
  for (int c = 0; c < n_chunks; ++c) {
    seen.clear();
    for (int t = chunk_begin_[c]; t < chunk_begin_[c + 1]; ++t)
      for (int v : triangles_[t])
        for (int other : node_chunks[v])
          if (color[other] >= 0) seen.push_back(color[other]);
    std::sort(seen.begin(), seen.end());
    int k = 0;
    for (int s : seen) {
      if (s == k) ++k;
      else if (s > k) break;
    }
    color[c] = k;
    if (k >= static_cast<int>(color_chunks_.size())) color_chunks_.resize(k + 1);
    color_chunks_[k].push_back(c);
  }
}

inline void SpringModel::forces_element(int t_begin, int t_end, const double* u,
                                        double* f) const {
  for (int t = t_begin; t < t_end; ++t) {
    const std::array<int, 3>& tri = triangles_[t];
    const double* k = &packed_[21 * static_cast<size_t>(t)];
    const double ue[6] = {u[2 * tri[0]], u[2 * tri[0] + 1], u[2 * tri[1]],
                          u[2 * tri[1] + 1], u[2 * tri[2]], u[2 * tri[2] + 1]};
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
    for (int c = 0; c < 3; ++c) {
      f[2 * tri[c]] += fe[2 * c];
      f[2 * tri[c] + 1] += fe[2 * c + 1];
    }
  }
}

inline void SpringModel::forces_springs(int t_begin, int t_end, const double* u,
                                        double* f) const {
  for (int t = t_begin; t < t_end; ++t) {
    const std::array<int, 3>& tri = triangles_[t];
    Vector6 ue;
    for (int c = 0; c < 3; ++c) ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
    const Vector6 g = energy_gradient(springs_[t], ue);
    for (int c = 0; c < 3; ++c) {
      f[2 * tri[c]] += g[2 * c];
      f[2 * tri[c] + 1] += g[2 * c + 1];
    }
  }
}

void SpringModel::internal_forces(const double* u, double* f) const {
  const int n_dof = n_dofs();
#pragma omp parallel if (n_triangles() >= kParallelThreshold)
  {
#pragma omp for schedule(static)
    for (int i = 0; i < n_dof; ++i) f[i] = 0.0;
    for (const std::vector<int>& chunks : color_chunks_) {
      const int n_chunks = static_cast<int>(chunks.size());
#pragma omp for schedule(static)
      for (int k = 0; k < n_chunks; ++k) {
        const int c = chunks[k];
        if (kernel_ == ForceKernel::element)
          forces_element(chunk_begin_[c], chunk_begin_[c + 1], u, f);
        else
          forces_springs(chunk_begin_[c], chunk_begin_[c + 1], u, f);
      }
    }
  }
}

double SpringModel::strain_energy(const double* u) const {
  std::vector<double> f(n_dofs());
  internal_forces(u, f.data());
  double e = 0.0;
  for (int i = 0; i < n_dofs(); ++i) e += u[i] * f[i];
  return 0.5 * e;
}

Matrix6 SpringModel::element_stiffness(int t) const {
  Matrix6 k;
  const double* p = &packed_[21 * static_cast<size_t>(t)];
  for (int i = 0, n = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j, ++n) k(i, j) = k(j, i) = p[n];
  return k;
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

}  // namespace psm::spring

#pragma once
// The force kernels of SpringModel, templates over the sink that takes each corner force:
// included by the two files that run them (spring_model.cpp: the gather and colour passes;
// scatter_schedule.cpp: the scatter pass), not part of the solver's interface.
#include "solver/model/cst_kernel.h"
#include "solver/model/spring_model.h"

#include <cstring>

namespace psm::solver {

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

} // namespace psm::solver

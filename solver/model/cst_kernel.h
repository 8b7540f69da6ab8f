#pragma once
// The cst force kernel's arithmetic for one triangle, written once for a lane type V: `double`
// (one triangle) or `Pair` (two triangles, one a lane, in SSE2's two-double registers). The
// same expression for both, so each lane does the scalar operations in the scalar order and
// gives the scalar bits (no FMA: the build has -ffp-contract=off; docs/spring-model.md, "The cst
// kernel on pairs of triangles").

namespace psm::solver::cst {

/// Two doubles, one triangle each (GCC/Clang vector extension; element-wise + and *).
using Pair = double __attribute__((vector_size(16)));

template <class V> struct TriangleResult {
  V sxx, syy, sxy; ///< sigma = D B u [Pa]
  V fx[3], fy[3];  ///< the corner forces t A B^T sigma [N]
};

/// g: b_0..2 (dN/dx), c_0..2 (dN/dy), t A; ux, uy: the corners' displacements; d11, d12, d33: D.
template <class V>
inline TriangleResult<V> triangle_forces(const V (&g)[7], const V (&ux)[3], const V (&uy)[3], V d11,
                                         V d12, V d33) {
  const V exx = g[0] * ux[0] + g[1] * ux[1] + g[2] * ux[2]; // epsilon = B u
  const V eyy = g[3] * uy[0] + g[4] * uy[1] + g[5] * uy[2];
  const V gxy =
      g[3] * ux[0] + g[4] * ux[1] + g[5] * ux[2] + g[0] * uy[0] + g[1] * uy[1] + g[2] * uy[2];
  TriangleResult<V> r;
  r.sxx = d11 * exx + d12 * eyy; // sigma = D B u
  r.syy = d12 * exx + d11 * eyy;
  r.sxy = d33 * gxy;
  const V txx = g[6] * r.sxx, tyy = g[6] * r.syy, txy = g[6] * r.sxy; // t A sigma
  for (int c = 0; c < 3; ++c) {                                       // f = t A B^T sigma
    r.fx[c] = g[c] * txx + g[3 + c] * txy;
    r.fy[c] = g[3 + c] * tyy + g[c] * txy;
  }
  return r;
}

} // namespace psm::solver::cst

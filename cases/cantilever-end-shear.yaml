# cantilever-end-shear: a cantilever with a parabolic shear traction at its free end and the
# exact elasticity solution's displacements on its fixed end, so that the answer is exact (not
# beam theory); not from the paper: the first of the problems with a non-uniform field and a
# closed form on which the error norms rank the methods (docs/verification.md).
#
# A beam of length L = 0.5 m and depth D = 0.1 m (y from -D/2 to D/2), rock-38 (E = 38 GPa,
# nu = 0.23) in plane stress, t = 1 m, I = t D^3 / 12 = 8.3333e-5 m^4. On the end x = L the
# shear traction t_y = -P / (2 I) (D^2/4 - y^2), P = 10 kN (its resultant: P downward); the
# faces y = +-D/2 are free. On the end x = 0 every particle has the exact solution's ux and uy
# (the whole end, not the three point conditions of the textbook, which leave the end's
# displacements free to follow the solution only where the solution puts them).
#
# assumed: nothing from a source but the solution; every value is ours.
#
# Expected answer (Timoshenko and Goodier, Theory of Elasticity, 3rd ed., §21, written for the
# fixed end at x = 0 and the load at x = L, as in Augarde and Deeks, Finite Elem. Anal. Des. 44
# (2008) 595-601):
#   u_x = P y / (6 E I) [(6 L - 3 x) x + (2 + nu)(y^2 - D^2/4)]
#   u_y = -P / (6 E I) [3 nu y^2 (L - x) + (4 + 5 nu) D^2 x / 4 + (3 L - x) x^2]
#   s_xx = P (L - x) y / I,  s_yy = 0,  s_xy = -P / (2 I) (D^2/4 - y^2)
# (checked when a run starts: s = D eps(u), div s = 0, u on the fixed end). The tip deflection
# u_y(L, 0) = -(P L^3 / (3 E I) + (4 + 5 nu) P L / (2 E D)) = -1.3497e-4 m; the stated point
# stress is s_xx at the top fibre of mid-span, P (L/2)(D/2) / I = 1.5 MPa.
# P1 (= the exact calibration): the L2 error falls as h^2 and the energy error as h; the
# measured errors and rates are in docs/verification.md (L2 orders 1.94, 1.88 and energy orders
# 0.97, 0.94 at h = 20, 10, 5 mm: slower to reach the asymptote than the manufactured square).
case: cantilever-end-shear
description: >-
  A 0.5 m x 0.1 m cantilever of rock-38 in plane stress with a parabolic end shear of 10 kN and
  the exact solution's displacements on its fixed end: the L2 and energy norms of the error
  against Timoshenko and Goodier's solution, and s_xx at mid-span.
expected: >-
  The exact solution (Timoshenko and Goodier §21) u_x = P y/(6EI)[(6L-3x)x + (2+nu)(y^2-D^2/4)],
  u_y = -P/(6EI)[3 nu y^2 (L-x) + (4+5nu) D^2 x/4 + (3L-x)x^2]; P1 errors O(h^2) (L2) and O(h)
  (energy).
constants:
  P: 1.0e4                         # the end load [N] (downward)
  L: 0.5                           # length [m]
  D: 0.1                           # depth [m]
  I: "D^3 / 12"                    # second moment of area, t = 1 m [m^4]
exact:
  ux: &ux "P * y / (6 * E * I) * ((6 * L - 3 * x) * x + (2 + nu) * (y^2 - D^2 / 4))"
  uy: &uy "-P / (6 * E * I) * (3 * nu * y^2 * (L - x) + (4 + 5 * nu) * D^2 * x / 4 + (3 * L - x) * x^2)"
  sxx: "P * (L - x) * y / I"
  syy: 0
  sxy: &sxy "-P / (2 * I) * (D^2 / 4 - y^2)"
  stress_point: [0.25, 0.05]       # the top fibre at mid-span
  stress_component: sxx
geometry:
  type: domain
  outer:
    - {type: segment, from: [0, -0.05], to: [0.5, -0.05], name: bottom-face}
    - {type: segment, from: [0.5, -0.05], to: [0.5, 0.05], name: free-end}
    - {type: segment, from: [0.5, 0.05], to: [0, 0.05], name: top-face}
    - {type: segment, from: [0, 0.05], to: [0, -0.05], name: fixed-end}
particles:
  distribution: hex
  spacing: 0.005                   # h [m]: 20 particles through the depth
material:
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-stress
boundary_conditions:
  - {on: fixed-end, ux: *ux, uy: *uy}
loads:
  - {on: free-end, traction: [0, *sxy]}
outputs:
  fields: false
sweeps:
  - particles.spacing: [0.02, 0.01, 0.005, 0.0025]

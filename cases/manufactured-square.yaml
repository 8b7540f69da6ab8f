# manufactured-square: a manufactured solution on a square: a smooth displacement field chosen
# first, its stress, body force and boundary tractions derived from it and applied, so that the
# field is the exact solution; not from the paper: a problem with a non-uniform field and a
# closed form on which the error norms rank the methods (docs/verification.md).
#
# The square 0 <= x, y <= L, L = 1 m, rock-38 (E = 38 GPa, nu = 0.23) in plane strain, t = 1 m.
# The field (U = 0.1 mm):
#   u_x = U sin(pi x / (2L)) cos(pi y / (3L)),  u_y = U cos(2 pi x / (3L)) sin(pi y / (2L))
# The left (x = 0) and bottom (y = 0) sides have the field's displacements; the right side the
# traction (s_xx, s_xy) and the top the traction (s_xy, s_yy) of its stress; the body force is
# b = -div s. With D of plane strain, f = E / ((1 + nu)(1 - 2 nu)):
#   s_xx = f [(1 - nu) du_x/dx + nu du_y/dy],  s_yy = f [nu du_x/dx + (1 - nu) du_y/dy],
#   s_xy = E / (2 (1 + nu)) (du_x/dy + du_y/dx)
# written out below (derived with a computer algebra system and checked when a run starts:
# s = D eps(u), div s + b = 0, u on the left and bottom sides).
#
# assumed: nothing from a source; every value is ours.
#
# Expected answer: the field itself; P1 (= the exact calibration) errors O(h^2) in L2 and O(h)
# in energy (measured: docs/verification.md; declared as the checks norms.* of
# verification/checks.yaml). The stated point stress is s_xx at the centre.
case: manufactured-square
description: >-
  A manufactured solution on a 1 m square of rock-38 in plane strain: a smooth displacement
  field with its body force, its tractions on two sides and its displacements on the other two;
  the L2 and energy norms of the error and s_xx at the centre.
expected: >-
  u_x = U sin(pi x/(2L)) cos(pi y/(3L)), u_y = U cos(2 pi x/(3L)) sin(pi y/(2L)), U = 0.1 mm,
  L = 1 m; P1 errors O(h^2) (L2) and O(h) (energy).
constants:
  U: 1.0e-4                        # amplitude [m]
  L: 1.0                           # side [m]
exact:
  ux: &ux "U * sin(pi * x / (2 * L)) * cos(pi * y / (3 * L))"
  uy: &uy "U * cos(2 * pi * x / (3 * L)) * sin(pi * y / (2 * L))"
  sxx: &sxx "-pi * E * U * (nu * cos(2 * pi * x / (3 * L)) * cos(pi * y / (2 * L)) - (nu - 1) * cos(pi * x / (2 * L)) * cos(pi * y / (3 * L))) / (2 * L * (nu + 1) * (2 * nu - 1))"
  syy: &syy "-pi * E * U * (nu * cos(pi * x / (2 * L)) * cos(pi * y / (3 * L)) - (nu - 1) * cos(2 * pi * x / (3 * L)) * cos(pi * y / (2 * L))) / (2 * L * (nu + 1) * (2 * nu - 1))"
  sxy: &sxy "-pi * E * U * (sin(pi * x / (2 * L)) * sin(pi * y / (3 * L)) + 2 * sin(2 * pi * x / (3 * L)) * sin(pi * y / (2 * L))) / (6 * L * (nu + 1))"
  stress_point: [0.5, 0.5]
  stress_component: sxx
geometry:
  width: 1.0
  height: 1.0
particles:
  distribution: hex
  spacing: 0.05
material:
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
boundary_conditions:
  - {on: left, ux: *ux, uy: *uy}
  - {on: bottom, ux: *ux, uy: *uy}
loads:
  - {on: right, traction: [*sxx, *sxy]}
  - {on: top, traction: [*sxy, *syy]}
  - body_force:
      - "pi^2 * E * U * (13 * nu * sin(pi * x / (2 * L)) * cos(pi * y / (3 * L)) - 11 * sin(pi * x / (2 * L)) * cos(pi * y / (3 * L)) - 6 * sin(2 * pi * x / (3 * L)) * cos(pi * y / (2 * L))) / (36 * L^2 * (2 * nu^2 + nu - 1))"
      - "pi^2 * E * U * (25 * nu * sin(pi * y / (2 * L)) * cos(2 * pi * x / (3 * L)) - 3 * sin(pi * y / (3 * L)) * cos(pi * x / (2 * L)) - 17 * sin(pi * y / (2 * L)) * cos(2 * pi * x / (3 * L))) / (36 * L^2 * (2 * nu^2 + nu - 1))"
outputs:
  fields: false
sweeps:
  - particles.spacing: [0.1, 0.05, 0.025, 0.0125]

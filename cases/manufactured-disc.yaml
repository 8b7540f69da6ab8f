# manufactured-disc: a manufactured solution on a disc: a smooth displacement field chosen
# first, its body force derived from it and applied, its displacements prescribed on the whole
# circle, so that the field is the exact solution; not from the paper: a curved boundary (the
# mesh's chords) with a closed form, for the error norms (docs/verification.md).
#
# The disc of radius R = 0.1 m about the origin, rock-38 (E = 38 GPa, nu = 0.23) in plane
# stress, t = 1 m. The field (U = 0.01 mm):
#   u_x = U cos(pi x / (2R)) sin(pi y / R),  u_y = U sin(pi x / R) cos(pi y / (3R))
# prescribed at every particle of the circle (outer-0); the body force is b = -div s with D of
# plane stress, f = E / (1 - nu^2): s_xx = f (du_x/dx + nu du_y/dy),
# s_yy = f (nu du_x/dx + du_y/dy), s_xy = E / (2 (1 + nu)) (du_x/dy + du_y/dx), written out
# below (derived with a computer algebra system and checked when a run starts).
#
# assumed: nothing from a source; every value is ours. The domain the solvers see is the
# polygon of the circle's chords; the norms are integrals over it (the field is smooth beyond
# the circle).
#
# Expected answer: the field itself; P1 (= the exact calibration) errors O(h^2) in L2 and O(h)
# in energy (measured: docs/verification.md). The stated point stress
# is s_xy at the centre, pi E U / (R (1 + nu)) = 9.706 MPa.
case: manufactured-disc
description: >-
  A manufactured solution on a disc of radius 0.1 m of rock-38 in plane stress: a smooth
  displacement field with its body force and its displacements on the circle; the L2 and energy
  norms of the error and s_xy at the centre.
expected: >-
  u_x = U cos(pi x/(2R)) sin(pi y/R), u_y = U sin(pi x/R) cos(pi y/(3R)), U = 0.01 mm, R = 0.1 m;
  P1 errors O(h^2) (L2) and O(h) (energy).
constants:
  U: 1.0e-5                        # amplitude [m]
  R: 0.1                           # radius [m]
exact:
  ux: &ux "U * cos(pi * x / (2 * R)) * sin(pi * y / R)"
  uy: &uy "U * sin(pi * x / R) * cos(pi * y / (3 * R))"
  sxx: "pi * E * U * (2 * nu * sin(pi * x / R) * sin(pi * y / (3 * R)) + 3 * sin(pi * x / (2 * R)) * sin(pi * y / R)) / (6 * R * (nu^2 - 1))"
  syy: "pi * E * U * (3 * nu * sin(pi * x / (2 * R)) * sin(pi * y / R) + 2 * sin(pi * x / R) * sin(pi * y / (3 * R))) / (6 * R * (nu^2 - 1))"
  sxy: "pi * E * U * (cos(pi * x / (2 * R)) * cos(pi * y / R) + cos(pi * x / R) * cos(pi * y / (3 * R))) / (2 * R * (nu + 1))"
  stress_point: [0, 0]
  stress_component: sxy
geometry:
  type: disc
  center: [0, 0]
  radius: 0.1
particles:
  distribution: hex
  spacing: 0.01
material:
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-stress
boundary_conditions:
  - {on: outer-0, ux: *ux, uy: *uy}
loads:
  - body_force:
      - "pi^2 * E * U * (-2 * nu * sin(pi * y / (3 * R)) * cos(pi * x / R) + 6 * nu * sin(pi * y / R) * cos(pi * x / (2 * R)) - 2 * sin(pi * y / (3 * R)) * cos(pi * x / R) - 9 * sin(pi * y / R) * cos(pi * x / (2 * R))) / (12 * R^2 * (nu^2 - 1))"
      - "pi^2 * E * U * (-9 * nu * sin(pi * x / (2 * R)) * cos(pi * y / R) + 18 * nu * sin(pi * x / R) * cos(pi * y / (3 * R)) - 9 * sin(pi * x / (2 * R)) * cos(pi * y / R) - 22 * sin(pi * x / R) * cos(pi * y / (3 * R))) / (36 * R^2 * (nu^2 - 1))"
outputs:
  fields: false
sweeps:
  - particles.spacing: [0.02, 0.01, 0.005, 0.0025]

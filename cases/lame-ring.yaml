# lame-ring: a thick ring under internal pressure (Lame's problem), a quarter of it with
# symmetry conditions; not from the paper: a check of the general domain (segments and arcs),
# selectors by curve name, a normal pressure on an arc and the radial-displacement probes.
#
# A ring of inner radius a = 5 cm and outer radius b = 10 cm, rock-38 (E = 38 GPa, nu = 0.23,
# plane strain, t = 1 m), internal pressure p = 10 MPa, the outer surface free. The quarter
# 0 <= theta <= 90 deg is meshed: on the cut y = 0 (curve symmetry-x) u_y = 0, on the cut
# x = 0 (curve symmetry-y) u_x = 0; these also remove the three rigid-body modes.
#
# assumed: nothing from a source; every value is ours. The pressure acts on the mesh's
#   boundary edges along the bore (chords of the arc) as consistent nodal forces, so the
#   loaded surface is the polygon the solvers see (its resultant equals the arc's exactly).
#
# Expected answer (Lame, plane strain; e.g. Timoshenko and Goodier, Theory of Elasticity, §28).
# With A = (1 + nu) p a^2 / (E (b^2 - a^2)) = 1.23 * 1e7 Pa * 0.0025 m^2 / (38e9 Pa * 0.0075 m^2)
#   = 1.07895e-4 [-], the radial displacement is
#   u_r(r) = A [(1 - 2 nu) r + b^2 / r]
#   u_r(a) = 1.07895e-4 * (0.54 * 0.05 m + 0.01 m^2 / 0.05 m) = 2.44921e-5 m
#   u_r(b) = 1.07895e-4 * (0.54 * 0.10 m + 0.01 m^2 / 0.10 m) = 1.66158e-5 m
# The stresses, with C = p a^2 / (b^2 - a^2) and r^2 = x^2 + y^2:
#   s_rr = C (1 - b^2/r^2), s_tt = C (1 + b^2/r^2), in x, y:
#   s_xx = C (1 - b^2 (x^2 - y^2)/r^4), s_yy = C (1 + b^2 (x^2 - y^2)/r^4), s_xy = -2 C b^2 x y/r^4
# and u = u_r (x, y) / r: the exact: section, against which every run reports the L2 and energy
# norms of its error and the hoop stress s_yy at (a, 0), C (1 + b^2/a^2) = 16.667 MPa.
# The probes u_inner_radial and u_outer_radial are the means of u . e_r over the particles on
# the bore and on the outer arc. The CST (= the exact calibration) is stiffer than the
# continuum and the chords make the bore slightly polygonal: both are O(h^2). Measured at
# h = 2.5 mm (20 particles through the wall): u_r(a) -0.08 % (mesh), -0.11 % (hex), -0.15 %
# (packed); u_r(b) -0.07 %, -0.11 %, -0.14 %. Checks: 1 %.
case: lame-ring
description: >-
  A quarter of a thick ring (a = 5 cm, b = 10 cm, rock-38, plane strain) under an internal
  pressure of 10 MPa, with symmetry conditions on the two cuts: radial displacement of the bore
  and of the outer surface against Lame's solution.
expected: >-
  u_r(a) = (1+nu) p a^2/(E (b^2-a^2)) ((1-2 nu) a + b^2/a) = 2.44921e-5 m and
  u_r(b) = 1.66158e-5 m (Lame, plane strain), within 1 % at h = 2.5 mm.
constants:
  p: 1.0e7                         # internal pressure [Pa]
  a: 0.05                          # bore radius [m]
  b: 0.1                           # outer radius [m]
  C: "p * a^2 / (b^2 - a^2)"       # [Pa]
  A: "(1 + nu) * C / E"            # [-]
exact:
  ux: "A * ((1 - 2 * nu) + b^2 / (x^2 + y^2)) * x"
  uy: "A * ((1 - 2 * nu) + b^2 / (x^2 + y^2)) * y"
  sxx: "C * (1 - b^2 * (x^2 - y^2) / (x^2 + y^2)^2)"
  syy: "C * (1 + b^2 * (x^2 - y^2) / (x^2 + y^2)^2)"
  sxy: "-2 * C * b^2 * x * y / (x^2 + y^2)^2"
  stress_point: [0.05, 0]          # the hoop stress at the bore
  stress_component: syy
geometry:
  type: domain
  outer:
    - {type: segment, from: [0.05, 0], to: [0.1, 0], name: symmetry-x}
    - {type: arc, center: [0, 0], radius: 0.1, angles: [0, 90], name: outer-arc}
    - {type: segment, from: [0, 0.1], to: [0, 0.05], name: symmetry-y}
    - {type: arc, center: [0, 0], radius: 0.05, angles: [90, 0], name: bore}
particles:
  distribution: mesh
  spacing: 0.0025                  # h [m]: 20 particles through the wall
material:                          # rock-38
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
boundary_conditions:
  - {on: symmetry-x, uy: 0}
  - {on: symmetry-y, ux: 0}
loads:
  - {on: bore, pressure: p}        # 10 MPa pushing on the bore
outputs:
  fields: true
  probes:
    - {name: u_inner_radial, on: bore, component: radial, center: [0, 0]}
    - {name: u_outer_radial, on: outer-arc, component: radial, center: [0, 0]}
sweeps:
  - particles.distribution: [mesh, hex, packed]

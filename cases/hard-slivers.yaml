# hard-slivers: the five-distributions load case on a mesh of 3-degree slivers (a hard case for
# numerical stability, docs/cases.md "Hard cases"; not in the paper).
#
# A 10 cm x 20 cm rock-38 block (plane strain), bottom held vertically and the bottom-left
# particle horizontally, 1 MPa compression on top, on a strongly stretched grid: 190 x 20 cells
# of 0.526 mm x 10 mm (aspect 19), each split by a diagonal, alternating; minimum angle
# atan(0.526/10) = 3.0 degrees; 4011 particles, 7600 triangles. The mesh is made by the awk
# program in cases/meshes/README.md and imported from Gmsh (cases/meshes/slivers-3deg.msh).
#
# assumed: the sliver angle (3 degrees, within the 2-5 degrees aimed at) and the cell counts
#   are ours.
#
# Expected answer. The state is uniform, so the exact calibration (equal to the CST on every
# triangle, however thin) reproduces the plane-strain moduli to round-off:
#   E2 = E/(1 - nu^2) = 40.1225 GPa, nu2 = nu/(1 - nu) = 0.29870,
# measured as in five-distributions (E2,sim = sigma_c/(|v_t|/H), nu2,sim = |(u_r-u_l)/W|/|v_t/H|,
# W = 0.1 m, H = 0.2 m). The static solve must stay accurate (condition number ~ aspect^2), the
# explicit solve stable at its (small) estimated critical step; no NaN anywhere.
case: hard-slivers
description: >-
  Uniaxial compression of the five-distributions block on a mesh of 3-degree slivers (aspect 19),
  imported from Gmsh: accuracy of the static solve and stability of the explicit one.
expected: >-
  E2 = 40.1225 GPa, nu2 = 0.29870 to round-off with the exact calibration (uniform state); the
  explicit solver agrees with the static one within 1e-4 and never produces a NaN.
geometry:
  type: gmsh
  mesh_file: meshes/slivers-3deg.msh
  thickness: 1.0
particles:
  renumbering: hilbert
material:
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
model:
  calibration: exact
  features: elastic
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
loads:
  - {on: top, traction: [0, -1.0e6]}
outputs:
  apparent_moduli: true
  fields: false

# elastic-block: the particle-spring model against the CST finite element method on the same
# mesh (paper section 3.1, Fig. 9-10; docs/cases.md, "elastic-block").
#
# An 18 cm x 17.32 cm block of rock-38 (rho = 2500 kg/m^3, E = 38 GPa, nu = 0.23, plane strain,
# t = 1 m), bottom fixed in both directions, top loaded by a uniform 1 MPa compression.
# 17.32 cm = 10 sqrt(3) cm: the hex lattice of side h = 2 cm has 10 rows of 19 triangles
# (9 + 8 whole ones and a 30-60-90 half at each side): 190 triangles, 115 particles.
#
# assumed: the paper's 190-triangle mesh is the equilateral lattice above: 10 sqrt(3) cm is
#   exactly 10 rows of it; the figure that showed the mesh is lost.
#
# Expected answer. There is no closed form (the fixed bottom makes the state non-uniform); the
# oracle is the CST FEM on the same mesh. Compared: the horizontal displacement u_x [m] of every
# particle, as max |u_x,psm - u_x,fem| / max |u_x,fem| and the RMS difference over the same
# denominator [-].
# - calibration exact: the nine springs of each triangle give exactly the CST's 6x6 stiffness,
#   so the two solutions differ by round-off only (relative difference ~ 1e-12, not 0).
# - calibrations paper, paper-fit8: approximate off the equilateral triangle; the half
#   triangles at the sides make the difference visible (measured, reported; no fixed bound).
case: elastic-block
description: >-
  An 18 cm x 17.32 cm rock-38 block (hex lattice, h = 2 cm, 190 triangles), bottom fixed, top
  under 1 MPa compression: the particle-spring displacement field against the CST FEM on the
  same mesh (paper section 3.1, Fig. 9-10).
expected: >-
  The CST FEM on the same mesh is the oracle. With the exact calibration the particle-spring
  stiffness equals the CST's, so max and RMS |u_x - u_x,fem| / max |u_x,fem| are round-off
  (~1e-12); paper and paper-fit8 differ by a measured, reported amount.
geometry:
  type: rectangle
  width: 0.18                  # [m]
  height: 0.17320508075688773  # 10 sqrt(3) cm [m]
  thickness: 1.0
particles:
  distribution: hex
  spacing: 0.02                # h [m]: 10 rows of triangles
  renumbering: hilbert
material:                      # rock-38
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
model:
  calibration: exact
  features: elastic
boundary_conditions:
  - {on: bottom, ux: 0, uy: 0}
loads:
  - {on: top, traction: [0, -1.0e6]}   # 1 MPa compression
outputs:
  cst_comparison: true
  fields: true
sweeps:
  - model.calibration: [exact, paper, paper-fit8]

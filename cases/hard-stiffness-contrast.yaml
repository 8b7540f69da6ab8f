# hard-stiffness-contrast: a block with a stiff circular inclusion, 1000x stiffer than the matrix
# (docs/cases.md, "Hard cases"). Not in the paper: it exists so that a change of
# method that breaks robustness under strong contrast (conditioning of the static solve, the
# iterative FEM solver, the explicit step set by the stiff region) is caught.
#
# The five-distributions block (10 cm x 20 cm rock-38, plane strain, t = 1 m, bottom on rollers
# with the bottom-left particle held horizontally, 1 MPa compression on top, sides free) with an
# inclusion of radius r = 25 mm at the centre (0.05, 0.1) m, E_i = 1000 E = 38e12 Pa, the
# matrix's nu = 0.23 and rho = 2500 kg/m^3.
#
# assumed: the contrast 1000, the radius and the distribution are ours (the hard case asks
#   only for "1000x stiffer"); the triangles whose centroid is inside the circle are the
#   inclusion (the interface is the mesh's staircase, no particles are placed on the circle).
#
# Expected answer. No closed form for the finite block; two rigorous statements instead.
# (1) Reuss bound. The uniform stress sigma_yy = -sigma_c is statically admissible (rollers at the
#   bottom, free sides), so by the principle of minimum complementary energy the work-conjugate
#   apparent modulus E2 = sigma_c H / |v_t| (v_t the mean top displacement, conjugate to the
#   uniform traction) is at least the area-weighted Reuss value
#     E2_R = 1 / ((1 - f)/E2_m + f/E2_i),  E2 = E/(1 - nu^2) per phase (plane strain)
#   with f the area fraction of the inclusion's triangles. For the circle f = pi r^2/(W H) =
#   pi 0.025^2 / 0.02 = 0.0982 and E2_R = 40.1225 GPa / (0.9018 + 0.0000982) = 44.49 GPa; the
#   runs report the mesh's own f (inclusion_area_fraction) and E2_over_reuss = E2 / E2_R >= 1.
#   A displacement FEM is stiffer than the exact solution, so the bound holds for both solvers.
# (2) The exact calibration is the CST on every triangle, so the particle-spring static solve and
#   the deal.II FEM on the same mesh give the same E2 to round-off (1e-8), and the damped explicit
#   solver converges to the static solution (1e-4), however slowly: its step is set by the stiff
#   inclusion (sqrt(1000) = 32x smaller than the matrix's), its convergence by the soft matrix.
case: hard-stiffness-contrast
description: >-
  The five-distributions block with a circular inclusion 1000x stiffer than the matrix at its
  centre (r = 25 mm); static and explicit particle-spring solves and the FEM (direct and CG+AMG)
  on the same mesh.
expected: >-
  E2 = sigma_c H/|v_t| at least the Reuss bound 1/((1-f)/E2_m + f/E2_i) = 44.49 GPa for
  f = pi r^2/(W H) = 0.0982 (E2_over_reuss >= 1, with the mesh's own f); particle-spring
  static = FEM to 1e-8; explicit = static to 1e-4.
geometry:
  type: rectangle
  width: 0.1
  height: 0.2
  thickness: 1.0
particles:
  distribution: mesh
  spacing: 0.005
  seed: 1
material:            # rock-38, the matrix
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
inclusions:
  - {center: [0.05, 0.1], radius: 0.025, youngs_modulus: 38.0e12}   # 1000 E
model:
  calibration: exact
  features: elastic
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
loads:
  - {on: top, traction: [0, -1.0e6]}
solver:
  method: static
  explicit:
    damping: local
    damping_coefficient: 0.7
    max_steps: 2000000
fem:
  linear_solver: direct
outputs:
  apparent_moduli: true
  fields: true

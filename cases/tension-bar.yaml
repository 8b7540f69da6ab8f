# tension-bar: a straight bar pulled in uniaxial tension to brittle failure (Rankine); the
# verification case of the FEM reference's brittle model and of its snap-back strategy.
#
# A 25 mm x 100 mm bar (W x H, the dog-bone's gauge width), square grid (D2 `grid`) of
# h = 2.5 mm (800 triangles), plane strain, t = 1 m. The bottom nodes are held vertically (the
# bottom-left one also horizontally), the top nodes are pulled up at a constant velocity.
#
# assumed: not in the paper; it isolates the dog-bone's gauge (docs/cases.md) without the
#   fillets, so that the stress is uniform and the peak known exactly.
# assumed: rock-38 with sigma_t = 3 MPa and G_ft = 0 (docs/cases.md, rock-38: the paper sets the
#   fracture energies to 0 for the pulling test).
# assumed: the end displacement 20 um over 1 s (about 2.7 x the displacement at the peak).
#
# Expected answer. Until the first crack the stress is uniform uniaxial: sigma_yy = sigma,
# sigma_xx = sigma_xy = 0, sigma_zz = nu sigma (plane strain), so the maximum principal stress
# is sigma_yy everywhere and the Rankine criterion sigma_1 = sigma_t is met at
#   F_peak = sigma_t W t = 3e6 Pa x 0.025 m x 1 m = 75 kN (per metre of thickness)
# at delta_peak = sigma_t H (1 - nu^2) / E = 3e6 x 0.1 x 0.9471 / 38e9 = 7.48 um.
# After it the force drops (G_ft = 0: a brittle snap-back) to about zero once one row of
# triangles has cracked across.
case: tension-bar
description: >-
  A 25 mm x 100 mm rock bar (grid, h = 2.5 mm) pulled in uniaxial tension under displacement
  control; Rankine brittle failure with sigma_t = 3 MPa, G_ft = 0; the FEM's brittle model and
  its snap-back strategy (sequentially linear analysis) verified on the peak force.
expected: >-
  F_peak = sigma_t W t = 3 MPa x 0.025 m x 1 m = 75 kN at delta = sigma_t H (1 - nu^2)/E =
  7.48 um (uniform stress until the first crack), then a brittle drop to about 0.
geometry:
  type: rectangle
  width: 0.025       # W [m]
  height: 0.1        # H [m]
  thickness: 1.0
particles:
  distribution: grid
  spacing: 0.0025    # h [m]
  seed: 1
  renumbering: hilbert
material:
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
  tensile_strength: 3.0e6      # sigma_t [Pa]
  cohesion: 3.0e6
  friction_angle: 30.0
  tensile_fracture_energy: 0.0 # G_ft [J/m^2]: brittle
model:
  calibration: exact
  features: failure
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
  - {on: top, vy: 2.0e-5}      # [m/s]: 20 um over loading.duration
loading:
  duration: 1.0
  increments: 100
  stop_after_drop: 0.05
outputs:
  fields: true
  curve: top
  curve_points: 200
fem:
  failure_model: rankine

# hard-snap-back: a long brittle bar in tension whose post-peak branch snaps back (docs/cases.md,
# hard cases: "brittle snap-back"). Not in the paper: it exists so that a change of method that
# breaks robustness when a crack releases a large stored energy at once is caught.
#
# A 25 mm x 400 mm bar (W x H; four times the tension-bar's length), grid (D2) of h = 5 mm
# (800 triangles), rock-38 with sigma_t = 3 MPa and G_ft = 0 (brittle, as in the paper's pulling
# test), plane strain, t = 1 m; bottom on rollers (bottom-left held horizontally), top pulled up
# at 2.5 mm/s (the dog-bone's rate) over 24 ms, i.e. to 60 um.
#
# assumed: the length, spacing and rate are ours.
#
# Expected answer. Until the first crack the stress is uniform, so the peak is
#   F_peak = sigma_t W t = 3e6 Pa x 0.025 m x 1 m = 75 kN
# at delta_peak = sigma_t H / E2 = 3e6 x 0.4 / 40.1225e9 = 29.9 um (E2 = E/(1-nu^2)).
# The bar then stores U = sigma_t^2 W H / (2 E2) = 9e12 x 0.01 / 8.0245e10 = 1.12 J per metre of
# thickness, while cracking across it takes G_ft W = 0 J: the equilibrium path after the peak has
# the force fall with the displacement falling too (a snap-back), which displacement control
# cannot follow. What each solver shall do with it:
#  - particle-spring (displacement control, explicit): reach 75 kN (a few per cent below: the
#    load moves while the stress wave crosses the bar), then drop to less than 5 % of it within
#    a few steps at the peak displacement; the released energy goes into kinetic energy and is
#    damped: total energy never above the work put in (max_energy_ratio <= 1), no NaN, and the
#    stability guard does not fire;
#  - FEM, sequentially linear analysis (Rankine, G_ft = 0): it is not displacement-controlled, so
#    it traces the snap-back: after the peak its curve returns to smaller displacements
#    (snap_back_ratio = min post-peak displacement / peak displacement < 1).
case: hard-snap-back
description: >-
  A 25 mm x 400 mm brittle rock bar pulled in tension: the stored energy at the peak is released
  at once by a crack of zero fracture energy (a snap-back), under displacement control
  (particle-spring) and by sequentially linear analysis (FEM).
expected: >-
  F_peak = sigma_t W t = 75 kN at 29.9 um; particle-spring: drop below 5 % of the peak, total
  energy <= the work put in, no NaN, guard silent; FEM SLA: the curve snaps back
  (snap_back_ratio < 1).
geometry:
  type: rectangle
  width: 0.025
  height: 0.4
  thickness: 1.0
particles:
  distribution: grid
  spacing: 0.005
  seed: 1
material:
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
  tensile_strength: 3.0e6
  cohesion: 3.0e6
  friction_angle: 30.0
  tensile_fracture_energy: 0.0
model:
  calibration: exact
  features: failure
  criterion: particle-stress
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
  - {on: top, vy: 2.5e-3}        # [m/s]: 60 um over 24 ms
loading:
  duration: 0.024
  increments: 100
  stop_after_drop: 0.05
outputs:
  fields: true
  curve: top
  curve_points: 400
fem:
  failure_model: rankine

# dogbone-tension: the paper's pulling test (section 3.3, Fig. 13-16; docs/cases.md).
#
# A dog-bone of rock-38 in plane strain, t = 1 m: total length 150 mm, grip width 50 mm, gauge
# width 25 mm, gauge length 50 mm, the gauge joined to the grips by circular arcs of radius 25 mm
# tangent to the gauge. Bottom edge held vertically (bottom-left particle also horizontally), top
# edge pulled at a constant velocity (displacement control) until the specimen has failed. The
# force on the top edge is recorded against its displacement (curve.csv).
#
# assumed: Fig. 13 is lost; the geometry above is ours (docs/cases.md).
# assumed: Table 2 is not legible in the source; material: rock-38 with sigma_t = 3 MPa,
#   c = 3 MPa, phi = 30 deg, psi = 30 deg, G_ft = G_fc = 0 (the paper sets the energies to 0).
# assumed: "about 6000 particles" (paper: 5984): packed h = 0.9 mm gives 6151 particles, mesh
#   h = 1.15 mm gives 5597.
# assumed: loading rate. The top is pulled at 2.5 mm/s under local damping alpha = 0.7 (the peak
#   comes after about 30000 steps, about 80 wave transits of the specimen); the peak still
#   depends on the rate (solver/README.md: 77.3, 70.9, 67.0, 65.1 kN at 10, 5, 2.5, 1.25 mm/s:
#   -2.9 % at the last halving), the elastic stiffness does not (< 0.7 %). The run stops once the force fell below 30 %
#   of its peak; loading.duration (8 ms, 20 um) is only an upper bound.
# assumed: one thread (solver.threads: 1): on the shared 2-core machine two threads are slower.
#
# Expected answer. Elastic part: with the exact calibration the particle-spring stiffness is the
# CST's on the same mesh, so variants 1, 2 and 5 have the FEM's elastic stiffness on their own
# meshes; variant 3 (conventional DEM) differs. Peak: sigma_t x gauge width x t =
# 3e6 Pa x 0.025 m x 1 m = 75 kN is an upper estimate that ignores the stress concentration where
# a fillet meets the gauge (largest element sigma_1 about 1.3 x the nominal gauge stress); the
# reference is the FEM's Rankine peak on the same triangles (measured 59.95, 57.22, 56.78 kN at
# h = 4, 2, 1 mm on packed particles, verification/checks.yaml).
# Paper: variants 1, 2, 5 match the FEM in the elastic part and variant 3 is too soft; variant 1
# is about 12 % below the FEM peak, variant 2 greatly overestimates it, variant 5 is much closer.
#
# Variants (the paper's five cases): 1 particle-stress criterion on D4 packed; 2 conventional
# criterion on the same particles; 3 conventional particle DEM (calibration dem: normal and
# tangential springs only, conventional criterion); 4 the FEM with a Rankine criterion (run by
# reference_fem, not by psm); 5 particle-stress criterion on the FEM mesh nodes (D3 mesh).
case: dogbone-tension
description: >-
  Dog-bone pulling test of rock-38 (150 mm long, 25 mm gauge, plane strain), top pulled at
  constant velocity: force-displacement curves, peak loads and elastic stiffness of the particle
  variants (paper section 3.3, Fig. 13-16).
expected: >-
  Peak below sigma_t x gauge width x t = 75 kN (the fillet's stress concentration, about 1.3):
  the FEM Rankine peak on the same triangles is the reference (57.2 kN at h = 2 mm on packed
  particles); paper: particle-stress on random particles about 12 % below the FEM peak,
  conventional criterion far above it, DEM too soft, particle-stress on FEM nodes close to the
  FEM.
geometry:
  type: dogbone
  total_length: 0.150
  grip_width: 0.050
  gauge_width: 0.025
  gauge_length: 0.050
  fillet_radius: 0.025
  thickness: 1.0
particles:
  distribution: packed
  spacing: 0.0009
  seed: 1
  renumbering: hilbert
material:
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
  tensile_strength: 3.0e6
  cohesion: 3.0e6
  friction_angle: 30.0
  sliding_friction_angle: 30.0
  tensile_fracture_energy: 0.0
  shear_fracture_energy: 0.0
model:
  calibration: exact
  features: failure
  criterion: particle-stress
  particle_stress: cst-average
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
  - {on: top, vy: 0.0025}     # [m/s]
loading:
  duration: 0.008
  stop_after_drop: 0.3
solver:
  method: explicit
  threads: 1
  explicit:
    damping: local
    damping_coefficient: 0.7
outputs:
  curve: top
  curve_points: 400
  fields: true
sweeps:
  - model.criterion: [particle-stress, conventional]
  - model.calibration: [dem]
    model.criterion: [conventional]
  - particles.distribution: [mesh]
    particles.spacing: [0.00115]

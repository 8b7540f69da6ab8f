# hard-refinement: the dog-bone pulling test on five particle spacings, with zero and with a
# positive tensile fracture energy (docs/cases.md, "Hard cases"): how the peak load depends on h.
# Not in the paper: it exists so that a change of method that changes the mesh dependence of a
# failure load shows up.
#
# The dog-bone of dogbone-tension.yaml (150 mm long, 25 mm gauge, 25 mm fillets, rock-38 with
# sigma_t = 3 MPa, plane strain, t = 1 m, top pulled at 2.5 mm/s, local damping 0.7), packed
# particles (D4) of h = 4, 3, 2, 1.5, 1 mm, the particle-stress criterion (Eq. 28-32), and
# G_ft = 0 or 10 J/m^2. The FEM reference runs the same spacings with its Rankine model
# (sequentially linear analysis with a crack-band saw-tooth law for G_ft > 0).
#
# assumed: the spacings, G_ft = 10 J/m^2 and the rate are ours.
#
# Expected answer. The study was designed to show a peak that depends on h with G_f = 0 and
# converges with G_f > 0. What the models make of it:
#  - the fillets are smooth, so the elastic stress concentration is finite: a strength criterion
#    with G = 0 that breaks at the first point reaching sigma_t gives a peak that converges to
#    sigma_t W t / K_t as h -> 0 (FEM, G_ft = 0: one tooth per element). Measured at h = 4, 3, 2,
#    1.5, 1 mm: FEM 59.95, 57.69, 57.22, 58.14, 56.78 kN; particle-spring (explicit) 70.82, 70.38,
#    70.00, 67.38, 67.07 kN;
#  - the FEM with G_ft > 0 regularises the softening by the crack band (the ultimate strain of an
#    element scales with 1/sqrt(2 A)), so its peak converges too (71.73, 68.00, 67.29, 67.12,
#    67.40 kN);
#  - the paper's Eq. 30 breaks a pair only when sigma_1 > sigma_t AND sigma_1 eps_1 d / 2 > G_ft.
#    With no softening the pair's stress keeps rising after sigma_t, so in tension a pair would
#    break at sigma_1 = max(sigma_t, sqrt(2 G_ft E' / d)) (E' from eps_1 = sigma_1 (1 - nu^2)/E
#    in plane strain uniaxial tension; d ~ h), an effective strength that grows as h^(-1/2)
#    (sqrt(2 x 10 x 40.1e9 / 0.001) = 28 MPa = 9.5 sigma_t at d = 1 mm). Long before that, Eq. 31
#    (shear, G_fc = 0) breaks it at sigma_1 = 2 c / tan(45 deg + phi/2) = 3.464 MPa: with
#    G_ft > 0 no pair breaks in tension at any h, and the peak stays below the Mohr-Coulomb cap
#    3.464 MPa x 25 mm x t = 86.6 kN (measured 79.9-83.4 kN). G_ft in Eq. 30 is no regularisation.
# The runs report the peak against h; the checks (verification/checks.yaml) hold these trends.
case: hard-refinement
description: >-
  The dog-bone pulling test at h = 4, 3, 2, 1.5, 1 mm with G_ft = 0 and 10 J/m^2: the peak load
  against the particle spacing (particle-stress criterion; FEM Rankine on the same meshes).
expected: >-
  G_ft = 0: peak converging with h for both solvers (smooth fillets: finite stress
  concentration); FEM crack band (G_ft > 0): converges; particle-spring with G_ft > 0: the
  paper's Eq. 30 needs sigma_1 > sqrt(2 G E'/d), so shear (Eq. 31) breaks every pair first and
  the peak stays below the Mohr-Coulomb cap 2c/tan(45 + phi/2) W t = 86.6 kN at every h.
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
  spacing: 0.002
  seed: 1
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
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
  - {on: top, vy: 0.0025}
loading:
  duration: 0.016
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
  fields: false
fem:
  failure_model: rankine
  sla_teeth: 5
sweeps:
  - material.tensile_fracture_energy: [0, 10]
    particles.spacing: [0.004, 0.003, 0.002, 0.0015, 0.001]

# ucs-compression: uniaxial compression between frictionless rigid platens, through the peak
# (paper section 3.4, Fig. 17-20; docs/cases.md).
#
# A 50 mm x 100 mm specimen (W x H), particles and triangles from the Delaunay refinement mesh
# (D3 `mesh`) of spacing h = 1.4 mm (the paper's 2984 nodes / 5768 triangles match this size).
# Frictionless platens: the bottom nodes are held vertically, the top nodes are moved down at a
# constant velocity (displacement control), both free laterally; the bottom-left node is also
# held horizontally (removes the rigid translation). Plane strain, t = 1 m.
#
# assumed: Table 3 is not legible in the source; the material is ours (docs/cases.md):
#   rho = 2500 kg/m^3, E = 38 GPa, nu = 0.23, c = 3 MPa, phi = 30 deg, sigma_t = 1 MPa,
#   G_ft = G_fc = 0 (the paper sets the fracture energies to 0 here).
# assumed: the specimen size 50 mm x 100 mm and h = 1.4 mm, inferred from the node count.
# assumed: the platen speed and the end displacement: 20 mm/s for 2.5 ms, i.e. 50 um (end strain
#   5e-4, about twice the FEM peak strain). The FEM is rate-independent (it only sees the end
#   displacement, in loading.increments steps); the explicit particle-spring run is not: its
#   peak still depends on the rate (measured: about 8 % lower at half the rate for psi = 15 deg;
#   solver/README.md), so the particle-spring peaks are reported with their rate.
# assumed: the FEM flow rule is associated (dilation angle = friction angle) and the plasticity
#   is perfect (no softening): the reference is the strength, not the post-peak slope.
#
# Expected answer (the FEM with Mohr-Coulomb, paper Eq. 35). Frictionless platens keep the
# stress uniform: sigma_xx = sigma_xy = 0, sigma_yy = -sigma, sigma_zz = nu sigma_yy in plane
# strain (between the other two, so it never governs Mohr-Coulomb). Yield on the face
# (sigma_1 - sigma_3) + (sigma_1 + sigma_3) sin(phi) = 2 c cos(phi) with sigma_1 = 0,
# sigma_3 = -sigma:
#   sigma_c = 2 c cos(phi) / (1 - sin(phi)) = 2 c tan(45 deg + phi/2)
#           = 2 x 3 MPa x tan(60 deg) = 6 MPa x 1.73205 = 10.392 MPa,
# independent of nu and of the mesh. Peak force per metre of thickness: F = sigma_c W t =
# 10.392e6 Pa x 0.05 m x 1 m = 519.6 kN (compressive, so the top reaction is -519.6e3 N).
# Strain at the peak: sigma_c (1 - nu^2) / E = 10.392e6 x 0.9471 / 38e9 = 2.59e-4 (delta = 25.9 um).
# The particle-spring variants (sliding friction angle psi = 10 ... 30 deg, static phi = 30 deg)
# are measured against it; the paper finds psi ~ 17 deg gives 10.39 MPa.
case: ucs-compression
description: >-
  A 50 mm x 100 mm rock specimen (D3 mesh, h = 1.4 mm) compressed between frictionless rigid
  platens under displacement control through the peak; Mohr-Coulomb c = 3 MPa, phi = 30 deg,
  sigma_t = 1 MPa; stress-strain curve sigma = F/W against epsilon = delta/H (paper section 3.4).
expected: >-
  FEM (Mohr-Coulomb): peak sigma_c = 2c tan(45 deg + phi/2) = 2 x 3 MPa x tan(60 deg) =
  10.392 MPa (uniform stress, any nu, plane strain), i.e. F = sigma_c W t = 519.6 kN at a strain
  of about 2.59e-4; particle-spring: the peak against the sliding friction angle psi, equal to
  10.392 MPa near psi = 17 deg in the paper.
geometry:
  type: rectangle
  width: 0.05        # W [m]
  height: 0.1        # H [m]
  thickness: 1.0     # t [m]
particles:
  distribution: mesh
  spacing: 0.0014    # h [m]
  seed: 1
  renumbering: hilbert
material:
  density: 2500.0
  youngs_modulus: 38.0e9
  poissons_ratio: 0.23
  plane_state: plane-strain
  tensile_strength: 1.0e6      # sigma_t [Pa]
  cohesion: 3.0e6              # c [Pa]
  friction_angle: 30.0         # phi [deg]
  flow_rule: associated
  sliding_friction_angle: 17.0 # psi [deg] (particle-spring); swept below
  tensile_fracture_energy: 0.0
  shear_fracture_energy: 0.0
model:
  calibration: exact
  features: failure
boundary_conditions:
  - {on: bottom, uy: 0}        # lower platen (frictionless)
  - {on: bottom-left, ux: 0}   # removes the rigid translation
  - {on: top, vy: -0.02}       # upper platen [m/s]: 50 um over loading.duration
loading:
  duration: 0.0025
  increments: 100
solver:
  threads: 1   # the failure pass is serial: a second thread does not pay here (measured)
outputs:
  fields: true
  curve: top
  curve_points: 100
fem:
  failure_model: mohr-coulomb
sweeps:
  - material.sliding_friction_angle: [10, 15, 20, 25, 30]

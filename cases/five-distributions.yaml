# five-distributions: the apparent plane-strain moduli of a block in uniaxial compression, for
# five particle distributions (paper section 3.2, Fig. 11-12, Table 1; docs/cases.md).
#
# A 10 cm wide x 20 cm high block of rock-38 (rho = 2500 kg/m^3, E = 38 GPa, nu = 0.23, plane
# strain, t = 1 m), bottom held vertically (plus the bottom-left particle horizontally, which
# removes the rigid mode), top loaded by a uniform 1 MPa compression, sides free.
#
# assumed: Fig. 12 is lost; the five distributions are ours (docs/cases.md): hex (D1), grid (D2),
#   mesh (D3), packed (D4), jitter (D5); the spacings 5, 2.5, 1.25 mm and the seed are ours too.
# assumed: the printed Eq. 34 drops W and H; with W != H they matter, so we use the formulas
#   below (docs/cases.md, "The apparent moduli").
#
# Expected answer. The state is uniform (sigma_yy = -1 MPa, sigma_xx = sigma_xy = 0), so the
# exact apparent constants are the plane-strain ones (paper Eq. 17):
#   E2  = E / (1 - nu^2) = 38e9 Pa / 0.9471 = 40.1225e9 Pa = 40.1225 GPa
#   nu2 = nu / (1 - nu)  = 0.23 / 0.77      = 0.29870 [-]
# measured, with W = 0.1 m, H = 0.2 m, sigma_c = 1e6 Pa:
#   E2,sim  = sigma_c / (|v_t| / H)
#   nu2,sim = |(u_r - u_l) / W| / |v_t / H|
# v_t: mean vertical displacement of the top particles (exact: -sigma_c H / E2 = -4.9847e-6 m);
# u_r, u_l: mean horizontal displacements of the right and left side particles
# (exact: u_r - u_l = nu2 W |v_t| / H = 7.4447e-7 m).
# Error = |sim - exact| / exact. With the exact calibration every distribution reproduces the
# CST's answer, which is exact for a uniform state: round-off. The paper reports < 4 % for its
# worst distribution (its case 5) with its own calibration.
#
# Sweeps: every distribution x calibration x spacing on the static solver (45 runs), then the
# explicit solver at h = 5 mm with the exact calibration, checked against the static one (5).
case: five-distributions
description: >-
  A 10 cm x 20 cm rock-38 block in plane strain under uniform 1 MPa compression; the apparent
  moduli E2, nu2 measured from the mean side displacements for the five particle distributions
  (paper section 3.2, Fig. 11-12, Table 1).
expected: >-
  E2 = E/(1-nu^2) = 40.1225 GPa, nu2 = nu/(1-nu) = 0.29870 (plane strain, Eq. 17), measured as
  E2,sim = sigma_c/(|v_t|/H), nu2,sim = |(u_r-u_l)/W|/|v_t/H| with W = 0.1 m, H = 0.2 m,
  sigma_c = 1 MPa; exact calibration: round-off error for every distribution; paper: < 4 %
  for its worst distribution.
geometry:
  type: rectangle
  width: 0.1         # W [m]
  height: 0.2        # H [m]
  thickness: 1.0     # t [m]
particles:
  distribution: hex
  spacing: 0.005     # h [m]
  seed: 1
  renumbering: hilbert
material:            # rock-38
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
  - {on: top, traction: [0, -1.0e6]}   # 1 MPa compression
solver:
  method: auto
outputs:
  apparent_moduli: true
  fields: false
sweeps:
  - particles.distribution: [hex, grid, mesh, packed, jitter]
    model.calibration: [exact, paper, paper-fit8]
    particles.spacing: [0.005, 0.0025, 0.00125]
  - particles.distribution: [hex, grid, mesh, packed, jitter]
    solver.method: [explicit]

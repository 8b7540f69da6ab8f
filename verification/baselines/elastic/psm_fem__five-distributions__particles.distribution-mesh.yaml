solver: psm_fem
case: five-distributions
set:
  particles.distribution: mesh
status: ok
build: "?"
quantities:
  E2: 40122479146.869194
  E2_error: 4.7538155003597873e-15
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869446
  linear_solves: 1
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_dofs: 2180
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.29870129870129791
  nu2_error: 2.6017835229259103e-15
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: -2.6504848739877084e-10
  reaction_bottom_y: 100000.00000000183
  spacing: 0.0050000000000000001

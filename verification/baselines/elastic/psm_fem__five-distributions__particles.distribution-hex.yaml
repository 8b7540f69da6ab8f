solver: psm_fem
case: five-distributions
set:
  particles.distribution: hex
status: ok
build: "?"
quantities:
  E2: 40122479146.871162
  E2_error: 4.4305560463353211e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869026
  linear_solves: 1
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_dofs: 2020
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129870129714
  nu2_error: 5.2035670458518207e-15
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 4.0010842918092298e-10
  reaction_bottom_y: 99999.999999992855
  spacing: 0.0050000000000000001

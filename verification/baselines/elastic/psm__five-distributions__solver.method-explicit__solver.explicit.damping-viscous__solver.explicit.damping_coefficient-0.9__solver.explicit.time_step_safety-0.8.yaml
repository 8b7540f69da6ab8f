solver: psm
case: five-distributions
set:
  solver.method: explicit
  solver.explicit.damping: viscous
  solver.explicit.damping_coefficient: 0.9
  solver.explicit.time_step_safety: 0.8
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479173.861305
  E2_error: 6.7273810205961542e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869026
  explicit_critical_time_step: 5.9394366726607396e-07
  explicit_steps: 28800
  explicit_time_step: 4.7515493381285921e-07
  explicit_vs_static: 1.0383466880606643e-07
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129642682547
  nu2_error: 7.6145407829317103e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 0.00082911875579048933
  reaction_bottom_y: 99999.999990316704
  spacing: 0.0050000000000000001

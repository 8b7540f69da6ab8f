solver: psm
case: five-distributions
set:
  solver.method: explicit
  solver.explicit.damping: viscous
  solver.explicit.damping_coefficient: 0.9
  solver.explicit.time_step_safety: 0.5
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479174.046013
  E2_error: 6.7734169699016384e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869026
  explicit_critical_time_step: 5.9394366726607396e-07
  explicit_steps: 46100
  explicit_time_step: 2.9697183363303698e-07
  explicit_vs_static: 1.0454518210903687e-07
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129641126197
  nu2_error: 7.6666446572868658e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 0.00083479219437276994
  reaction_bottom_y: 99999.99999025029
  spacing: 0.0050000000000000001

solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: hex
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479162.510208
  E2_error: 3.8982694232338362e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869026
  explicit_critical_time_step: 5.9394366726607396e-07
  explicit_steps: 65300
  explicit_time_step: 4.0998059832662159e-07
  explicit_vs_static: 5.207411188976292e-08
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129756972541
  nu2_error: 3.7883105444884132e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 0.00040214308017243655
  reaction_bottom_y: 99999.999982653695
  spacing: 0.0050000000000000001

solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: packed
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479160.484138
  E2_error: 3.3932982239974177e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869377
  explicit_critical_time_step: 8.854436130192421e-07
  explicit_steps: 7700
  explicit_time_step: 6.1119382570585057e-07
  explicit_vs_static: 2.3427323960718516e-08
  max_angle_deg: 111.80285334750089
  min_angle_deg: 30.304430058650468
  n_indefinite_triangles: 0
  n_particles: 763
  n_triangles: 1404
  nu2: 0.29870129826224984
  nu2_error: 1.4698592029506524e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.1631054131054131
  reaction_bottom-left_x: 0.00016161440542610697
  reaction_bottom_y: 99999.999956494285
  spacing: 0.0050000000000000001

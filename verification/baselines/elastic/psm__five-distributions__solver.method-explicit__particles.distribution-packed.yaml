solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: packed
status: ok
build: commit e2944fac7910+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479127.759544
  E2_error: 4.7628762727034731e-10
  E2_exact: 40122479146.869385
  explicit_critical_time_step: 8.8544361301924083e-07
  explicit_steps: 7600
  explicit_time_step: 6.1119382570584962e-07
  explicit_vs_static: 3.0837564290211197e-08
  max_angle_deg: 111.80285334750089
  min_angle_deg: 30.304430058650468
  n_indefinite_triangles: 0
  n_particles: 763
  n_triangles: 1404
  nu2: 0.29870129931474143
  nu2_error: 2.0536996113369069e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.1631054131054131
  spacing: 0.0050000000000000001

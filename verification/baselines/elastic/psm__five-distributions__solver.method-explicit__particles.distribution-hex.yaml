solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: hex
status: ok
build: commit e2944fac7910+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479161.832184
  E2_error: 3.7292807898270464e-10
  E2_exact: 40122479146.869385
  explicit_critical_time_step: 5.9394366726607417e-07
  explicit_steps: 65700
  explicit_time_step: 4.0998059832662175e-07
  explicit_vs_static: 5.1494736104346883e-08
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129760395903
  nu2_error: 3.6737023519868876e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  spacing: 0.0050000000000000001

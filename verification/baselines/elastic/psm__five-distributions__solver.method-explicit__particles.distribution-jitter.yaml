solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: jitter
status: ok
build: commit e2944fac7910+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479182.200356
  E2_error: 8.8057795817726552e-10
  E2_exact: 40122479146.869385
  explicit_critical_time_step: 3.0797072608928623e-07
  explicit_steps: 27400
  explicit_time_step: 2.1258248805034739e-07
  explicit_vs_static: 4.60586084625623e-08
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129769464127
  nu2_error: 3.3701139849809983e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.062036055143160129
  spacing: 0.0050000000000000001

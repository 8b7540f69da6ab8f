solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: jitter
status: ok
build: commit 81119a251f2d+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479169.719208
  E2_error: 5.6950177266974205e-10
  E2_exact: 40122479146.869385
  explicit_critical_time_step: 3.0797072608928623e-07
  explicit_steps: 28900
  explicit_time_step: 2.1258248805034739e-07
  explicit_vs_static: 2.5053240627018554e-08
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129795317896
  nu2_error: 2.5045747577339514e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.062036055143160129
  spacing: 0.0050000000000000001

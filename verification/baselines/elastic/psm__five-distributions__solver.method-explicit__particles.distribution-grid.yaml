solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: grid
status: ok
build: commit 81119a251f2d+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479163.108406
  E2_error: 4.0473623880085197e-10
  E2_exact: 40122479146.869385
  explicit_critical_time_step: 9.5793735241414336e-07
  explicit_steps: 34600
  explicit_time_step: 6.6123396972971369e-07
  explicit_vs_static: 4.5498746244257423e-08
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_indefinite_triangles: 0
  n_particles: 861
  n_triangles: 1600
  nu2: 0.2987012976495636
  nu2_error: 3.5210261638696713e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  spacing: 0.0050000000000000001

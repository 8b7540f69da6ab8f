solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: grid
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479160.104332
  E2_error: 3.2986364467018535e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.868889
  explicit_critical_time_step: 9.5793735241414209e-07
  explicit_steps: 35000
  explicit_time_step: 6.6123396972971285e-07
  explicit_vs_static: 4.1449896509643939e-08
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_indefinite_triangles: 0
  n_particles: 861
  n_triangles: 1600
  nu2: 0.29870129769337861
  nu2_error: 3.3743411398390322e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 0.00035027477870539354
  reaction_bottom_y: 99999.999988203141
  spacing: 0.0050000000000000001

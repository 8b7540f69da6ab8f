solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: jitter
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479186.779457
  E2_error: 9.9470603948894312e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869461
  explicit_critical_time_step: 3.0797072608928639e-07
  explicit_steps: 26200
  explicit_time_step: 2.1258248805034749e-07
  explicit_vs_static: 4.0887590574174806e-08
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129758080266
  nu2_error: 3.7512258372027086e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.062036055143160129
  reaction_bottom-left_x: 0.00035677604624156803
  reaction_bottom_y: 99999.999878520888
  spacing: 0.0050000000000000001

solver: psm
case: five-distributions
set:
  model.calibration: exact
  particles.distribution: hex
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479146.865479
  E2_error: 9.7358141447368435e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869026
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129870129369
  nu2_error: 1.6725751218809426e-14
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 1.1000182038007846e-09
  reaction_bottom_y: 100000.00000001442
  spacing: 0.0050000000000000001
